// `apo kb list/show/query/instantiate/check/graph/tree/demons`: the knowledge base from the command line.
#include <iostream>
#include <map>
#include <set>

#include "engine/cli/command.hpp"
#include "engine/demons/assembly_demons.hpp"
#include "engine/frames/frames.hpp"
#include "engine/pipeline/output_files.hpp"
#include "engine/planning/macro_steps.hpp"
#include "engine/recognition/gripper.hpp"
#include "engine/recognition/task_model_choice.hpp"
#include "engine/view/procedure_graph_svg.hpp"

namespace {

namespace fr = apo::frames;
using apo::cli::CommonOptions;
using fr::Value;

// Options of every kb subcommand, alive for the whole run.
struct KbOptions {
  CommonOptions common;
  std::string is_a;
  std::string svg;  // kb graph --svg FILE
  std::string frame;
  std::vector<std::string> where;
  std::vector<std::string> select;
  std::vector<std::string> set;
  std::vector<std::string> get;
  std::string uses_demon;
  std::string has_facet;
  bool all = false;
  bool markdown = false;
  std::string demon;
};

const char* const kQueryHelp =
    "frames is-a F whose slots have given values, or that use a demon or a facet. Every condition "
    "must hold:\n"
    "  --is-a F            frames that are (transitively) is-a F\n"
    "  --where SLOT=VALUE  the slot's static value (its value, else its default, inherited or not) equals "
    "VALUE\n"
    "  --uses-demon NAME   a slot, own or inherited, names demon NAME in if-needed or if-added\n"
    "  --has-facet FACET   a slot, own or inherited, gives FACET (value, default, if-needed, if-added, "
    "type, doc, required, units, args)\n"
    "Output: one line per frame, FRAME then a tab-separated column per --select slot (its static value, "
    "else the facet a read would use: 'if-needed DEMON'), then, with --uses-demon or --has-facet, the "
    "matching slots separated by commas. With --json, an array of {frame, SLOT: value, ..., slots}; a "
    "selected slot that only a demon fills is {\"if-needed\": DEMON}. A slot or facet that nothing "
    "declares is bad input (exit 2) with the nearest name.";

// The standard demon registry (engine/demons), built once and read-only: kb check, query and demons
// need it without a sound knowledge base, so without a pipeline::Model.
const fr::DemonRegistry& standard_registry() {
  static const fr::DemonRegistry registry = apo::demons::standard_demons();
  return registry;
}

std::vector<std::string> split_commas(const std::vector<std::string>& items) {
  std::vector<std::string> out;
  for (const auto& item : items) {
    std::size_t start = 0;
    while (start <= item.size()) {
      const auto comma = item.find(',', start);
      const auto end = comma == std::string::npos ? item.size() : comma;
      if (end > start) out.push_back(item.substr(start, end - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return out;
}

void run_list(const KbOptions& o) {
  const auto kb = fr::KnowledgeBase::load(apo::cli::resolve_kb_dir(o.common));
  std::vector<const fr::Frame*> frames = kb.frames();
  if (!o.is_a.empty()) frames = kb.descendants(kb.frame(o.is_a));
  if (o.common.json) {
    Value out = Value::array();
    for (const fr::Frame* f : frames) {
      Value parents = Value::array();
      for (const fr::Frame* p : f->parents()) parents.push_back(p->name());
      out.push_back({{"frame", f->name()}, {"is-a", parents}, {"where", f->where().str()}});
    }
    std::cout << out.dump(2) << "\n";
    return;
  }
  for (const fr::Frame* f : frames) std::cout << f->name() << "\n";
}

// The facet a read of the slot uses (value, else if-needed, else default), as show prints it.
Value show_slot(const fr::EffectiveSlot& s) {
  Value j = Value::object();
  const fr::SlotDefinition* from = s.first;
  if (s.value != nullptr) {
    j["value"] = s.value->value->value;
    from = s.value;
  } else if (s.if_needed != nullptr) {
    j["if-needed"] = s.if_needed->if_needed->demon;
    from = s.if_needed;
    if (!from->args.empty()) {
      Value args = Value::object();
      for (const auto& a : from->args) args[a.name] = a.is_slot ? Value(a.slot) : a.constant;
      j["args"] = args;
    }
  } else if (s.default_value != nullptr) {
    j["default"] = s.default_value->default_value->value;
    from = s.default_value;
  }
  j["from"] = from->frame->name();
  j["where"] = from->where.str();
  if (s.if_needed != nullptr && s.value != nullptr) j["shadowed-if-needed"] = s.if_needed->if_needed->demon;
  if (s.default_value != nullptr && !j.contains("default"))
    j["default-value"] = s.default_value->default_value->value;
  if (s.if_added != nullptr) j["if-added"] = s.if_added->if_added->demon;
  if (s.type != nullptr) j["type"] = s.type->type->value;
  if (s.units != nullptr) j["units"] = s.units->units->value;
  if (s.required != nullptr && s.required->required->value) j["required"] = true;
  if (s.doc != nullptr) j["doc"] = s.doc->doc->value;
  return j;
}

void run_show(const KbOptions& o) {
  const auto kb = fr::KnowledgeBase::load(apo::cli::resolve_kb_dir(o.common));
  const fr::Frame& f = kb.frame(o.frame);
  Value lin = Value::array();
  for (const fr::Frame* a : f.linearisation()) lin.push_back(a->name());
  if (o.common.json) {
    Value slots = Value::object();
    for (const auto& s : f.slots()) slots[s.name] = show_slot(s);
    Value out = {
        {"frame", f.name()}, {"is-a", lin}, {"doc", f.doc()}, {"where", f.where().str()}, {"slots", slots}};
    if (f.is_abstract()) out["abstract"] = true;
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << "frame " << f.name() << "  (" << f.where().str() << ")\n";
  std::cout << "is-a:";
  for (std::size_t i = 1; i < f.linearisation().size(); ++i) std::cout << " " << f.linearisation()[i]->name();
  std::cout << "\n";
  if (!f.doc().empty()) std::cout << "doc: " << f.doc() << "\n";
  if (f.is_abstract()) std::cout << "abstract: true\n";
  std::cout << "slots:\n";
  for (const auto& s : f.slots()) {
    const Value j = show_slot(s);
    std::string what;
    if (j.contains("value")) what = "value " + fr::short_text(j["value"]);
    if (j.contains("if-needed")) {
      what = "if-needed " + j["if-needed"].get<std::string>();
      if (j.contains("args")) what += " " + j["args"].dump();
    }
    if (j.contains("default")) what = "default " + fr::short_text(j["default"]);
    if (what.empty()) what = "(no value)";
    if (j.contains("type")) what += "  type " + j["type"].get<std::string>();
    if (j.contains("units")) what += "  units " + j["units"].get<std::string>();
    if (j.contains("required")) what += "  required";
    if (j.contains("if-added")) what += "  if-added " + j["if-added"].get<std::string>();
    std::cout << "  " << s.name << ": " << what << "  from " << j["from"].get<std::string>() << " ("
              << j["where"].get<std::string>() << ")\n";
  }
}

void run_query(const KbOptions& o) {
  const auto kb = fr::KnowledgeBase::load(apo::cli::resolve_kb_dir(o.common));
  fr::FrameQuery q;
  q.is_a = o.is_a;
  for (const auto& w : o.where) q.where.push_back(fr::parse_condition(w));
  q.select = split_commas(o.select);
  q.has_facet = o.has_facet;
  q.uses_demon = o.uses_demon;
  // A demon is known when it is registered or some frame names it.
  if (!q.uses_demon.empty() && standard_registry().find(q.uses_demon) == nullptr) {
    std::vector<std::string> names;
    for (const fr::Demon* d : standard_registry().all()) names.push_back(d->name);
    throw apo::InputError({"--uses-demon"},
                          "unknown demon '" + q.uses_demon + "'" +
                              fr::did_you_mean_or_list(q.uses_demon, names, "registered demons"));
  }
  const bool matching = !q.uses_demon.empty() || !q.has_facet.empty();
  const auto rows = fr::run_query(kb, q);
  if (o.common.json) {
    Value out = Value::array();
    for (const auto& r : rows) {
      Value row = {{"frame", r.frame->name()}};
      for (std::size_t i = 0; i < q.select.size(); ++i) {
        row[q.select[i]] =
            r.selected_facet[i].empty()
                ? r.selected[i]
                : Value{{"if-needed", r.selected_facet[i].substr(std::string("if-needed ").size())}};
      }
      if (matching) row["slots"] = r.matched_slots;
      out.push_back(row);
    }
    std::cout << out.dump(2) << "\n";
    return;
  }
  for (const auto& r : rows) {
    std::cout << r.frame->name();
    for (std::size_t i = 0; i < r.selected.size(); ++i)
      std::cout << "\t"
                << (r.selected_facet[i].empty() ? fr::short_text(r.selected[i]) : r.selected_facet[i]);
    if (matching) {
      std::string slots;
      for (const auto& m : r.matched_slots) slots += (slots.empty() ? "" : ",") + m;
      std::cout << "\t" << slots;
    }
    std::cout << "\n";
  }
}

void run_instantiate(const KbOptions& o) {
  const auto kb = fr::KnowledgeBase::load(apo::cli::resolve_kb_dir(o.common));
  fr::WorkingState state(kb, standard_registry());
  apo::cli::stream_trace(o.common, state.trace());
  // Make the instance, set what was asked, then read.
  const fr::InstanceId id = [&] {
    const fr::TraceReason reason(state.trace(), "kb instantiate " + o.frame);
    return state.make_instance(o.frame);
  }();
  const std::string name = state.name(id);
  for (const auto& s : o.set) {
    const fr::TraceReason reason(state.trace(), "kb instantiate --set " + s);
    const auto c = fr::parse_condition(s, "--set");
    state.set(id, c.slot, c.value, {fr::ValueSource::kUser, {"--set " + s}});
  }
  Value slots = Value::object();
  for (const auto& slot : split_commas(o.get)) {
    const fr::TraceReason reason(state.trace(), "kb instantiate --get " + slot);
    slots[slot] = state.get(id, slot);
  }
  apo::cli::answer_why(o.common, state);
  if (o.common.json) {
    std::cout << Value{{"instance", name}, {"slots", slots}}.dump(2) << "\n";
    return;
  }
  if (slots.empty()) std::cout << name << "\n";
  for (const auto& [slot, value] : slots.items())
    std::cout << name << "." << slot << " = " << value.dump() << "\n";
}

void run_check(const KbOptions& o, apo::cli::Context& context) {
  const auto dir = apo::cli::resolve_kb_dir(o.common);
  auto diagnostics = fr::check_directory(dir, standard_registry());
  // Task models that recognition could not choose between (engine/recognition/task_model_choice.hpp),
  // gripper frames with impossible values and object frames naming no gripper (gripper.hpp), and macro
  // steps with keys no command takes (engine/planning/macro_steps.hpp).
  if (!fr::has_errors(diagnostics)) {
    const auto loaded = fr::KnowledgeBase::load(dir);
    const auto choices = apo::recognition::check_task_model_choices(loaded);
    diagnostics.insert(diagnostics.end(), choices.begin(), choices.end());
    const auto grippers = apo::recognition::gripper_diagnostics(loaded);
    diagnostics.insert(diagnostics.end(), grippers.begin(), grippers.end());
    apo::planning::append_macro_diagnostics(dir, diagnostics);
  }
  std::size_t errors = 0, warnings = 0;
  for (const auto& d : diagnostics) (d.severity == fr::Diagnostic::Severity::kError ? errors : warnings)++;
  if (o.common.json) {
    Value out = Value::array();
    for (const auto& d : diagnostics) {
      out.push_back({{"file", d.where.file},
                     {"line", d.where.line},
                     {"column", d.where.column},
                     {"severity", d.severity == fr::Diagnostic::Severity::kError ? "error" : "warning"},
                     {"message", d.message}});
    }
    std::cout << out.dump(2) << "\n";
  } else {
    for (const auto& d : diagnostics) std::cerr << d.str() << "\n";
    if (errors == 0) {
      const auto kb = fr::KnowledgeBase::load(dir);
      std::cout << "kb " << dir.string() << ": " << kb.size() << " frames in " << kb.files().size()
                << " files, " << warnings << (warnings == 1 ? " warning" : " warnings") << "\n";
    }
  }
  if (errors > 0) context.exit_code = apo::cli::kBadInput;
}

// One arc of the procedure graph: a task model with its start and end relations.
struct GraphEdge {
  const fr::Frame* task = nullptr;
  std::string start, end, action, kind;
};

// The procedure graph: one node per relation met as start or end of a task model, one edge per task
// model. Transport and disassembly models (kind other than assembly) only with --all.
void run_graph(const KbOptions& o) {
  const auto kb = fr::KnowledgeBase::load(apo::cli::resolve_kb_dir(o.common));
  const std::string root = o.is_a.empty() ? "task-model" : o.is_a;
  const auto tasks = kb.descendants(kb.frame(root));
  auto text = [](const Value* v) {
    return v == nullptr ? std::string() : fr::short_text(*v, std::string::npos);
  };
  std::set<std::string> nodes;
  std::vector<GraphEdge> edges;
  for (const fr::Frame* t : tasks) {
    const Value* start = t->static_value("start-relation");
    const Value* end = t->static_value("end-relation");
    if (start == nullptr || end == nullptr) continue;
    GraphEdge e{t, text(start), text(end), text(t->static_value("action")), text(t->static_value("kind"))};
    if (!o.all && !e.kind.empty() && e.kind != "assembly") continue;
    nodes.insert(e.start);
    nodes.insert(e.end);
    edges.push_back(std::move(e));
  }
  if (!o.svg.empty()) {
    // The same edges, laid out by Graphviz's library and written atomically; nothing on standard output.
    std::vector<apo::view::GraphArc> arcs;
    for (const auto& e : edges) arcs.push_back({e.task->name(), e.start, e.end, e.action, false});
    apo::pipeline::write_files_atomically({{o.svg, apo::view::procedure_graph_svg(arcs)}});
    return;
  }
  if (o.common.json) {
    Value out = {{"nodes", Value::array()}, {"edges", Value::array()}};
    for (const auto& n : nodes) out["nodes"].push_back(n);
    for (const auto& e : edges) {
      out["edges"].push_back({{"task-model", e.task->name()},
                              {"start", e.start},
                              {"end", e.end},
                              {"action", e.action},
                              {"kind", e.kind}});
    }
    std::cout << out.dump(2) << "\n";
    return;
  }
  auto escape = [](const std::string& s) {
    std::string out;
    for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return out;
  };
  auto quote = [&](const std::string& s) { return "\"" + escape(s) + "\""; };
  std::cout << "digraph procedure {\n";
  for (const auto& n : nodes) std::cout << "  " << quote(n) << ";\n";
  for (const auto& e : edges) {
    std::cout << "  " << quote(e.start) << " -> " << quote(e.end) << " [label=\"" << escape(e.task->name())
              << "\\n"
              << escape(e.action.empty() ? "?" : e.action) << "\"];\n";
  }
  std::cout << "}\n";
}

// A frame's doc on one line (a literal block's line breaks become spaces).
std::string one_line(const std::string& doc) {
  std::string line = doc;
  while (!line.empty() && line.back() == '\n') line.pop_back();
  for (char& c : line) {
    if (c == '\n') c = ' ';
  }
  return line;
}

// The is-a hierarchy below `root` (or below every frame without parents), as browse-classes shows it:
// a frame with several parents appears under each, marked '*'.
void run_tree(const KbOptions& o) {
  const auto kb = fr::KnowledgeBase::load(apo::cli::resolve_kb_dir(o.common));
  std::map<const fr::Frame*, std::vector<const fr::Frame*>> children;
  std::vector<const fr::Frame*> roots;
  for (const fr::Frame* f : kb.frames()) {
    for (const fr::Frame* p : f->parents()) children[p].push_back(f);
    if (f->parents().empty()) roots.push_back(f);
  }
  if (!o.is_a.empty()) roots = {&kb.frame(o.is_a)};
  auto json_of = [&](auto&& self, const fr::Frame* f) -> Value {
    Value j = {{"frame", f->name()}, {"doc", one_line(f->doc())}, {"children", Value::array()}};
    for (const fr::Frame* c : children[f]) j["children"].push_back(self(self, c));
    return j;
  };
  auto print = [&](auto&& self, const fr::Frame* f, int depth) -> void {
    std::cout << std::string(static_cast<std::size_t>(2 * depth), ' ') << f->name()
              << (f->parents().size() > 1 ? "*" : "");
    const std::string doc = one_line(f->doc());
    if (!doc.empty()) std::cout << "  -- " << doc;
    std::cout << "\n";
    for (const fr::Frame* c : children[f]) self(self, c, depth + 1);
  };
  if (o.common.json) {
    Value out = Value::array();
    for (const fr::Frame* r : roots) out.push_back(json_of(json_of, r));
    std::cout << out.dump(2) << "\n";
    return;
  }
  for (const fr::Frame* r : roots) print(print, r, 0);
}

// The argument list of a demon as the Markdown table prints it.
std::string markdown_args(const fr::Demon& d) {
  std::string out;
  for (const auto& a : d.arguments) {
    out += (out.empty() ? "" : "; ") + ("`" + a.name + "`") + " (" + a.type +
           (a.required ? "" : ", optional") + "): " + a.doc;
  }
  return out;
}

std::string markdown_cell(std::string text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// kb/DEMONS.md: the registry as a Markdown table.
std::string demons_markdown(const apo::frames::DemonRegistry& registry) {
  std::string out =
      "# The demons the knowledge base names\n"
      "\n"
      "Generated by `apo kb demons --markdown` from the demon registry (engine/demons/assembly_demons.cpp,\n"
      "engine/frames/generic_demons.cpp): do not edit by hand; a test fails when this file differs from the\n"
      "registry. Every `if-needed` or `if-added` facet in `kb/` names one of these demons. `args` values "
      "that\n"
      "name a slot of the same frame are read from that slot (which may fire its own demon); other values "
      "are\n"
      "constants; an argument of type `slot` is read as written (the slot's name). Poses are object poses "
      "in\n"
      "the world (`X_WB`), directions unit vectors in the world, lengths metres. \"The run\" is one\n"
      "recognition or planning run: its pre, post and warehouse world models, the manipulated object, and "
      "the\n"
      "path of task models recognition found.\n"
      "\n"
      "| demon | args | returns | meaning |\n"
      "|---|---|---|---|\n";
  for (const apo::frames::Demon* d : registry.all()) {
    out += "| `" + d->name + "` | " + markdown_cell(markdown_args(*d)) + " | " + d->returns.type +
           (d->returns.doc.empty() ? "" : ": " + markdown_cell(d->returns.doc)) + " | " +
           markdown_cell(d->doc) + " |\n";
  }
  return out;
}

Value demon_json(const fr::Demon& d) {
  Value args = Value::array();
  for (const auto& a : d.arguments)
    args.push_back({{"name", a.name}, {"type", a.type}, {"required", a.required}, {"doc", a.doc}});
  return {{"demon", d.name},
          {"args", args},
          {"returns", {{"type", d.returns.type}, {"doc", d.returns.doc}}},
          {"doc", d.doc}};
}

void print_demon(const fr::Demon& d) {
  std::cout << d.name << " -> " << d.returns.type << "\n  " << d.doc << "\n";
  for (const auto& a : d.arguments) {
    std::cout << "  arg " << a.name << " (" << a.type << (a.required ? ", required" : ", optional") << ")"
              << (a.doc.empty() ? "" : ": " + a.doc) << "\n";
  }
  std::cout << "  returns " << d.returns.type << (d.returns.doc.empty() ? "" : ": " + d.returns.doc) << "\n";
}

void run_demons(const KbOptions& o) {
  const fr::DemonRegistry& registry = standard_registry();
  if (o.markdown) {
    std::cout << demons_markdown(registry);
    return;
  }
  std::vector<const fr::Demon*> demons = registry.all();
  if (!o.demon.empty()) {
    const fr::Demon* d = registry.find(o.demon);
    if (d == nullptr) {
      std::vector<std::string> names;
      for (const fr::Demon* x : demons) names.push_back(x->name);
      throw apo::InputError({}, "unknown demon '" + o.demon + "'" +
                                    fr::did_you_mean_or_list(o.demon, names, "registered demons"));
    }
    demons = {d};
  }
  if (o.common.json) {
    Value out = Value::array();
    for (const fr::Demon* d : demons) out.push_back(demon_json(*d));
    std::cout << (o.demon.empty() ? out : out.front()).dump(2) << "\n";
    return;
  }
  for (std::size_t i = 0; i < demons.size(); ++i) {
    if (i > 0) std::cout << "\n";
    print_demon(*demons[i]);
  }
}

void setup_kb(CLI::App& apo, apo::cli::Context& context) {
  static KbOptions o;
  auto* kb =
      apo.add_subcommand("kb",
                         "list, show, query, check the knowledge base; draw the procedure graph and the "
                         "is-a tree; list the demons");
  kb->require_subcommand(1);

  auto* list = kb->add_subcommand("list", "list the frames");
  apo::cli::add_common_options(*list, o.common);
  list->add_option("--is-a", o.is_a, "only frames that are (transitively) is-a this frame");
  list->callback([] { run_list(o); });

  auto* show = kb->add_subcommand("show", "show a frame with its inherited slots and where each came from");
  apo::cli::add_common_options(*show, o.common);
  show->add_option("frame", o.frame, "the frame")->required();
  show->callback([] { run_show(o); });

  auto* query = kb->add_subcommand("query", kQueryHelp);
  apo::cli::add_common_options(*query, o.common);
  query->add_option("--is-a", o.is_a, "frames that are (transitively) is-a this frame");
  query->add_option("--where", o.where, "SLOT=VALUE (repeatable; inherited values and defaults count)");
  query->add_option("--select", o.select, "SLOT,... to print for each frame");
  query->add_option("--uses-demon", o.uses_demon,
                    "only frames with a slot (own or inherited) naming this demon");
  query->add_option("--has-facet", o.has_facet,
                    "only frames with a slot (own or inherited) giving this facet");
  query->callback([] { run_query(o); });

  auto* inst = kb->add_subcommand("instantiate", "make an instance by hand and read slots, firing demons");
  apo::cli::add_common_options(*inst, o.common);
  inst->add_option("frame", o.frame, "the frame to instantiate")->required();
  inst->add_option("--set", o.set, "SLOT=VALUE to set first (repeatable)");
  inst->add_option("--get", o.get, "SLOT to read (repeatable, or SLOT,SLOT)");
  inst->callback([] { run_instantiate(o); });

  auto* check = kb->add_subcommand("check", "validate the whole knowledge base, reporting every problem");
  apo::cli::add_common_options(*check, o.common);
  check->callback([&context] { run_check(o, context); });

  auto* graph = kb->add_subcommand(
      "graph",
      "the procedure graph of the task models, as Graphviz DOT (--json: {nodes, edges: [{task-model, start, "
      "end, action, kind}]}); the assembly arcs only, unless --all");
  apo::cli::add_common_options(*graph, o.common);
  graph->add_option("--is-a", o.is_a, "the root of the task models (default task-model)");
  graph->add_option("--svg", o.svg,
                    "write the graph as SVG (Graphviz's dot layout; one edge per task model, id "
                    "arc-TASK-MODEL) to this file instead of DOT on standard output");
  graph->add_flag("--all", o.all,
                  "also the transport and disassembly task models (kind other than assembly)");
  graph->callback([] { run_graph(o); });

  auto* tree = kb->add_subcommand("tree",
                                  "the is-a hierarchy, indented, each frame with its doc ('*': a frame "
                                  "with several parents, shown under each)");
  apo::cli::add_common_options(*tree, o.common);
  tree->add_option("--is-a", o.is_a, "the root to start from (default: every frame without parents)");
  tree->callback([] { run_tree(o); });

  auto* demons = kb->add_subcommand(
      "demons", "the registered demons: arguments (type, required, doc), what each returns, and its doc");
  apo::cli::add_common_options(*demons, o.common);
  demons->add_option("name", o.demon, "only this demon");
  demons->add_flag("--markdown", o.markdown, "print kb/DEMONS.md, the table generated from the registry");
  demons->callback([] { run_demons(o); });
}

}  // namespace
APO_REGISTER_COMMAND(setup_kb);
