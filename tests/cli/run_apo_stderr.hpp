// Runs the `apo` binary with its standard error a pseudo-terminal (openpty) or a pipe, for the tests of
// what a command shows on a terminal only. Standard output goes to a file, standard input is empty.
#pragma once

#include <fcntl.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/cli/run_apo.hpp"

namespace apo::testing {

/// Runs APO_BINARY with `args`; standard error is the slave side of a new pseudo-terminal when
/// `terminal`, else the write end of a pipe. Returns the exit code, standard output, and everything
/// read from standard error's other end.
inline RunResult run_apo_with_stderr(const std::vector<std::string>& args, bool terminal) {
  const ScratchFolder dir("run-stderr");
  const std::filesystem::path out = dir / "out";
  int reader = -1, writer = -1;
  if (terminal) {
    if (::openpty(&reader, &writer, nullptr, nullptr, nullptr) != 0)
      throw std::runtime_error("openpty failed");
  } else {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    reader = fds[0];
    writer = fds[1];
  }
  const pid_t child = ::fork();
  if (child == 0) {
    // The child: stdin empty, stdout the file, stderr the terminal or the pipe.
    const int in = ::open("/dev/null", O_RDONLY);
    const int file = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(in, 0);
    ::dup2(file, 1);
    ::dup2(writer, 2);
    ::close(reader);
    std::vector<char*> argv{const_cast<char*>(APO_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(APO_BINARY, argv.data());
    ::_exit(127);
  }
  // The parent reads standard error until the child has closed it (EOF for a pipe, EIO for a terminal).
  ::close(writer);
  RunResult result;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(reader, buffer, sizeof buffer);
    if (n > 0) {
      result.err.append(buffer, static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;
    }
  }
  ::close(reader);
  int status = 0;
  ::waitpid(child, &status, 0);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_text(out);
  return result;
}

}  // namespace apo::testing
