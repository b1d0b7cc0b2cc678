#include "engine/core/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "engine/core/input_error.hpp"

namespace apo::core {

namespace {

// What a path that is not a regular file is, for the message.
std::string kind_of(mode_t mode) {
  namespace fs = std::filesystem;
  if (S_ISDIR(mode)) return "is a directory";
  const fs::file_type type = S_ISFIFO(mode)   ? fs::file_type::fifo
                             : S_ISCHR(mode)  ? fs::file_type::character
                             : S_ISBLK(mode)  ? fs::file_type::block
                             : S_ISSOCK(mode) ? fs::file_type::socket
                                              : fs::file_type::unknown;
  const std::string name = file_type_name(type);
  return name.empty() ? "is not a regular file" : "is not a regular file (" + name + ")";
}

// Why opening or examining a path failed, for the message.
std::string reason_of(int error) {
  switch (error) {
    case ENOENT:
      return "does not exist";
    case ENOTDIR:
      return "does not exist (a part of its path is not a folder)";
    case ELOOP:
      return "is a loop of symbolic links (too many levels of symbolic links)";
    case EACCES:
      return "cannot be read (permission denied)";
    default:
      return std::string("cannot be opened (") + std::strerror(error) + ")";
  }
}

[[noreturn]] void refuse(const std::filesystem::path& path, const std::string& what, const std::string& why) {
  throw InputError({path.string()}, "the " + what + " " + why);
}

void check_status(const std::filesystem::path& path, const std::string& what, const struct stat& status,
                  std::uintmax_t max_bytes) {
  if (!S_ISREG(status.st_mode)) refuse(path, what, kind_of(status.st_mode));
  if (static_cast<std::uintmax_t>(status.st_size) > max_bytes) {
    refuse(path, what,
           "is " + std::to_string(status.st_size) + " bytes, more than the limit of " +
               std::to_string(max_bytes));
  }
}

// An open descriptor that closes itself.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

// Opens `path` for reading once stat() (which opens nothing: no device is touched) says it is a regular
// file, then checks the opened descriptor again in case the path changed in between.
void open_checked(const std::filesystem::path& path, const std::string& what, std::uintmax_t max_bytes,
                  Descriptor& descriptor) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) refuse(path, what, reason_of(errno));
  check_status(path, what, status, max_bytes);
  // Non-blocking, so that a FIFO swapped in after stat() cannot make the open wait for a writer.
  descriptor.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (descriptor.fd < 0) refuse(path, what, reason_of(errno));
  if (::fstat(descriptor.fd, &status) != 0) refuse(path, what, reason_of(errno));
  check_status(path, what, status, max_bytes);
}

}  // namespace

std::string file_type_name(std::filesystem::file_type type) {
  using std::filesystem::file_type;
  switch (type) {
    case file_type::directory:
      return "a directory";
    case file_type::fifo:
      return "a FIFO";
    case file_type::character:
      return "a character device";
    case file_type::block:
      return "a block device";
    case file_type::socket:
      return "a socket";
    case file_type::symlink:
      return "a symbolic link";
    default:
      return "";
  }
}

void require_input_file(const std::filesystem::path& path, const std::string& what,
                        std::uintmax_t max_bytes) {
  Descriptor descriptor;
  open_checked(path, what, max_bytes, descriptor);
}

std::string read_input_file(const std::filesystem::path& path, const std::string& what,
                            std::uintmax_t max_bytes) {
  Descriptor descriptor;
  open_checked(path, what, max_bytes, descriptor);
  // Read to the end, never past the limit (a file may grow while it is read, or report no size).
  std::string content;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(descriptor.fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      refuse(path, what, std::string("cannot be read (") + std::strerror(errno) + ")");
    }
    if (n == 0) break;
    if (content.size() + static_cast<std::size_t>(n) > max_bytes) {
      refuse(path, what, "is more than the limit of " + std::to_string(max_bytes) + " bytes");
    }
    content.append(buffer, static_cast<std::size_t>(n));
  }
  return content;
}

}  // namespace apo::core
