// The demonstration an observation makes, as it is written into its folder DIR: warehouse.yaml,
// world-0000.yaml (the initial world), world-NNNN.yaml after each task, and demonstration.yaml naming
// them (the demonstration file of DESIGN.md), every path relative to DIR.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace apo::planning {
struct Demonstration;
}

namespace apo::pipeline {

struct ObservedCapture;

/// "world-0003.yaml": the file name of the world after task `index` (0: the initial world).
std::string world_file_name(std::size_t index);

/// The demonstration file's text: its name, the warehouse file and the observation files, in YAML.
std::string demonstration_yaml(const std::string& name, const std::string& warehouse,
                               const std::vector<std::string>& observations);

/// The files of the demonstration of `observed` (which must be complete) as they will be in folder
/// `out`: (path, content) pairs, mesh references rewritten relative to `out`.
std::vector<std::pair<std::filesystem::path, std::string>> demonstration_files(
    const ObservedCapture& observed, const std::filesystem::path& out);

/// The demonstration of `observed` in memory, as loading the files in `out` would give it.
planning::Demonstration observed_demonstration(const ObservedCapture& observed,
                                               const std::filesystem::path& out);

/// Writes the demonstration of `observed` into folder `out` (created if needed), with the `extra`
/// (path, content) pairs (paths in or under `out`; their folders are created too), all at once or not
/// at all (output_files.hpp's write_files_into_folder: the folders made are removed again when writing
/// fails). Returns the path of the demonstration file. Throws apo::InputError when it cannot write, or
/// would write over an input.
std::filesystem::path write_demonstration(
    const ObservedCapture& observed, const std::filesystem::path& out,
    const std::vector<std::pair<std::filesystem::path, std::string>>& extra = {});

}  // namespace apo::pipeline
