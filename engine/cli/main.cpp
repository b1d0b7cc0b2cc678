// The `apo` command: parses the command line, runs the chosen subcommand, and turns the outcome into the
// exit status of DESIGN.md (0 done, 1 no answer, 2 bad input or usage; 3 an internal error of ours).
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "engine/cli/command.hpp"
#include "engine/core/input_error.hpp"

int main(int argc, char** argv) {
  CLI::App apo{"apo: Assembly Plan from Observation"};
  apo.require_subcommand(1);
  apo::cli::Context context;
  for (auto setup : apo::cli::detail::registry()) setup(apo, context);
  // `--trace json` is read as `--trace=json`.
  std::vector<std::string> args = apo::cli::detail::join_trace_value(argc, argv);
  std::vector<char*> arg_pointers;
  for (auto& a : args) arg_pointers.push_back(a.data());
  try {
    apo.parse(static_cast<int>(arg_pointers.size()), arg_pointers.data());
  } catch (const CLI::ParseError& e) {
    const int code = apo.exit(e);
    return code == 0 ? apo::cli::kDone : apo::cli::kBadInput;
  } catch (const apo::InputError& e) {
    std::cout.flush();
    std::cerr << e.what() << "\n";
    return apo::cli::kBadInput;
  } catch (const std::exception& e) {
    std::cout.flush();
    std::cerr << "apo: internal error: " << e.what() << "\n";
    return apo::cli::kInternalError;
  }
  return context.exit_code;
}
