// `apo plan DEMONSTRATION [--format json|text|urscript] [--out FILE]`: the robot program of a
// demonstration. For each consecutive pair of observations: recognise the task, instantiate its task
// frames with the demons, expand the motion macros. Exit 0 with the program, 1 when some transition has
// no answer (said on standard output; interpenetrating objects among them, as for `apo recognize`), 2 for
// bad input. --trace streams every demon firing to standard error as it happens; --why INSTANCE.SLOT
// explains a slot of the instances the run made.
#include <iostream>

#include "engine/cli/command.hpp"
#include "engine/frames/working_state.hpp"
#include "engine/pipeline/output_files.hpp"
#include "engine/pipeline/plan.hpp"
#include "engine/pipeline/run.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/planning/exporters.hpp"
#include "engine/planning/planner.hpp"

namespace {

namespace fr = apo::frames;

struct PlanOptions {
  apo::cli::CommonOptions common;
  std::string demonstration;
  std::string format = "json";
  std::string out;
};

// The files a demonstration was read from: the demonstration, the warehouse and the observations.
std::vector<std::filesystem::path> input_files(const apo::planning::Demonstration& demonstration) {
  std::vector<std::filesystem::path> inputs{demonstration.file, demonstration.warehouse_file};
  inputs.insert(inputs.end(), demonstration.observation_files.begin(), demonstration.observation_files.end());
  return inputs;
}

void print_no_program(const PlanOptions& o, const apo::pipeline::PlannedDemonstration& planned) {
  const apo::planning::PlanResult& result = *planned.result;
  if (o.common.json) {
    const fr::Value out{
        {"planned", false}, {"observation", result.failed_observation}, {"reason", result.no_answer}};
    std::cout << apo::cli::json_text(out, 2, input_files(*planned.demonstration)) << "\n";
  } else {
    std::cout << "no program: " << result.no_answer << "\n";
  }
}

// The program in the format asked for.
std::string exported(const PlanOptions& o, const apo::planning::Program& program) {
  if (o.format == "text") return apo::planning::export_text(program);
  if (o.format == "urscript") return apo::planning::export_urscript(program);
  return apo::planning::export_json(program);
}

void run_plan(const PlanOptions& o, apo::cli::Context& context) {
  const apo::pipeline::Model model = apo::cli::load_model(o.common);
  apo::pipeline::Run run(model, apo::cli::records_trace(o.common));
  // Plan; the trace streams to standard error as it happens, whatever the outcome.
  apo::cli::stream_trace(o.common, run.trace());
  const apo::pipeline::PlannedDemonstration planned = apo::pipeline::plan(run, o.demonstration);
  const apo::planning::PlanResult& result = *planned.result;
  // --why from the instances the run made, before anything is printed (a bad name prints nothing).
  apo::cli::answer_why(o.common, run.state(), result.found ? "" : "planning stopped: " + result.no_answer);
  if (!result.found) {
    print_no_program(o, planned);
    context.exit_code = apo::cli::kNoAnswer;
    return;
  }
  std::string text;
  try {
    text = exported(o, result.program);
  } catch (const nlohmann::json::type_error& e) {
    if (e.id != 316) throw;  // 316: a string that is not UTF-8, from a user's file.
    apo::cli::refuse_non_utf8_inputs(input_files(*planned.demonstration));
    throw;
  }
  if (o.out.empty()) {
    std::cout << text;
    return;
  }
  apo::pipeline::write_files_atomically({{o.out, text}}, input_files(*planned.demonstration));
}

void setup_plan(CLI::App& apo, apo::cli::Context& context) {
  auto options = std::make_shared<PlanOptions>();
  auto* sub =
      apo.add_subcommand("plan", "the robot program of a demonstration (recognise, instantiate, expand)");
  sub->add_option("DEMONSTRATION", options->demonstration, "the demonstration file")->required();
  sub->add_option("--format", options->format, "json (default), text or urscript")
      ->check(CLI::IsMember({"json", "text", "urscript"}));
  sub->add_option("--out", options->out, "write the program to FILE instead of standard output");
  apo::cli::add_common_options(*sub, options->common);
  sub->callback([options, &context] { run_plan(*options, context); });
}

}  // namespace
APO_REGISTER_COMMAND(setup_plan);
