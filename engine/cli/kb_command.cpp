// `apo kb list/show/query/instantiate/check/graph`: the knowledge base from the command line.
#include <iostream>
#include <set>

#include "engine/cli/command.hpp"
#include "engine/cli/standard_demons.hpp"
#include "engine/frames/frames.hpp"

namespace {

namespace fr = apo::frames;
using apo::cli::CommonOptions;
using fr::Value;

// Options of every kb subcommand, alive for the whole run.
struct KbOptions {
  CommonOptions common;
  std::string is_a;
  std::string frame;
  std::vector<std::string> where;
  std::vector<std::string> select;
  std::vector<std::string> set;
  std::vector<std::string> get;
};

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
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << "frame " << f.name() << "  (" << f.where().str() << ")\n";
  std::cout << "is-a:";
  for (std::size_t i = 1; i < f.linearisation().size(); ++i) std::cout << " " << f.linearisation()[i]->name();
  std::cout << "\n";
  if (!f.doc().empty()) std::cout << "doc: " << f.doc() << "\n";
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
  const auto rows = fr::run_query(kb, q);
  if (o.common.json) {
    Value out = Value::array();
    for (const auto& r : rows) {
      Value row = {{"frame", r.frame->name()}};
      for (std::size_t i = 0; i < q.select.size(); ++i) row[q.select[i]] = r.selected[i];
      out.push_back(row);
    }
    std::cout << out.dump(2) << "\n";
    return;
  }
  for (const auto& r : rows) {
    std::cout << r.frame->name();
    for (const auto& v : r.selected) std::cout << "\t" << fr::short_text(v);
    std::cout << "\n";
  }
}

void run_instantiate(const KbOptions& o) {
  const auto kb = fr::KnowledgeBase::load(apo::cli::resolve_kb_dir(o.common));
  fr::WorkingState state(kb, apo::cli::standard_demons());
  apo::cli::stream_trace(o.common, state.trace());
  // Make the instance, set what was asked, then read.
  const fr::InstanceId id = state.make_instance(o.frame);
  const std::string name = state.name(id);
  for (const auto& s : o.set) {
    const auto c = fr::parse_condition(s, "--set");
    state.set(id, c.slot, c.value, {fr::ValueSource::kUser, {"--set " + s}});
  }
  Value slots = Value::object();
  for (const auto& slot : split_commas(o.get)) slots[slot] = state.get(id, slot);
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
  const auto diagnostics = fr::check_directory(dir, apo::cli::standard_demons());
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

// The procedure graph: one node per relation met as start or end of a task model, one edge per task model.
void run_graph(const KbOptions& o) {
  const auto kb = fr::KnowledgeBase::load(apo::cli::resolve_kb_dir(o.common));
  const std::string root = o.is_a.empty() ? "task-model" : o.is_a;
  const auto tasks = kb.descendants(kb.frame(root));
  auto text = [](const Value* v) { return v == nullptr ? std::string("?") : fr::short_text(*v, 1000); };
  auto escape = [](const std::string& s) {
    std::string out;
    for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return out;
  };
  auto quote = [&](const std::string& s) { return "\"" + escape(s) + "\""; };
  std::set<std::string> nodes;
  std::vector<std::string> edges;
  for (const fr::Frame* t : tasks) {
    const Value* start = t->static_value("start-relation");
    const Value* end = t->static_value("end-relation");
    if (start == nullptr || end == nullptr) continue;
    nodes.insert(text(start));
    nodes.insert(text(end));
    edges.push_back("  " + quote(text(start)) + " -> " + quote(text(end)) + " [label=\"" + escape(t->name()) +
                    "\\n" + escape(text(t->static_value("action"))) + "\"];");
  }
  std::cout << "digraph procedure {\n";
  for (const auto& n : nodes) std::cout << "  " << quote(n) << ";\n";
  for (const auto& e : edges) std::cout << e << "\n";
  std::cout << "}\n";
}

void setup_kb(CLI::App& apo, apo::cli::Context& context) {
  static KbOptions o;
  auto* kb =
      apo.add_subcommand("kb", "list, show, query, check the knowledge base; draw the procedure graph");
  kb->require_subcommand(1);

  auto* list = kb->add_subcommand("list", "list the frames");
  apo::cli::add_common_options(*list, o.common);
  list->add_option("--is-a", o.is_a, "only frames that are (transitively) is-a this frame");
  list->callback([] { run_list(o); });

  auto* show = kb->add_subcommand("show", "show a frame with its inherited slots and where each came from");
  apo::cli::add_common_options(*show, o.common);
  show->add_option("frame", o.frame, "the frame")->required();
  show->callback([] { run_show(o); });

  auto* query = kb->add_subcommand("query", "frames is-a F whose slots have given values");
  apo::cli::add_common_options(*query, o.common);
  query->add_option("--is-a", o.is_a, "frames that are (transitively) is-a this frame");
  query->add_option("--where", o.where, "SLOT=VALUE (repeatable; inherited values and defaults count)");
  query->add_option("--select", o.select, "SLOT,... to print for each frame");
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

  auto* graph = kb->add_subcommand("graph", "the procedure graph of the task models, as Graphviz DOT");
  apo::cli::add_common_options(*graph, o.common);
  graph->add_option("--is-a", o.is_a, "the root of the task models (default task-model)");
  graph->callback([] { run_graph(o); });
}

}  // namespace
APO_REGISTER_COMMAND(setup_kb);
