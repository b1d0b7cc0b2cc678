// The procedure graph (Fig. 10 of the paper) as SVG, laid out by Graphviz's library (the `dot` layout,
// in-process: no `dot` program is run): one node per relation, one edge per task-model arc. Each edge's
// group has id "arc-TASK-MODEL" and class "edge task-model-arc" (plus "highlighted" for the arcs of a
// recognised path, drawn thick and red); each node's group has id "relation-LETTER" (docs/pictures.md).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "engine/recognition/procedure_graph.hpp"

namespace apo::view {

/// One arc to draw: a task model from relation `start` to relation `end` (their letters or names).
struct GraphArc {
  std::string task_model;
  std::string start, end;
  std::string action;        ///< The motion macro, shown under the name; may be empty.
  bool highlighted = false;  ///< On the recognised path.
};

/// The arcs of recognition's procedure graph, those named in `path` highlighted.
std::vector<GraphArc> graph_arcs(const recognition::ProcedureGraph& graph,
                                 std::span<const std::string> path = {});

/// A whole SVG document of the graph, as Graphviz writes it.
std::string procedure_graph_svg(std::span<const GraphArc> arcs);

/// The same drawing as an `<svg>` element to nest in another document at (`x`, `y`), its size in SVG
/// pixels in `width` and `height`, inside `<g class="procedure-graph">`.
std::string procedure_graph_element(std::span<const GraphArc> arcs, double x, double y, double& width,
                                    double& height);

}  // namespace apo::view
