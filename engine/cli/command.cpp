#include "engine/cli/command.hpp"

#include <algorithm>
#include <iostream>
#include <string_view>
#include <system_error>

#include "engine/core/input_error.hpp"
#include "engine/core/input_file.hpp"
#include "engine/core/utf8.hpp"
#include "engine/frames/suggest.hpp"
#include "engine/frames/trace.hpp"
#include "engine/frames/why.hpp"
#include "engine/frames/working_state.hpp"

namespace apo::cli {

namespace fs = std::filesystem;

void add_common_options(CLI::App& subcommand, CommonOptions& options) {
  subcommand.add_option("--kb", options.kb_dir, "knowledge base folder (default: the shipped kb/)");
  subcommand.add_flag("--json", options.json, "machine output (JSON)");
  CLI::Option* trace =
      subcommand
          .add_flag("--trace{tree}", options.trace,
                    "print demon firing on standard error as it happens: --trace (tree), --trace=json or "
                    "--trace json")
          ->check(CLI::IsMember({"tree", "json"}));
  subcommand.add_option("--trace-width", options.trace_width,
                        "cut each value of the --trace tree to N characters (default: never cut)");
  subcommand
      .add_flag("--trace-times", options.trace_times,
                "with --trace: time each demon, its leave or fail shows the duration (the tree in ms, "
                "JSON as duration_us; default: untimed, which traces faster)")
      ->needs(trace);
  subcommand.add_option("--why", options.why, "print the chain that produced INSTANCE.SLOT");
}

void stream_trace(const CommonOptions& options, apo::frames::Trace& trace) {
  trace.set_times_demons(options.trace_times && !options.trace.empty());
  if (options.trace == "json") {
    trace.set_listener([](const apo::frames::TraceEvent& e) { apo::frames::print_trace_json(e, std::cerr); });
  } else if (!options.trace.empty()) {
    trace.set_listener([width = options.trace_width](const apo::frames::TraceEvent& e) {
      apo::frames::print_trace_tree(e, std::cerr, width);
    });
  }
}

bool records_trace(const CommonOptions& options) { return !options.trace.empty() || !options.why.empty(); }

namespace {

// "a, b, c" of `names`, with "; did you mean X?" when some are near `asked` (frames::did_you_mean, as
// every message about an unknown name suggests).
std::string listed(const std::vector<std::string>& names, std::string_view asked) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out + apo::frames::did_you_mean(asked, names);
}

// Checks that `instance_slot` names an instance of `state` and one of its slots; throws InputError
// listing what exists otherwise.
void check_why_name(const apo::frames::WorkingState& state, const std::string& instance_slot,
                    const std::string& context) {
  std::vector<std::string> instances;
  for (apo::frames::InstanceId id = 0; id < state.instance_count(); ++id) instances.push_back(state.name(id));
  const std::string tail = context.empty() ? "" : "; " + context;
  auto made = [&](std::string_view asked) {
    return (instances.empty() ? "the run made no instances" : "the run made " + listed(instances, asked)) +
           tail;
  };
  // "FRAME#N.SLOT": the slot follows the first '.' after the last '#' (frame names may hold dots).
  const auto hash = instance_slot.rfind('#');
  const auto dot = hash == std::string::npos ? std::string::npos : instance_slot.find('.', hash);
  if (dot == std::string::npos || dot + 1 == instance_slot.size()) {
    throw InputError({"--why"}, "expected INSTANCE.SLOT (like S-to-A#1.grasp), got '" + instance_slot +
                                    "'; " + made(instance_slot.substr(0, instance_slot.find('.'))));
  }
  const std::string instance = instance_slot.substr(0, dot);
  const std::string slot = instance_slot.substr(dot + 1);
  const auto id = state.find_instance(instance);
  if (!id) {
    throw InputError({"--why"},
                     "unknown instance '" + instance + "' in '" + instance_slot + "'; " + made(instance));
  }
  const auto& slots = state.frame(*id).slots();
  const bool known = std::any_of(slots.begin(), slots.end(), [&](const auto& s) { return s.name == slot; });
  if (!known) {
    std::vector<std::string> names;
    for (const auto& s : slots) names.push_back(s.name);
    throw InputError({"--why"}, "instance " + instance + " (frame " + state.frame(*id).name() +
                                    ") has no slot '" + slot + "'; its slots are " + listed(names, slot));
  }
}

}  // namespace

