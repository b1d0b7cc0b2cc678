// The `apo` command's plumbing: how a subcommand registers itself, the options every subcommand shares
// (--kb, --json, --trace, --trace-times, --why), and where the knowledge base is found. Output files are
// written by engine/pipeline/output_files.hpp, so that nothing partial is ever left behind.
//
// A subcommand lives in its own file `engine/cli/NAME_command.cpp` and registers with
//   APO_REGISTER_COMMAND(setup_function);
// where `void setup_function(CLI::App& apo, apo::cli::Context& context)` adds the subcommand to `apo`
// and sets, in its callback, `context.exit_code` (0 done, 1 sound input without an answer). Bad input is
// thrown as apo::InputError; main prints it and exits 2.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "engine/pipeline/model.hpp"

namespace apo::frames {
class Trace;
class WorkingState;
}  // namespace apo::frames

namespace apo::cli {

/// Exit statuses of DESIGN.md.
enum ExitCode : int { kDone = 0, kNoAnswer = 1, kBadInput = 2, kInternalError = 3 };

/// Options shared by every subcommand.
struct CommonOptions {
  std::string kb_dir;            ///< --kb DIR; empty means the default knowledge base.
  bool json = false;             ///< --json: machine output.
  std::string trace;             ///< "" (off), "tree" (--trace) or "json" (--trace=json).
  std::size_t trace_width = 0;   ///< --trace-width N: cut tree values to N characters; 0 never cuts.
  bool trace_times = false;      ///< --trace-times: each demon's leave or fail in the trace has its duration.
  std::vector<std::string> why;  ///< --why INSTANCE.SLOT, repeatable.
};

/// State of one run of the command.
struct Context {
  int exit_code = kDone;
};

using SetupFunction = void (*)(CLI::App& apo, Context& context);

/// Adds --kb, --json, --trace[=json], --trace-width, --trace-times (which needs --trace) and --why to a
/// subcommand, storing into `options`.
void add_common_options(CLI::App& subcommand, CommonOptions& options);

/// Prints every event of `trace` to standard error as it happens, as a tree line (--trace) or a JSON
/// line (--trace=json or --trace json); does nothing when --trace was not given. Tree values are whole
/// unless --trace-width N was given; JSON values always are. Demons are timed (their leave and fail
/// lines show a duration) only with --trace-times: reading the clock is most of what tracing costs.
/// Call it right after making the run's working state, so that a run that fails or hangs still shows
/// what it did.
void stream_trace(const CommonOptions& options, apo::frames::Trace& trace);

/// Whether the run's working state must record events: for --trace, and for --why (whose chains are read
/// from the trace).
bool records_trace(const CommonOptions& options);

/// Answers every --why INSTANCE.SLOT of `options` from the run's working state `state`, which must still
/// hold the instances the run made: each chain on standard error, as an indented tree or, with --json, one
/// JSON line per name (apo::frames::print_why / to_json). All names are checked before anything is printed:
/// a malformed name, an unknown instance or an unknown slot throws apo::InputError (exit 2) listing the
/// instances of the run (or the instance's slots) with the nearest as a suggestion (frames::did_you_mean).
/// `context`, when not empty, ends the list of instances (e.g. why the run made fewer than it would have).
/// Reading a slot may fire its demons, which then see the environment of `state` as it is now.
void answer_why(const CommonOptions& options, apo::frames::WorkingState& state,
                const std::string& context = "");

/// The knowledge base folder: --kb if given, else the installed one beside the executable
/// (../share/apo/kb), else the source tree's kb/. Throws InputError when the folder does not exist.
std::filesystem::path resolve_kb_dir(const CommonOptions& options);

/// The model of the knowledge base of resolve_kb_dir(options). Throws InputError for a bad one.
pipeline::Model load_model(const CommonOptions& options);

/// `value` as JSON text indented by `indent` (as nlohmann::json::dump). JSON text is UTF-8: a string
/// that is not (a name read from a user's file with a byte such as 0xff) throws InputError at the
/// file:line:column of `inputs` where that string was read (the first file holding its bytes), naming
/// the string with the bad bytes escaped; nothing is printed.
std::string json_text(const nlohmann::json& value, int indent,
                      const std::vector<std::filesystem::path>& inputs);

/// For JSON made elsewhere (the program exporter) that met a string that is not UTF-8: throws
/// InputError at the first byte of `inputs` that is not UTF-8, if there is one (else returns).
void refuse_non_utf8_inputs(const std::vector<std::filesystem::path>& inputs);

namespace detail {
/// Rewrites `--trace json` and `--trace tree` (the value as a separate word) into `--trace=json`, which
/// is what CLI11 parses for a flag with an optional value. Other words after --trace are left alone.
/// Returns all of argv, argv[0] included.
std::vector<std::string> join_trace_value(int argc, const char* const* argv);

struct Registrar {
  explicit Registrar(SetupFunction setup);
};
std::vector<SetupFunction>& registry();
}  // namespace detail

}  // namespace apo::cli

#define APO_CONCAT_INNER(a, b) a##b
#define APO_CONCAT(a, b) APO_CONCAT_INNER(a, b)
#define APO_REGISTER_COMMAND(setup) \
  static const ::apo::cli::detail::Registrar APO_CONCAT(apo_registrar_, __LINE__)(setup)
