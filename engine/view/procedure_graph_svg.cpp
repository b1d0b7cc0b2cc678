#include "engine/view/procedure_graph_svg.hpp"

#include <cgraph.h>
#include <gvc.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <mutex>
#include <regex>

#include "engine/core/demand.hpp"
#include "engine/view/svg_text.hpp"

namespace apo::view {
namespace {

// Graphviz's C interface takes char* for names it does not change.
char* c_text(const std::string& s) { return const_cast<char*>(s.c_str()); }
char* c_text(const char* s) { return const_cast<char*>(s); }

void set(void* object, const char* name, const std::string& value) {
  agsafeset(object, c_text(name), c_text(value), c_text(""));
}

// One Graphviz context for the process, made on first use and never freed. Graphviz 2.42's pango text
// layout keeps, in a static, a pointer to the last font name it measured, which lives in the context's
// font dictionary: with a context freed after each layout, the next layout in the process read freed
// memory (found by AddressSanitizer when the whole test suite first ran under it). Graphviz is not
// thread-safe either: one layout at a time, under graphviz_mutex().
GVC_t* shared_context() {
  static GVC_t* const context = gvContext();
  return context;
}

std::mutex& graphviz_mutex() {
  static std::mutex mutex;
  return mutex;
}

// A graph and its layout in the shared context, freed in order whatever happens.
struct Layout {
  GVC_t* context = nullptr;
  Agraph_t* graph = nullptr;
  bool laid_out = false;
  ~Layout() {
    if (laid_out) gvFreeLayout(context, graph);
    if (graph != nullptr) agclose(graph);
  }
};

}  // namespace

std::vector<GraphArc> graph_arcs(const recognition::ProcedureGraph& graph,
                                 std::span<const std::string> path) {
  std::vector<GraphArc> out;
  for (const recognition::TaskArc& arc : graph.arcs()) {
    const bool on_path = std::find(path.begin(), path.end(), arc.task_model) != path.end();
    out.push_back({arc.task_model, geometry::relation_name(arc.start), geometry::relation_name(arc.end),
                   arc.action, on_path});
  }
  return out;
}

std::string procedure_graph_svg(std::span<const GraphArc> arcs) {
  const std::lock_guard<std::mutex> lock(graphviz_mutex());
  Layout layout;
  layout.context = shared_context();
  APO_DEMAND(layout.context != nullptr, "Graphviz gave no context");
  layout.graph = agopen(c_text("procedure"), Agdirected, nullptr);
  set(layout.graph, "rankdir", "TB");
  set(layout.graph, "fontname", "Helvetica");
  std::vector<std::string> on_path;
  for (const GraphArc& arc : arcs) {
    if (arc.highlighted) {
      on_path.push_back(arc.start);
      on_path.push_back(arc.end);
    }
  }
  auto node = [&](const std::string& relation) {
    Agnode_t* n = agnode(layout.graph, c_text(relation), 1);
    set(n, "id", "relation-" + relation);
    set(n, "fontname", "Helvetica");
    set(n, "shape", "circle");
    if (std::find(on_path.begin(), on_path.end(), relation) != on_path.end()) {
      set(n, "style", "filled");
      set(n, "fillcolor", "#fde0dd");
      set(n, "color", "#d62728");
      set(n, "class", "relation on-path");
    } else {
      set(n, "class", "relation");
    }
    return n;
  };
  for (const GraphArc& arc : arcs) {
    Agedge_t* e = agedge(layout.graph, node(arc.start), node(arc.end), c_text(arc.task_model), 1);
    set(e, "id", "arc-" + arc.task_model);
    set(e, "class", arc.highlighted ? "task-model-arc highlighted" : "task-model-arc");
    set(e, "label", arc.action.empty() ? arc.task_model : arc.task_model + "\n" + arc.action);
    set(e, "fontname", "Helvetica");
    set(e, "fontsize", "10");
    if (arc.highlighted) {
      set(e, "color", "#d62728");
      set(e, "fontcolor", "#d62728");
      set(e, "penwidth", "3");
    }
  }
  APO_DEMAND(gvLayout(layout.context, layout.graph, "dot") == 0, "Graphviz's dot layout failed");
  layout.laid_out = true;
  char* data = nullptr;
  unsigned int length = 0;
  APO_DEMAND(gvRenderData(layout.context, layout.graph, "svg", &data, &length) == 0 && data != nullptr,
             "Graphviz did not render the graph as SVG");
  std::string svg(data, length);
  gvFreeRenderData(data);
  return svg;
}

std::string procedure_graph_element(std::span<const GraphArc> arcs, double x, double y, double& width,
                                    double& height) {
  const std::string document = procedure_graph_svg(arcs);
  // Graphviz's document: a prologue, then <svg width=.. height=.. viewBox="0.00 0.00 W H" ...>, the
  // drawing, </svg>. The drawing is kept; the outer element is made again with its place and size.
  const std::size_t open = document.find("<svg");
  const std::size_t open_end = document.find('>', open);
  const std::size_t close = document.rfind("</svg>");
  APO_DEMAND(open != std::string::npos && open_end != std::string::npos && close != std::string::npos,
             "Graphviz's SVG has no <svg> element");
  const std::string tag = document.substr(open, open_end - open);
  std::smatch m;
  const std::regex view_box("viewBox=\"([-0-9.]+) ([-0-9.]+) ([-0-9.]+) ([-0-9.]+)\"");
  APO_DEMAND(std::regex_search(tag, m, view_box), "Graphviz's SVG has no viewBox");
  width = std::stod(m[3]);
  height = std::stod(m[4]);
  return "<g class=\"procedure-graph\">\n<svg x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) +
         "\" width=\"" + svg_number(width) + "\" height=\"" + svg_number(height) + "\" viewBox=\"" +
         m[1].str() + " " + m[2].str() + " " + m[3].str() + " " + m[4].str() + "\">" +
         document.substr(open_end + 1, close - open_end - 1) + "</svg>\n</g>\n";
}

}  // namespace apo::view
