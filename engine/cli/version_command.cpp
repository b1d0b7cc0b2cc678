// `apo version`: prints the version of apo.
#include <iostream>

#include "engine/cli/command.hpp"

namespace {
void setup_version(CLI::App& apo, apo::cli::Context&) {
  auto* sub = apo.add_subcommand("version", "print the version of apo");
  sub->callback([] { std::cout << "apo 0.1\n"; });
}
}  // namespace
APO_REGISTER_COMMAND(setup_version);
