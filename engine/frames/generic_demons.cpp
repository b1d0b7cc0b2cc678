#include "engine/frames/generic_demons.hpp"

#include <string>

#include "engine/frames/demon_context.hpp"
#include "engine/frames/knowledge_base.hpp"

namespace apo::frames {

namespace {

Value copy(DemonContext& c) { return c.arg("from"); }

Value sum(DemonContext& c) {
  const Value& of = c.arg("of");
  if (!of.is_array()) c.fail("argument 'of' must be a list of slot names or numbers, got " + of.dump());
  double total = 0;
  for (const Value& term : of) {
    const Value& v = term.is_string() ? c.slot_value(term.get<std::string>()) : term;
    if (!v.is_number()) c.fail("term " + term.dump() + " is not a number: " + v.dump());
    total += v.get<double>();
  }
  return Value(total);
}

Value kb_parameter(DemonContext& c) {
  const Value name = c.arg_as_written("name");
  if (!name.is_string()) c.fail("argument 'name' must name a slot, got " + name.dump());
  Value frame_name = c.arg_as_written("frame");
  if (frame_name.is_null()) frame_name = "parameters";
  if (!frame_name.is_string()) c.fail("argument 'frame' must name a frame, got " + frame_name.dump());
  const Frame* f = c.kb().find(frame_name.get<std::string>());
  if (f == nullptr) c.fail("no frame '" + frame_name.get<std::string>() + "' in the knowledge base");
  const Value* v = f->static_value(name.get<std::string>());
  if (v == nullptr)
    c.fail("frame '" + f->name() + "' has no value for slot '" + name.get<std::string>() + "'");
  return *v;
}

}  // namespace

void add_generic_demons(DemonRegistry& registry) {
  auto add = [&](Demon demon) {
    if (registry.find(demon.name) == nullptr) registry.add(std::move(demon));
  };
  add({"copy",
       {{"from", true, "the value to copy: usually the name of another slot of the instance", "any"}},
       "the value of `from` (of the slot it names, firing that slot's demon if needed)",
       copy,
       {"any", "the value of `from`, unchanged"}});
  add({"sum",
       {{"of", true, "a list of slot names or numbers", "list"}},
       "the sum of the numbers in `of`, each a number or the name of a numeric slot of the same instance",
       sum,
       {"number", "the sum"}});
  add({"kb-parameter",
       {{"name", true, "the slot to read, as written", "slot"},
        {"frame", false, "the frame to read (default parameters)", "frame"}},
       "the value of slot `name` of frame `parameters` (or of `frame`)",
       kb_parameter,
       {"any", "the slot's static value (its value facet, else its default) in that frame"}});
}

}  // namespace apo::frames
