// `apo plan DEMONSTRATION [--format json|text|urscript] [--out FILE]`: the robot program of a
// demonstration. For each consecutive pair of observations: recognise the task, instantiate its task
// frames with the demons, expand the motion macros. Exit 0 with the program, 1 when some transition has
// no answer (said on standard output; interpenetrating objects among them, as for `apo recognize`), 2 for
// bad input. --trace streams every demon firing to standard error as it happens; --why INSTANCE.SLOT
// explains a slot of the instances the run made.
#include <iostream>

#include "engine/cli/command.hpp"
#include "engine/cli/standard_demons.hpp"
#include "engine/demons/parameters.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/frames/working_state.hpp"
#include "engine/planning/exporters.hpp"
#include "engine/planning/planner.hpp"
#include "engine/recognition/procedure_graph.hpp"

namespace {

namespace fr = apo::frames;

struct PlanOptions {
  apo::cli::CommonOptions common;
  std::string demonstration;
  std::string format = "json";
  std::string out;
};

void run_plan(const PlanOptions& o, apo::cli::Context& context) {
  const auto kb = fr::KnowledgeBase::load(apo::cli::resolve_kb_dir(o.common));
  const apo::demons::PlanningParameters parameters = apo::recognition::Parameters::from_knowledge_base(kb);
  const auto graph = apo::recognition::ProcedureGraph::from_knowledge_base(kb);
  apo::world::ModelCache cache;
  const apo::planning::Demonstration demonstration =
      apo::planning::load_demonstration(o.demonstration, kb, cache);
  fr::WorkingState state(kb, apo::cli::standard_demons(), apo::cli::records_trace(o.common));
  // Plan; the trace streams to standard error as it happens, whatever the outcome.
  apo::cli::stream_trace(o.common, state.trace());
  const apo::planning::PlanResult result =
      apo::planning::plan_demonstration(demonstration, state, parameters, graph);
  // --why from the instances the run made, before anything is printed (a bad name prints nothing).
  apo::cli::answer_why(o.common, state, result.found ? "" : "planning stopped: " + result.no_answer);
  if (!result.found) {
    if (o.common.json) {
      std::cout << fr::Value{{"planned", false},
                             {"observation", result.failed_observation},
                             {"reason", result.no_answer}}
                       .dump(2)
                << "\n";
    } else {
      std::cout << "no program: " << result.no_answer << "\n";
    }
    context.exit_code = apo::cli::kNoAnswer;
    return;
  }
  // The program in the format asked for.
  std::string text;
  if (o.format == "text") {
    text = apo::planning::export_text(result.program);
  } else if (o.format == "urscript") {
    text = apo::planning::export_urscript(result.program);
  } else {
    text = apo::planning::export_json(result.program);
  }
  if (o.out.empty()) {
    std::cout << text;
    return;
  }
  std::vector<std::filesystem::path> inputs{demonstration.file, demonstration.warehouse_file};
  inputs.insert(inputs.end(), demonstration.observation_files.begin(), demonstration.observation_files.end());
  apo::cli::write_files_atomically({{o.out, text}}, inputs);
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