void answer_why(const CommonOptions& options, apo::frames::WorkingState& state, const std::string& context) {
  // Every name checked and explained first, so that a bad one prints nothing.
  for (const auto& name : options.why) check_why_name(state, name, context);
  std::vector<apo::frames::WhyNode> chains;
  for (const auto& name : options.why) {
    const apo::frames::TraceReason reason(state.trace(), "--why " + name);
    chains.push_back(apo::frames::why(state, name));
  }
  for (const auto& chain : chains) {
    if (options.json) {
      std::cerr << apo::frames::to_json(chain).dump() << "\n";
    } else {
      apo::frames::print_why(chain, std::cerr);
    }
  }
}

fs::path resolve_kb_dir(const CommonOptions& options) {
  if (!options.kb_dir.empty()) {
    fs::path dir = options.kb_dir;
    if (!fs::is_directory(dir)) {
      throw InputError({options.kb_dir}, "knowledge base folder does not exist (from --kb)");
    }
    return dir;
  }
  // Installed tree: <prefix>/bin/apo and <prefix>/share/apo/kb.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "apo" / "kb";
    if (fs::is_directory(installed)) return installed;
  }
  const fs::path source = APO_SOURCE_KB_DIR;
  if (fs::is_directory(source)) return source;
  const fs::path install = APO_INSTALL_KB_DIR;
  if (fs::is_directory(install)) return install;
  throw InputError({}, "no knowledge base found: give --kb DIR (looked in " + source.string() + " and " +
                           install.string() + ")");
}

pipeline::Model load_model(const CommonOptions& options) {
  return pipeline::Model::load(resolve_kb_dir(options));
}

namespace {

bool is_utf8(std::string_view text) { return core::first_non_utf8_byte(text) == std::string_view::npos; }

// The text of input file `input`, or "" when it cannot be read (it was read before: the caller only
// looks for where a string came from).
std::string input_text(const fs::path& input) {
  try {
    return core::read_input_file(input, "input file");
  } catch (const InputError&) {
    return "";
  }
}

// The first string of `value` (keys included) that is not UTF-8, or nullptr.
const std::string* first_non_utf8(const nlohmann::json& value, std::string& key_holder) {
  if (value.is_string()) {
    const auto& s = value.get_ref<const std::string&>();
    return is_utf8(s) ? nullptr : &s;
  }
  if (value.is_object()) {
    for (const auto& [key, item] : value.items()) {
      if (!is_utf8(key)) return &(key_holder = key);
      if (const std::string* bad = first_non_utf8(item, key_holder)) return bad;
    }
  } else if (value.is_array()) {
    for (const auto& item : value)
      if (const std::string* bad = first_non_utf8(item, key_holder)) return bad;
  }
  return nullptr;
}

// Where `bytes` first occur in one of `inputs`, or the first input when none holds them.
SourceLocation where_read(std::string_view bytes, const std::vector<fs::path>& inputs) {
  for (const fs::path& input : inputs) {
    const std::string text = input_text(input);
    const std::size_t at = text.find(bytes);
    if (at != std::string::npos) return core::location_in(input.string(), text, at);
  }
  return inputs.empty() ? SourceLocation{} : SourceLocation{inputs.front().string()};
}

constexpr const char* kNotUtf8 = "is not UTF-8 text, which JSON output must be: write names in UTF-8";

}  // namespace

std::string json_text(const nlohmann::json& value, int indent, const std::vector<fs::path>& inputs) {
  std::string key_holder;
  if (const std::string* bad = first_non_utf8(value, key_holder)) {
    throw InputError(where_read(*bad, inputs), "'" + core::escaped(*bad) + "' " + kNotUtf8);
  }
  return value.dump(indent);
}

void refuse_non_utf8_inputs(const std::vector<fs::path>& inputs) {
  for (const fs::path& input : inputs) core::require_text(input_text(input), input.string());
}

namespace detail {

std::vector<std::string> join_trace_value(int argc, const char* const* argv) {
  std::vector<std::string> args;
  if (argc > 0) args.emplace_back(argv[0]);
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const std::string_view next = i + 1 < argc ? argv[i + 1] : "";
    if (arg == "--trace" && (next == "json" || next == "tree")) {
      args.push_back("--trace=" + std::string(next));
      ++i;
    } else {
      args.emplace_back(arg);
    }
  }
  return args;
}

std::vector<SetupFunction>& registry() {
  static std::vector<SetupFunction> functions;
  return functions;
}
Registrar::Registrar(SetupFunction setup) { registry().push_back(setup); }
}  // namespace detail

}  // namespace apo::cli
