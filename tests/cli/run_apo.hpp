// Runs the `apo` binary built by this tree as a child process, for end-to-end tests of the command.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/scratch_folder.hpp"

namespace apo::testing {

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs APO_BINARY with `args` (each quoted for the shell), feeding `input` on standard input.
inline RunResult run_apo(const std::vector<std::string>& args, const std::string& input = "") {
  namespace fs = std::filesystem;
  const ScratchFolder dir("run");
  const fs::path in = dir / "in", out = dir / "out", err = dir / "err";
  { std::ofstream(in, std::ios::binary) << input; }
  std::string command = "'" APO_BINARY "'";
  for (const auto& a : args) {
    std::string quoted = "'";
    for (char c : a) quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
    command += " " + quoted + "'";
  }
  command += " < '" + in.string() + "' > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  RunResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_text(out);
  result.err = read_text(err);
  return result;
}

}  // namespace apo::testing
