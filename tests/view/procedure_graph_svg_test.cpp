// The procedure graph SVG laid out by Graphviz's library: one edge per task-model arc of recognition's
// procedure graph (the shipped knowledge base), named by its id, the recognised path highlighted, the
// nested form sized from Graphviz's own view box; and in the browser, the highlight drawn in red.
#include "engine/view/procedure_graph_svg.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "engine/frames/knowledge_base.hpp"
#include "tests/support/chromium.hpp"
#include "tests/support/scratch_folder.hpp"
#include "tests/support/svg_reader.hpp"

namespace {

using apo::recognition::ProcedureGraph;
using apo::testing::parse_xml;
using apo::testing::XmlElement;

const apo::frames::KnowledgeBase& shipped_kb() {
  static const apo::frames::KnowledgeBase kb = apo::frames::KnowledgeBase::load(APO_SOURCE_DIR "/kb");
  return kb;
}

std::multiset<std::string> edge_ids(const XmlElement& root) {
  std::multiset<std::string> ids;
  for (const XmlElement* e : root.with_class("task-model-arc")) ids.insert(e->attribute("id"));
  return ids;
}

TEST(ProcedureGraphSvg, OneEdgePerTaskModelArcOfTheShippedKnowledgeBase) {
  const ProcedureGraph graph = ProcedureGraph::from_knowledge_base(shipped_kb());
  ASSERT_GT(graph.arcs().size(), 5u);
  const XmlElement root = parse_xml(apo::view::procedure_graph_svg(apo::view::graph_arcs(graph)));
  EXPECT_EQ(root.name, "svg");
  std::multiset<std::string> expected;
  for (const auto& arc : graph.arcs()) expected.insert("arc-" + arc.task_model);
  EXPECT_EQ(edge_ids(root), expected);
  // Each edge is drawn (a path) and every one of its ends is a relation node.
  for (const XmlElement* e : root.with_class("task-model-arc"))
    EXPECT_FALSE(e->find([](const XmlElement& x) { return x.name == "path"; }).empty()) << e->attribute("id");
  std::set<std::string> nodes;
  for (const XmlElement* n : root.with_class("node")) nodes.insert(n->attribute("id"));
  for (const auto& arc : graph.arcs()) {
    EXPECT_TRUE(nodes.count(std::string("relation-") + apo::geometry::relation_letter(arc.start)));
    EXPECT_TRUE(nodes.count(std::string("relation-") + apo::geometry::relation_letter(arc.end)));
  }
}

TEST(ProcedureGraphSvg, ThePathsArcsAndOnlyThoseAreHighlighted) {
  const ProcedureGraph graph = ProcedureGraph::from_knowledge_base(shipped_kb());
  const std::vector<std::string> path = {"S-to-E", "E-to-H"};
  const XmlElement root = parse_xml(apo::view::procedure_graph_svg(apo::view::graph_arcs(graph, path)));
  std::set<std::string> highlighted;
  for (const XmlElement* e : root.with_class("highlighted")) highlighted.insert(e->attribute("id"));
  EXPECT_EQ(highlighted, (std::set<std::string>{"arc-S-to-E", "arc-E-to-H"}));
  std::set<std::string> on_path;
  for (const XmlElement* n : root.with_class("on-path")) on_path.insert(n->attribute("id"));
  EXPECT_EQ(on_path, (std::set<std::string>{"relation-S", "relation-E", "relation-H"}));
}

TEST(ProcedureGraphSvg, ArcsGivenDirectlyKeepSeveralModelsOfOneTransition) {
  const std::vector<apo::view::GraphArc> arcs = {{"S-to-A", "S", "A", "move-to-contact", false},
                                                 {"S-to-A-fragile", "S", "A", "", false}};
  const XmlElement root = parse_xml(apo::view::procedure_graph_svg(arcs));
  EXPECT_EQ(edge_ids(root), (std::multiset<std::string>{"arc-S-to-A", "arc-S-to-A-fragile"}));
}

TEST(ProcedureGraphSvg, NestedElementIsPlacedAndSizedByGraphvizsViewBox) {
  const std::vector<apo::view::GraphArc> arcs = {{"S-to-A", "S", "A", "move-to-contact", true}};
  double width = 0, height = 0;
  const std::string element = apo::view::procedure_graph_element(arcs, 10, 420, width, height);
  const XmlElement group = parse_xml(element);
  EXPECT_TRUE(group.has_class("procedure-graph"));
  ASSERT_EQ(group.children.size(), 1u);
  const XmlElement& svg = group.children.front();
  EXPECT_EQ(svg.name, "svg");
  EXPECT_DOUBLE_EQ(svg.number("x"), 10.0);
  EXPECT_DOUBLE_EQ(svg.number("y"), 420.0);
  EXPECT_GT(width, 20.0);
  EXPECT_GT(height, 50.0);
  EXPECT_NEAR(svg.number("width"), width, 0.006);
  EXPECT_EQ(svg.numbers("viewBox").size(), 4u);
  EXPECT_EQ(edge_ids(group), (std::multiset<std::string>{"arc-S-to-A"}));
}

int red_pixels(const apo::testing::Screenshot& shot) {
  const auto red = apo::testing::rgb_of("#d62728");
  int count = 0;
  for (int v = 0; v < shot.height; ++v)
    for (int u = 0; u < shot.width; ++u) count += shot.at(u, v).near(red, 30);
  return count;
}

TEST(ProcedureGraphSvg, InTheBrowserTheHighlightedPathIsRedAndAPlainGraphIsNot) {
  if (apo::testing::chromium_binary().empty()) GTEST_SKIP() << "no chromium installed (scripts/setup.sh)";
  const ProcedureGraph graph = ProcedureGraph::from_knowledge_base(shipped_kb());
  const apo::testing::ScratchFolder scratch("graph-browser");
  const std::vector<std::string> path = {"S-to-E", "E-to-H"};
  const auto plain = scratch.write("plain.svg", apo::view::procedure_graph_svg(apo::view::graph_arcs(graph)));
  const auto lit =
      scratch.write("lit.svg", apo::view::procedure_graph_svg(apo::view::graph_arcs(graph, path)));
  EXPECT_EQ(red_pixels(apo::testing::screenshot(plain, 900, 1000)), 0);
  EXPECT_GT(red_pixels(apo::testing::screenshot(lit, 900, 1000)), 300);
}

}  // namespace
