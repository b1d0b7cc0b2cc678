#include "engine/pipeline/output_files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "engine/core/input_error.hpp"
#include "engine/core/input_file.hpp"

namespace apo::pipeline {

namespace fs = std::filesystem;

namespace {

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
    const std::string kind = core::file_type_name(status.type());
    throw InputError({path.string()},
                     "refusing to replace the output path, which is " +
                         (kind.empty() ? "not a regular file" : kind + ", not a regular file"));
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

void write_files_into_folder(const fs::path& folder,
                             const std::vector<std::pair<fs::path, std::string>>& files,
                             const std::vector<fs::path>& inputs) {
  std::error_code ec;
  const bool made = !fs::exists(folder, ec);
  // The folders made here (`folder`, and those of the files beneath it), removed again on failure.
  std::vector<fs::path> made_folders;
  const auto remove_made = [&] {
    if (made) fs::remove_all(folder, ec);
    for (auto it = made_folders.rbegin(); it != made_folders.rend(); ++it) fs::remove(*it, ec);
  };
  fs::create_directories(folder, ec);
  if (ec) throw InputError({folder.string()}, "cannot create the output folder: " + ec.message());
  for (const auto& [path, content] : files) {
    const fs::path parent = path.parent_path();
    if (fs::exists(parent, ec)) continue;
    fs::create_directories(parent, ec);
    if (ec) {
      const std::string reason = ec.message();
      remove_made();
      throw InputError({parent.string()}, "cannot create the output folder: " + reason);
    }
    made_folders.push_back(parent);
  }
  try {
    write_files_atomically(files, inputs);
  } catch (...) {
    remove_made();
    throw;
  }
}

}  // namespace apo::pipeline
