// Output files written so that nothing partial is ever left behind: every file of one command is
// written to a temporary beside it and renamed into place at the end, or none is.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace apo::pipeline {

/// Writes each (path, content) pair so that either all files are complete or none is left: each is
/// written to a new temporary file in the same folder and renamed at the end. Refuses (InputError) to
/// write over any path in `inputs`, over anything but a regular file (a symbolic link, a FIFO, a device
/// or socket keeps what it is), to a directory, or into a folder that does not exist.
void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files,
                            const std::vector<std::filesystem::path>& inputs = {});

/// Writes the files, all in or under folder `folder`, as write_files_atomically does, first creating
/// `folder` and the files' folders beneath it where missing; the folders made here are removed again
/// when writing fails. Throws InputError when a folder cannot be made, and as write_files_atomically.
void write_files_into_folder(const std::filesystem::path& folder,
                             const std::vector<std::pair<std::filesystem::path, std::string>>& files,
                             const std::vector<std::filesystem::path>& inputs = {});

}  // namespace apo::pipeline
