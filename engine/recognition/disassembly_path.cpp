#include "engine/recognition/disassembly_path.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>

#include "engine/core/demand.hpp"
#include "engine/geometry/sweep.hpp"
#include "engine/recognition/detail/interpenetration.hpp"

namespace apo::recognition {

using geometry::Classification;
using geometry::ContactPair;
using geometry::PlacedPolyhedron;
using geometry::Relation;

namespace {

std::string vector_text(const Eigen::Vector3d& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.3f, %.3f, %.3f)", v.x() + 0.0, v.y() + 0.0, v.z() + 0.0);
  return buffer;
}

std::string number_text(double value, const char* format = "%.4g") {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

// One group of contact pairs with (nearly) the same contact direction.
struct Group {
  Eigen::Vector3d n_W;
  int pairs = 0;
  double area = 0.0;
  std::set<int> environments;
};

// A motion out of the current relation.
struct Candidate {
  Eigen::Vector3d d_W;
  bool lateral = false;
  int dropped = -1;  // The group left (drop-one candidates).
  double first_change = 0.0;
  double next_change = std::numeric_limits<double>::infinity();
  Relation predicted = Relation::S;
  std::string description;
};

// The world-frame bounding box of a placed polyhedron.
Eigen::AlignedBox3d world_box(const PlacedPolyhedron& placed) {
  Eigen::AlignedBox3d box;
  const Eigen::AlignedBox3d& box_B = placed.polyhedron->box_B;
  for (int corner = 0; corner < 8; ++corner) {
    box.extend(placed.X_WB * box_B.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
  }
  return box;
}

// The part of v orthogonal to every direction in `keep` (the projection onto their null space).
Eigen::Vector3d orthogonal_part(const Eigen::Vector3d& v, const std::vector<Eigen::Vector3d>& keep) {
  if (keep.empty()) return v;
  Eigen::Matrix3Xd M(3, static_cast<Eigen::Index>(keep.size()));
  for (std::size_t i = 0; i < keep.size(); ++i) M.col(static_cast<Eigen::Index>(i)) = keep[i];
  Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(M, Eigen::ComputeThinU);
  Eigen::Vector3d result = v;
  for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k) {
    if (svd.singularValues()(k) > 1e-9) {
      const Eigen::Vector3d u = svd.matrixU().col(k);
      result -= u * u.dot(v);
    }
  }
  return result;
}

class Search {
 public:
  Search(const PlacedPolyhedron& manipulated, std::span<const PlacedPolyhedron> environment,
         std::span<const std::string> names, const ProcedureGraph& graph, const DisassemblyOptions& options)
      : manipulated_(manipulated),
        environment_(environment),
        names_(names),
        graph_(graph),
        options_(options),
        checker_(*manipulated.polyhedron, environment, options.contact.distance) {
    for (const PlacedPolyhedron& placed : environment) environment_boxes_.push_back(world_box(placed));
  }

  DisassemblyPath run(Relation start);
  // One step back from `current` into a relation of `sources` (the path and `current` advanced); false
  // when no candidate motion is free and reaches one (the reasons noted in the path).
  bool step_back(DisassemblyStage& current, const std::set<Relation>& sources, DisassemblyPath& path) const;

 private:
  std::string name_of(int environment) const {
    if (environment >= 0 && static_cast<std::size_t>(environment) < names_.size()) {
      return names_[static_cast<std::size_t>(environment)];
    }
    return "environment object " + std::to_string(environment);
  }

  // The contacts and relation of the object at X_WB; false when it interpenetrates something.
  bool stage_at(const Eigen::Isometry3d& X_WB, DisassemblyStage& stage, std::string* why) const;
  // The groups of the stage's contact pairs.
  std::vector<Group> groups_of(const DisassemblyStage& stage) const;
  // The candidate motions out of the stage's relation, each swept (blocked ones left out).
  std::vector<Candidate> candidates(const DisassemblyStage& stage, const std::vector<Group>& groups,
                                    DisassemblyPath& path) const;
  // Sweeps the stage's contacts along d; false when a contact forbids d or nothing changes.
  bool sweep(const DisassemblyStage& stage, Candidate& candidate) const;
  // How many of the pre-world contact directions the stage's relation keeps.
  int kept_pre_contacts(const DisassemblyStage& stage) const;
  // Whether moving the object from X_WB by up to `distance` along d runs into an environment object.
  bool collides(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& d_W, double distance,
                std::string* what) const;

  const PlacedPolyhedron& manipulated_;
  std::span<const PlacedPolyhedron> environment_;
  std::span<const std::string> names_;
  const ProcedureGraph& graph_;
  const DisassemblyOptions& options_;
  detail::InterpenetrationChecker checker_;
  std::vector<Eigen::AlignedBox3d> environment_boxes_;
};

bool Search::stage_at(const Eigen::Isometry3d& X_WB, DisassemblyStage& stage, std::string* why) const {
  const PlacedPolyhedron moved{manipulated_.polyhedron, X_WB};
  // The environment objects within the contact tolerance of the object's bounding box.
  Eigen::AlignedBox3d box = world_box(moved);
  box.min().array() -= options_.contact.distance;
  box.max().array() += options_.contact.distance;
  std::vector<std::size_t> near;
  for (std::size_t e = 0; e < environment_.size(); ++e) {
    if (box.intersects(environment_boxes_[e])) near.push_back(e);
  }
  const int penetrated = checker_.penetrated(X_WB, near);
  if (penetrated >= 0) {
    if (why != nullptr) *why = "it reaches into " + name_of(penetrated);
    return false;
  }
  stage.contacts.clear();
  for (std::size_t e : near) {
    std::vector<ContactPair> pairs =
        geometry::contact_pairs(moved, environment_[e], options_.contact, static_cast<int>(e));
    stage.contacts.insert(stage.contacts.end(), pairs.begin(), pairs.end());
  }
  stage.X_WB = X_WB;
  stage.classification =
      geometry::classify(geometry::contact_normals(stage.contacts), options_.contact.angle);
  stage.relation = stage.classification.relation;
  return true;
}

std::vector<Group> Search::groups_of(const DisassemblyStage& stage) const {
  const Classification& c = stage.classification;
  std::vector<Group> groups(c.directions_W.size());
  for (std::size_t g = 0; g < groups.size(); ++g) groups[g].n_W = c.directions_W[g].normalized();
  for (std::size_t i = 0; i < stage.contacts.size() && i < c.group_of_input.size(); ++i) {
    Group& group = groups[static_cast<std::size_t>(c.group_of_input[i])];
    group.pairs += 1;
    group.area += stage.contacts[i].area;
    group.environments.insert(stage.contacts[i].environment);
  }
  return groups;
}

bool Search::sweep(const DisassemblyStage& stage, Candidate& candidate) const {
  std::vector<geometry::SweepContact> contacts;
  contacts.reserve(stage.contacts.size());
  for (const ContactPair& pair : stage.contacts) {
    geometry::SweepContact contact;
    contact.normal_W = pair.n_W;
    const auto& face_B = manipulated_.polyhedron->faces[static_cast<std::size_t>(pair.face_manipulated)];
    for (const Eigen::Vector3d& p_B : face_B.corners_B)
      contact.manipulated_face_W.push_back(stage.X_WB * p_B);
    const PlacedPolyhedron& env = environment_[static_cast<std::size_t>(pair.environment)];
    const auto& face_E = env.polyhedron->faces[static_cast<std::size_t>(pair.face_environment)];
    for (const Eigen::Vector3d& p_E : face_E.corners_B) contact.environment_face_W.push_back(env.X_WB * p_E);
    contacts.push_back(std::move(contact));
  }
  const geometry::SweepResult result =
      geometry::disassembly_sweep(contacts, candidate.d_W, options_.contact.angle, 1e-6);
  if (result.status == geometry::SweepStatus::kBlocked) return false;
  // The first stage whose relation differs from the current one, and when the next change comes.
  for (std::size_t k = 1; k < result.stages.size(); ++k) {
    if (result.stages[k].relation == stage.relation) continue;
    candidate.first_change = result.stages[k].begins_at;
    candidate.predicted = result.stages[k].relation;
    if (k + 1 < result.stages.size()) candidate.next_change = result.stages[k + 1].begins_at;
    return true;
  }
  return false;
}

std::vector<Candidate> Search::candidates(const DisassemblyStage& stage, const std::vector<Group>& groups,
                                          DisassemblyPath& path) const {
  std::vector<Candidate> result;
  const double sin_tol = std::sin(options_.contact.angle);
  auto add = [&](Candidate candidate) {
    // Every group must allow the motion (none is run into).
    for (const Group& group : groups) {
      if (group.n_W.dot(candidate.d_W) < -sin_tol) return;
    }
    if (!sweep(stage, candidate)) {
      path.notes.push_back("  " + candidate.description + ": blocked by a contact or changes nothing");
      return;
    }
    result.push_back(std::move(candidate));
  };

  // Dropping one group: keep the others (N_k . d = 0), leave this one (N_j . d > 0).
  for (std::size_t j = 0; j < groups.size(); ++j) {
    std::vector<Eigen::Vector3d> keep;
    for (std::size_t k = 0; k < groups.size(); ++k) {
      if (k != j) keep.push_back(groups[k].n_W);
    }
    const Eigen::Vector3d d = orthogonal_part(groups[j].n_W, keep);
    if (d.norm() < 1e-6) continue;  // The others hold the object against this one.
    Candidate candidate;
    candidate.d_W = d.normalized();
    candidate.dropped = static_cast<int>(j);
    std::string with;
    for (int e : groups[j].environments) with += (with.empty() ? "" : "+") + name_of(e);
    candidate.description = "leave the contact with " + with + " (normal " + vector_text(groups[j].n_W) +
                            ", " + std::to_string(groups[j].pairs) + " pair(s), " +
                            number_text(groups[j].area) + " m^2) along " + vector_text(candidate.d_W);
    add(std::move(candidate));
  }

  // Lateral motions (Table I: B and E): maintaining directions of the relation.
  if (stage.relation == Relation::B || stage.relation == Relation::E) {
    const Eigen::Matrix3Xd& basis = stage.classification.maintaining_basis_W;
    std::vector<Eigen::Vector3d> directions;
    if (basis.cols() == 1) {
      directions = {basis.col(0).normalized(), -basis.col(0).normalized()};
    } else if (basis.cols() == 2) {
      // Axes of the maintaining plane aligned with the world where possible, and their diagonals.
      const Eigen::Vector3d normal = basis.col(0).cross(basis.col(1)).normalized();
      Eigen::Vector3d b1 = Eigen::Vector3d::Zero();
      for (int axis = 0; axis < 3 && b1.isZero(); ++axis) {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
        const Eigen::Vector3d in_plane = e - normal * normal.dot(e);
        if (in_plane.norm() > 0.5) b1 = in_plane.normalized();
      }
      const Eigen::Vector3d b2 = normal.cross(b1).normalized();
      for (const Eigen::Vector3d& v : {b1, b2, (b1 + b2).normalized(), (b1 - b2).normalized()}) {
        directions.push_back(v);
        directions.push_back(-v);
      }
    }
    for (const Eigen::Vector3d& d : directions) {
      Candidate candidate;
      candidate.d_W = d;
      candidate.lateral = true;
      candidate.description = "slide along " + vector_text(d);
      add(std::move(candidate));
    }
  }

  // Criterion 3 for dropping (fewest pairs, then the smallest area), the shortest way out for lateral
  // motions; drop-one motions (direct detach, criterion 1) before lateral ones (criterion 2).
  std::stable_sort(result.begin(), result.end(), [&](const Candidate& a, const Candidate& b) {
    if (a.lateral != b.lateral) return !a.lateral;
    if (a.lateral) return a.first_change < b.first_change - options_.contact.distance * 1e-3;
    const Group& ga = groups[static_cast<std::size_t>(a.dropped)];
    const Group& gb = groups[static_cast<std::size_t>(b.dropped)];
    if (ga.pairs != gb.pairs) return ga.pairs < gb.pairs;
    return ga.area < gb.area - 1e-12;
  });
  return result;
}

bool Search::collides(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& d_W, double distance,
                      std::string* what) const {
  // The environment objects near the swept volume.
  Eigen::AlignedBox3d swept = world_box({manipulated_.polyhedron, X_WB});
  const Eigen::Isometry3d X_end = Eigen::Translation3d(d_W * distance) * X_WB;
  swept.extend(world_box({manipulated_.polyhedron, X_end}));
  const double margin = options_.contact.distance;
  swept.min().array() -= margin;
  swept.max().array() += margin;
  std::vector<std::size_t> near;
  for (std::size_t e = 0; e < environment_.size(); ++e) {
    if (swept.intersects(environment_boxes_[e])) near.push_back(e);
  }
  if (near.empty()) return false;

  // Interpenetration checks every `step` along the way, and at its end.
  const int steps = std::max(1, static_cast<int>(std::ceil(distance / options_.step)));
  for (int s = 1; s <= steps; ++s) {
    const double travelled = distance * s / steps;
    const Eigen::Isometry3d X_WB_s = Eigen::Translation3d(d_W * travelled) * X_WB;
    const int penetrated = checker_.penetrated(X_WB_s, near);
    if (penetrated >= 0) {
      if (what != nullptr) {
        *what =
            "runs into " + name_of(penetrated) + " after " + number_text(travelled * 1000.0, "%.1f") + " mm";
      }
      return true;
    }
  }
  return false;
}

// Ends `path` at `current` with `status` and `explanation`; returns the path.
DisassemblyPath& stop(DisassemblyPath& path, DisassemblyStatus status, std::string explanation,
                      const DisassemblyStage& current) {
  path.status = status;
  path.explanation = std::move(explanation);
  path.stages.push_back(current);
  return path;
}

int Search::kept_pre_contacts(const DisassemblyStage& stage) const {
  const double cos_tol = std::cos(options_.contact.angle);
  int kept = 0;
  for (const Eigen::Vector3d& n_pre : options_.pre_contact_directions_W) {
    for (const Eigen::Vector3d& n : stage.classification.directions_W) {
      if (n.normalized().dot(n_pre.normalized()) > cos_tol) {
        ++kept;
        break;
      }
    }
  }
  return kept;
}

bool Search::step_back(DisassemblyStage& current, const std::set<Relation>& sources,
                       DisassemblyPath& path) const {
  // Try the candidate motions in order of preference (criteria 1 to 3); the first that is free and ends
  // in a source wins, unless the object has contacts in the pre world: then the free motion whose
  // relation keeps the most of them wins (the first such in criterion order), and the search stops at
  // one that keeps them all.
  const std::vector<Group> groups = groups_of(current);
  const std::vector<Eigen::Vector3d>& pre = options_.pre_contact_directions_W;
  struct Choice {
    Eigen::Vector3d d_W;
    double distance = 0.0;
    std::string reason;
    DisassemblyStage previous;
    int kept = -1;
  };
  std::optional<Choice> first;  // What criterion 3 alone takes.
  std::optional<Choice> best;
  for (Candidate& candidate : candidates(current, groups, path)) {
    const double clearance =
        std::min(options_.clearance, 0.5 * (candidate.next_change - candidate.first_change));
    const double distance = candidate.first_change + clearance;
    std::string what;
    if (collides(current.X_WB, candidate.d_W, distance, &what)) {
      path.notes.push_back("  " + candidate.description + ": " + what);
      continue;
    }
    DisassemblyStage previous;
    const Eigen::Isometry3d X_prev = Eigen::Translation3d(candidate.d_W * distance) * current.X_WB;
    if (!stage_at(X_prev, previous, &what)) {
      path.notes.push_back("  " + candidate.description + ": " + what);
      continue;
    }
    if (sources.count(previous.relation) == 0) {
      path.notes.push_back(
          "  " + candidate.description + ": reaches " + geometry::relation_name(previous.relation) +
          " after " + number_text(distance * 1000.0, "%.1f") + " mm, from which no task model leads to " +
          geometry::relation_name(current.relation));
      continue;
    }
    Choice choice;
    choice.d_W = candidate.d_W;
    choice.distance = distance;
    choice.reason = candidate.description + ": reaches " + geometry::relation_name(previous.relation) +
                    " after " + number_text(distance * 1000.0, "%.1f") + " mm";
    choice.kept = kept_pre_contacts(previous);
    choice.previous = std::move(previous);
    const bool keeps_all = choice.kept == static_cast<int>(pre.size());
    if (!keeps_all) {
      path.notes.push_back("  " + choice.reason + ": keeps " + std::to_string(choice.kept) + " of the " +
                           std::to_string(pre.size()) +
                           " contact direction(s) the object has in the pre world; trying the others");
    }
    if (!first) first = choice;
    if (!best || choice.kept > best->kept) best = std::move(choice);
    if (keeps_all) break;  // Nothing can keep more.
  }
  if (!best) return false;
  current.d_W = best->d_W;
  current.distance = best->distance;
  current.reason = best->reason;
  if (best->reason != first->reason) {
    std::string directions;
    for (const Eigen::Vector3d& n : pre) directions += (directions.empty() ? "" : ", ") + vector_text(n);
    current.reason += " (it keeps the contacts the object has in the pre world, normal(s) " + directions +
                      ", where criterion 3 alone would " + first->reason + ")";
  }
  path.notes.push_back("  chosen: " + current.reason);
  path.stages.push_back(std::move(current));
  current = std::move(best->previous);
  return true;
}

DisassemblyPath Search::run(Relation start) {
  DisassemblyPath path;
  DisassemblyStage current;
  std::string why;
  if (!stage_at(manipulated_.X_WB, current, &why)) {
    path.status = DisassemblyStatus::kInterpenetrating;
    path.explanation = "the manipulated object interpenetrates the environment in the post world: " + why;
    return path;
  }
  path.notes.push_back("observed relation " + geometry::relation_name(current.relation) + " with " +
                       std::to_string(current.contacts.size()) + " contact pair(s)");

  // Step back from the observed relation, one relation at a time, until the start relation.
  while (current.relation != start) {
    if (static_cast<int>(path.stages.size()) >= options_.max_stages) {
      return stop(path, DisassemblyStatus::kNoMotion,
                  "the disassembly did not reach " + geometry::relation_name(start) + " within " +
                      std::to_string(options_.max_stages) + " relations",
                  current);
    }
    if (current.relation == Relation::S) {
      return stop(path, DisassemblyStatus::kMissedStart,
                  "moved back out of its relation, the object reaches free space (S) without passing "
                  "through relation " +
                      geometry::relation_name(start),
                  current);
    }
    // The relations from which an arc of the graph leads into the current one.
    std::set<Relation> sources;
    std::string source_text;
    for (const TaskArc* arc : graph_.into(current.relation)) {
      sources.insert(arc->start);
      source_text += (source_text.empty() ? "" : ", ") + arc->task_model;
    }
    if (sources.empty()) {
      return stop(path, DisassemblyStatus::kNoTaskModel,
                  "no task model of the knowledge base achieves relation " +
                      geometry::relation_name(current.relation),
                  current);
    }
    path.notes.push_back("from " + geometry::relation_name(current.relation) +
                         " (task models into it: " + source_text + "):");
    if (!step_back(current, sources, path)) {
      return stop(path, DisassemblyStatus::kNoMotion,
                  "no disassembly motion leads the object out of relation " +
                      geometry::relation_name(current.relation) +
                      " into a relation from which a task model achieves it, without collision",
                  current);
    }
  }
  path.stages.push_back(std::move(current));

  // The arcs in assembly order.
  for (std::size_t i = path.stages.size() - 1; i > 0; --i) {
    const TaskArc* arc = graph_.find(path.stages[i].relation, path.stages[i - 1].relation);
    APO_DEMAND(arc != nullptr, "stage i's relation was a source of an arc into stage i-1's");
    path.arcs.push_back(arc);
  }
  std::string names;
  for (const TaskArc* arc : path.arcs) names += (names.empty() ? "" : ", ") + arc->task_model;
  path.explanation = "path " + names;
  return path;
}

}  // namespace

DisassemblyPath find_disassembly_path(const PlacedPolyhedron& manipulated,
                                      std::span<const PlacedPolyhedron> environment,
                                      std::span<const std::string> environment_names,
                                      const ProcedureGraph& graph, Relation start,
                                      const DisassemblyOptions& options) {
  APO_DEMAND(manipulated.polyhedron != nullptr, "the manipulated object has no polyhedron");
  for (const PlacedPolyhedron& placed : environment) {
    APO_DEMAND(placed.polyhedron != nullptr, "an environment object has no polyhedron");
  }
  Search search(manipulated, environment, environment_names, graph, options);
  return search.run(start);
}

}  // namespace apo::recognition
