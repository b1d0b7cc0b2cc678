// Opening a file that a user named (a world, a demonstration, a mesh, an image, a frame file, a program):
// only a regular file is read, so that a directory, a FIFO, a device (the zero or random device), a socket
// or a symbolic-link loop is a clear apo::InputError instead of a hang, an out-of-memory abort or a
// misleading parse error. The check is made on the opened descriptor (no race between check and read)
// and the size limit before anything is read.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace apo::core {

/// The default size limit of a user file, in bytes (1 GiB): far above any file apo ships or writes.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{1} << 30;

/// Throws apo::InputError at `path` unless it names an existing regular file (symbolic links followed)
/// of at most `max_bytes` bytes. `what` names the file's role in the message ("world-model file").
/// The messages say what the path is instead: "is a directory", "is not a regular file (a FIFO)",
/// "does not exist", "is a loop of symbolic links", "is N bytes, more than the limit of M".
void require_input_file(const std::filesystem::path& path, const std::string& what,
                        std::uintmax_t max_bytes = kMaxInputFileBytes);

/// What a path of this type is, for a message: "a directory", "a FIFO", "a character device", "a block
/// device", "a socket", "a symbolic link"; "" for a regular file and for a type not known.
std::string file_type_name(std::filesystem::file_type type);

/// The whole content of the regular file `path` after the checks of require_input_file().
std::string read_input_file(const std::filesystem::path& path, const std::string& what,
                            std::uintmax_t max_bytes = kMaxInputFileBytes);

}  // namespace apo::core
