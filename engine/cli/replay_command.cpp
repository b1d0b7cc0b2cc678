// `apo replay PROGRAM DEMONSTRATION [--json]`: executes a robot program kinematically on the
// demonstration's world models and says whether it reproduces the observed assembly. Exit 0 when it
// does, 1 when it does not (with the reason), 2 for bad input. With --json: {"reproduced", "reason"
// (when false), "log"}.
#include <iostream>

#include "engine/cli/command.hpp"
#include "engine/frames/value.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/planning/program.hpp"
#include "engine/planning/replay.hpp"

namespace {

namespace fr = apo::frames;

struct ReplayOptions {
  apo::cli::CommonOptions common;
  std::string program;
  std::string demonstration;
};

void run_replay(const ReplayOptions& o, apo::cli::Context& context) {
  const apo::pipeline::Model model = apo::cli::load_model(o.common);
  const apo::planning::Program program = apo::planning::load_program(o.program);
  const apo::planning::Demonstration demonstration =
      apo::planning::load_demonstration(o.demonstration, model.kb(), model.cache());
  const apo::planning::ReplayResult result =
      apo::planning::replay(program, demonstration, model.parameters());
  if (o.common.json) {
    fr::Value out{{"reproduced", result.reproduced}, {"program", program.name}, {"log", result.log}};
    if (!result.reproduced) out["reason"] = result.reason;
    std::cout << apo::cli::json_text(out, 2, {o.program, o.demonstration}) << "\n";
  } else {
    for (const std::string& line : result.log) std::cout << line << "\n";
    std::cout << (result.reproduced ? "reproduced\n" : "not reproduced: " + result.reason + "\n");
  }
  if (!result.reproduced) context.exit_code = apo::cli::kNoAnswer;
}

void setup_replay(CLI::App& apo, apo::cli::Context& context) {
  auto options = std::make_shared<ReplayOptions>();
  auto* sub = apo.add_subcommand("replay", "execute a robot program on a demonstration's world models");
  sub->add_option("PROGRAM", options->program, "the program (JSON, as apo plan writes it)")->required();
  sub->add_option("DEMONSTRATION", options->demonstration, "the demonstration file")->required();
  apo::cli::add_common_options(*sub, options->common);
  sub->callback([options, &context] { run_replay(*options, context); });
}

}  // namespace
APO_REGISTER_COMMAND(setup_replay);
