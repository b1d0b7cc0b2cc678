#include "engine/cli/command.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <string_view>
#include <system_error>

#include "engine/core/input_error.hpp"
#include "engine/frames/suggest.hpp"
#include "engine/frames/trace.hpp"
#include "engine/frames/why.hpp"
#include "engine/frames/working_state.hpp"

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

namespace {

// What an existing output path is when it is not a regular file, for the refusal.
std::string non_regular_kind(fs::file_type type) {
  switch (type) {
    case fs::file_type::symlink:
      return "a symbolic link";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

// Throws InputError unless `path` may be written: absent or a regular file (never followed through a
// symbolic link, never a device, FIFO or socket, whose replacement would lose what it is), in an
// existing folder.
void check_output_path(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(path, ec);
  if (status.type() == fs::file_type::directory) {
    throw InputError({path.string()}, "the output path is a directory: name a file (in it, say)");
  }
  if (fs::exists(status) && status.type() != fs::file_type::regular) {
    throw InputError({path.string()}, "refusing to replace the output path, which is " +
                                          non_regular_kind(status.type()) + ", not a regular file");
  }
  const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  if (!fs::is_directory(folder, ec)) {
    throw InputError({path.string()}, "the output folder " + folder.string() + " does not exist");
  }
}

// Writes `content` to a new file `path` (which must not exist: O_EXCL, so that nothing planted there is
// followed); false on any failure, with errno set.
bool write_new_file(const fs::path& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
  if (fd < 0) return false;
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = errno;
      ::close(fd);
      errno = error;
      return false;
    }
    written += static_cast<std::size_t>(n);
  }
  return ::close(fd) == 0;
}

}  // namespace

void write_files_atomically(const std::vector<std::pair<fs::path, std::string>>& files,
                            const std::vector<fs::path>& inputs) {
  // Refuse to write over an input, comparing canonical paths where the files exist, or over anything
  // but a regular file.
  std::error_code ec;
  for (const auto& [path, content] : files) {
    for (const auto& input : inputs) {
      if (fs::exists(path, ec) && fs::exists(input, ec) && fs::equivalent(path, input, ec)) {
        throw InputError({path.string()}, "refusing to write over an input file");
      }
    }
    check_output_path(path);
  }
  // Write every file to a new temporary beside it; on any failure remove all temporaries.
  std::vector<fs::path> temporaries;
  auto remove_temporaries = [&] {
    for (const auto& t : temporaries) fs::remove(t, ec);
  };
  for (const auto& [path, content] : files) {
    fs::path tmp = path;
    tmp += ".tmp." + std::to_string(::getpid());
    fs::remove(tmp, ec);  // A temporary left by an earlier run of the same process id.
    if (!write_new_file(tmp, content)) {
      const std::string reason = std::strerror(errno);
      fs::remove(tmp, ec);
      remove_temporaries();
      throw InputError({path.string()}, "cannot write the output file: " + reason);
    }
    temporaries.push_back(tmp);
  }
  // Rename them into place, each checked again just before (a path may have changed meanwhile).
  for (std::size_t i = 0; i < files.size(); ++i) {
    try {
      check_output_path(files[i].first);
    } catch (const InputError&) {
      remove_temporaries();
      throw;
    }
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
