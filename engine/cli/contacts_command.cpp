// `apo contacts WORLD [--object NAME]`: the contact face pairs of an object with the other objects of a
// world model, the contact directions and the assembly relation they make (with its DOF triple and
// admissible region). Tolerances come from the knowledge base's `parameters` frame and may be overridden
// on the command line. An object that interpenetrates another beyond the distance tolerance has no
// relation: exit 1 with a sentence saying so.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "engine/cli/command.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/geometry/contact.hpp"
#include "engine/geometry/relation.hpp"
#include "engine/pipeline/model.hpp"
#include "engine/pipeline/output_files.hpp"
#include "engine/recognition/parameters.hpp"
#include "engine/view/gaussian_sphere.hpp"
#include "engine/world/kb_models.hpp"
#include "engine/world/model_cache.hpp"
#include "engine/world/placed_environment.hpp"
#include "engine/world/world_file.hpp"

namespace {

using apo::geometry::ContactTolerances;
using nlohmann::json;

struct ContactsOptions {
  apo::cli::CommonOptions common;
  std::string world;
  std::string object;
  std::string svg;                           // --svg FILE: the Gaussian sphere of each object's relation
  std::optional<double> distance_tolerance;  // metres
  std::optional<double> angle_tolerance;     // degrees
  std::optional<double> min_area;            // square metres
  double distance_flag = 0.0, angle_flag = 0.0, area_flag = 0.0;  // as parsed, before the callback
};

json direction_json(const Eigen::Vector3d& v) {
  auto tidy = [](double x) { return std::abs(x) < 1e-12 ? 0.0 : x; };
  return json::array({tidy(v.x()), tidy(v.y()), tidy(v.z())});
}

json basis_json(const Eigen::Matrix3Xd& basis) {
  json columns = json::array();
  for (int c = 0; c < basis.cols(); ++c) columns.push_back(direction_json(basis.col(c)));
  return columns;
}

const char* region_name(apo::geometry::RegionKind kind) {
  using K = apo::geometry::RegionKind;
  switch (kind) {
    case K::kSphere:
      return "sphere";
    case K::kHemisphere:
      return "hemisphere";
    case K::kGreatCircle:
      return "great-circle";
    case K::kBiangle:
      return "biangle";
    case K::kHalfCircle:
      return "half-circle";
    case K::kPolePair:
      return "pole-pair";
    case K::kTriangle:
      return "triangle";
    case K::kArc:
      return "arc";
    case K::kPole:
      return "pole";
    case K::kEmpty:
      return "empty";
  }
  return "?";
}

std::string format_vector(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << std::setprecision(4) << "(" << (std::abs(v.x()) < 1e-12 ? 0.0 : v.x()) << ", "
    << (std::abs(v.y()) < 1e-12 ? 0.0 : v.y()) << ", " << (std::abs(v.z()) < 1e-12 ? 0.0 : v.z()) << ")";
  return s.str();
}

// The contacts of one object: the result as JSON (for both outputs) and whether it has an answer.
// The relation's classification goes to `classification` when there is one.
json contacts_of(const apo::world::World& world, int index, const ContactTolerances& tolerances,
                 bool& interpenetrating, apo::geometry::Classification& classification) {
  const auto& object = world.objects[index];
  const apo::world::PlacedEnvironment environment = apo::world::placed_environment(world, object.name);
  const auto report =
      apo::geometry::find_contacts({object.polyhedron.get(), object.X_WB}, environment.placed, tolerances);
  json out;
  out["object"] = object.name;
  out["world"] = world.name;
  json contacts = json::array();
  for (const auto& pair : report.pairs) {
    contacts.push_back({{"with", environment.names[pair.environment]},
                        {"object_face", pair.face_manipulated},
                        {"with_face", pair.face_environment},
                        {"normal", direction_json(pair.n_W)},
                        {"area", pair.area},
                        {"gap", pair.gap}});
  }
  if (report.status == apo::geometry::ContactStatus::kInterpenetrating) {
    interpenetrating = true;
    const std::string& other = environment.names[report.penetrated];
    std::ostringstream sentence;
    sentence << std::setprecision(3) << object.name << " reaches " << report.penetration.depth * 1000.0
             << " mm into " << other << " near " << format_vector(report.penetration.p_W)
             << " (distance tolerance " << tolerances.distance * 1000.0
             << " mm): the objects interpenetrate, so their contacts give no relation.";
    out["status"] = "interpenetrating";
    out["message"] = sentence.str();
    out["penetration"] = {{"with", other},
                          {"depth", report.penetration.depth},
                          {"point", direction_json(report.penetration.p_W)}};
    out["relation"] = nullptr;
    out["dof"] = nullptr;
    out["contacts"] = contacts;
    return out;
  }
  const auto normals = apo::geometry::contact_normals(report.pairs);
  classification = apo::geometry::classify(normals, tolerances.angle);
  out["status"] = "ok";
  out["relation"] = std::string(1, apo::geometry::relation_letter(classification.relation));
  out["dof"] = {{"maintaining", classification.dof.maintaining},
                {"detaching", classification.dof.detaching},
                {"constraining", classification.dof.constraining}};
  json directions = json::array();
  for (const auto& d : classification.directions_W) directions.push_back(direction_json(d));
  out["directions"] = directions;
  json region = {{"kind", region_name(classification.region.kind)},
                 {"normal", direction_json(classification.region.normal_W)},
                 {"axis", direction_json(classification.region.axis_W)}};
  json arc = json::array();
  for (const auto& d : classification.region.arc) arc.push_back(direction_json(d));
  region["arc"] = arc;
  out["region"] = region;
  out["maintaining_basis"] = basis_json(classification.maintaining_basis_W);
  out["detaching_basis"] = basis_json(classification.detaching_basis_W);
  out["contacts"] = contacts;
  return out;
}

void print_text(const json& result) {
  const std::string object = result["object"];
  if (result["status"] == "interpenetrating") {
    std::cout << result["message"].get<std::string>() << "\n";
    return;
  }
  const auto& dof = result["dof"];
  std::cout << object << ": relation " << result["relation"].get<std::string>() << " (maintaining "
            << dof["maintaining"] << ", detaching " << dof["detaching"] << ", constraining "
            << dof["constraining"] << "), " << result["contacts"].size() << " contact face pairs\n";
  for (const auto& c : result["contacts"]) {
    const Eigen::Vector3d n(c["normal"][0].get<double>(), c["normal"][1].get<double>(),
                            c["normal"][2].get<double>());
    std::cout << "  face " << c["object_face"] << " on face " << c["with_face"] << " of "
              << c["with"].get<std::string>() << ": normal " << format_vector(n) << ", area "
              << std::setprecision(4) << c["area"].get<double>() * 1e4 << " cm^2\n";
  }
}

void run_contacts(const ContactsOptions& options, apo::cli::Context& context) {
  // The knowledge base: object models and tolerances. A world of meshes needs none, so a knowledge base
  // that cannot be found is an error only once a `model:` asks for it.
  std::optional<apo::frames::KnowledgeBase> kb;
  std::optional<apo::InputError> kb_error;
  try {
    kb.emplace(apo::frames::KnowledgeBase::load(apo::cli::resolve_kb_dir(options.common)));
  } catch (const apo::InputError& e) {
    kb_error = e;
  }
  // The model of a knowledge base that loaded: its parameters frame refused as by every command.
  std::optional<apo::pipeline::Model> model;
  if (kb) model.emplace(apo::pipeline::Model::from_knowledge_base(std::move(*kb)));
  // Its contact tolerances, then the flags over them.
  ContactTolerances tolerances;
  if (model) tolerances = model->parameters().contact;
  if (options.distance_tolerance) tolerances.distance = *options.distance_tolerance;
  if (options.angle_tolerance) tolerances.angle = apo::geometry::radians(*options.angle_tolerance);
  if (options.min_area) tolerances.min_area = *options.min_area;

  apo::world::ModelResolver resolver;
  if (model) {
    resolver = apo::world::kb_model_resolver(model->kb());
  } else {
    resolver = [&kb_error](const std::string& name,
                           const apo::SourceLocation& where) -> apo::world::ObjectModel {
      throw apo::InputError(
          where, "model '" + name + "' needs the knowledge base, which did not load: " + kb_error->what());
    };
  }
  apo::world::ModelCache cache;
  const apo::world::World world = apo::world::load_world(options.world, resolver, cache);

  // One object, or every object in turn.
  std::vector<int> indices;
  if (!options.object.empty()) {
    const int index = world.index_of(options.object);
    if (index < 0) {
      std::string names;
      for (const auto& o : world.objects) names += (names.empty() ? "" : ", ") + o.name;
      throw apo::InputError({options.world}, "no object '" + options.object + "' in world " + world.name +
                                                 " (it has " + (names.empty() ? "none" : names) + ")");
    }
    indices.push_back(index);
  } else {
    for (int i = 0; i < static_cast<int>(world.objects.size()); ++i) indices.push_back(i);
  }
  bool interpenetrating = false;
  json results = json::array();
  std::vector<apo::geometry::Classification> classifications(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i)
    results.push_back(contacts_of(world, indices[i], tolerances, interpenetrating, classifications[i]));
  // The picture, written before anything is printed so that a path that cannot be written exits 2 alone.
  // An interpenetrating object has no relation to draw: then no picture at all.
  if (!options.svg.empty() && !interpenetrating) {
    std::string body;
    for (std::size_t i = 0; i < indices.size(); ++i) {
      const std::string title = world.objects[indices[i]].name + " in " + world.name;
      body += apo::view::gaussian_sphere_group(classifications[i], title,
                                               {apo::view::kSphereWidth * static_cast<double>(i), 0.0});
    }
    apo::pipeline::write_files_atomically(
        {{options.svg, apo::view::svg_document(apo::view::kSphereWidth * static_cast<double>(indices.size()),
                                               apo::view::kSphereHeight, body)}},
        {options.world});
  }
  if (options.common.json) {
    std::cout << apo::cli::json_text(options.object.empty() ? results : results.front(), 2, {options.world})
              << "\n";
  } else {
    for (const auto& r : results) print_text(r);
  }
  if (interpenetrating) {
    if (!options.svg.empty()) std::cerr << "no picture written: an object without a relation has no sphere\n";
    if (options.common.json) {
      for (const auto& r : results)
        if (r["status"] == "interpenetrating") std::cerr << r["message"].get<std::string>() << "\n";
    }
    context.exit_code = apo::cli::kNoAnswer;
  }
}

void setup_contacts(CLI::App& apo, apo::cli::Context& context) {
  auto options = std::make_shared<ContactsOptions>();
  auto* sub = apo.add_subcommand(
      "contacts",
      "contact face pairs of an object with the other objects of a world model, and their relation");
  sub->add_option("world", options->world, "the world-model file (YAML)")->required();
  sub->add_option("--object", options->object, "the manipulated object (default: every object in turn)");
  sub->add_option("--svg", options->svg,
                  "also write the Gaussian sphere of each object's relation (contact directions, admissible "
                  "region, maintaining and detaching directions) as SVG to this file");
  auto* distance = sub->add_option("--distance-tolerance", options->distance_flag,
                                   "metres: faces whose planes are closer than this are coplanar "
                                   "(default: contact-distance-tolerance of kb/parameters.yaml, 0.001)")
                       ->check(CLI::PositiveNumber);
  auto* angle = sub->add_option("--angle-tolerance", options->angle_flag,
                                "degrees: normals within this of opposite make a pair "
                                "(default: contact-angle-tolerance, 2)")
                    ->check(CLI::Range(0.0, 44.9));
  auto* area = sub->add_option("--min-area", options->area_flag,
                               "square metres: the least overlap of a pair (default: contact-min-area, 1e-6)")
                   ->check(CLI::NonNegativeNumber);
  apo::cli::add_common_options(*sub, options->common);
  sub->callback([options, distance, angle, area, &context] {
    if (distance->count() > 0) options->distance_tolerance = options->distance_flag;
    if (angle->count() > 0) options->angle_tolerance = options->angle_flag;
    if (area->count() > 0) options->min_area = options->area_flag;
    run_contacts(*options, context);
  });
}

}  // namespace
APO_REGISTER_COMMAND(setup_contacts);
