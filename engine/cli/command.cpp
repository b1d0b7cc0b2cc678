#include "engine/cli/command.hpp"

#include <unistd.h>

#include <fstream>
#include <iostream>
#include <string_view>
#include <system_error>

#include "engine/frames/source_error.hpp"
#include "engine/frames/trace.hpp"

namespace apo::cli {

namespace fs = std::filesystem;

void add_common_options(CLI::App& subcommand, CommonOptions& options) {
  subcommand.add_option("--kb", options.kb_dir, "knowledge base folder (default: the shipped kb/)");
  subcommand.add_flag("--json", options.json, "machine output (JSON)");
  subcommand
      .add_flag(
          "--trace{tree}", options.trace,
          "print demon firing on standard error as it happens: --trace (tree), --trace=json or --trace json")
      ->check(CLI::IsMember({"tree", "json"}));
  subcommand.add_option("--trace-width", options.trace_width,
                        "cut each value of the --trace tree to N characters (default: never cut)");
  subcommand.add_option("--why", options.why, "print the chain that produced INSTANCE.SLOT");
}

void stream_trace(const CommonOptions& options, apo::frames::Trace& trace) {
  if (options.trace == "json") {
    trace.set_listener([](const apo::frames::TraceEvent& e) { apo::frames::print_trace_json(e, std::cerr); });
  } else if (!options.trace.empty()) {
    trace.set_listener([width = options.trace_width](const apo::frames::TraceEvent& e) {
      apo::frames::print_trace_tree(e, std::cerr, width);
    });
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

void write_files_atomically(const std::vector<std::pair<fs::path, std::string>>& files,
                            const std::vector<fs::path>& inputs) {
  // Refuse to write over an input, comparing canonical paths where the files exist.
  std::error_code ec;
  for (const auto& [path, content] : files) {
    for (const auto& input : inputs) {
      if (fs::exists(path, ec) && fs::exists(input, ec) && fs::equivalent(path, input, ec)) {
        throw InputError({path.string()}, "refusing to write over an input file");
      }
    }
  }
  // Write every file to a temporary beside it; on any failure remove all temporaries.
  std::vector<fs::path> temporaries;
  auto remove_temporaries = [&] {
    for (const auto& t : temporaries) fs::remove(t, ec);
  };
  for (const auto& [path, content] : files) {
    fs::path tmp = path;
    tmp += ".tmp." + std::to_string(::getpid());
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) temporaries.push_back(tmp);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      remove_temporaries();
      throw InputError({path.string()}, "cannot write the output file");
    }
  }
  // Rename them into place.
  for (std::size_t i = 0; i < files.size(); ++i) {
    fs::rename(temporaries[i], files[i].first, ec);
    if (ec) {
      remove_temporaries();
      throw InputError({files[i].first.string()}, "cannot write the output file: " + ec.message());
    }
  }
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
