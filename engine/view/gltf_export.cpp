#include "engine/view/gltf_export.hpp"

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <type_traits>

#include "engine/core/demand.hpp"
#include "engine/demons/finger_check.hpp"
#include "engine/geometry/angle.hpp"

namespace apo::view {
namespace {

// glTF's numbers for what the accessors hold.
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// The one buffer of the .glb (its BIN chunk), filled view by view.
class BufferWriter {
 public:
  explicit BufferWriter(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

  // Appends `count` elements of `type` (TINYGLTF_TYPE_*) made of `components` (float or uint32) as a
  // new buffer view and accessor; returns the accessor's index. Views start on 4-byte boundaries.
  template <typename T>
  int add(const std::vector<T>& components, int type, int per_element, int target,
          std::vector<double> min = {}, std::vector<double> max = {}) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    while (data.size() % 4 != 0) data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = components.size() * sizeof(T);
    if (target != 0) view.target = target;
    data.resize(data.size() + view.byteLength);
    std::memcpy(data.data() + view.byteOffset, components.data(), view.byteLength);
    model_.bufferViews.push_back(view);

    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
    accessor.componentType =
        std::is_same_v<T, float> ? TINYGLTF_COMPONENT_TYPE_FLOAT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    accessor.count = components.size() / static_cast<std::size_t>(per_element);
    accessor.type = type;
    accessor.minValues = std::move(min);
    accessor.maxValues = std::move(max);
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

 private:
  tinygltf::Model& model_;
};

// A mesh of one primitive: `vertices` (float, as glTF requires) and `triangles`, in `material`.
int add_triangles(tinygltf::Model& model, BufferWriter& buffer, const std::vector<Eigen::Vector3d>& vertices,
                  const std::vector<Eigen::Vector3i>& triangles, const std::string& name, int material) {
  std::vector<float> positions;
  std::vector<double> min(3, 0.0), max(3, 0.0);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector3f p_B = vertices[i].cast<float>();
    for (int a = 0; a < 3; ++a) {
      positions.push_back(p_B[a]);
      // The bounds of the floats actually stored, as the specification asks.
      min[a] = i == 0 ? p_B[a] : std::min<double>(min[a], p_B[a]);
      max[a] = i == 0 ? p_B[a] : std::max<double>(max[a], p_B[a]);
    }
  }
  std::vector<std::uint32_t> indices;
  for (const Eigen::Vector3i& t : triangles)
    for (int a = 0; a < 3; ++a) indices.push_back(static_cast<std::uint32_t>(t[a]));

  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] =
      buffer.add(positions, TINYGLTF_TYPE_VEC3, 3, kArrayBuffer, std::move(min), std::move(max));
  primitive.indices = buffer.add(indices, TINYGLTF_TYPE_SCALAR, 1, kElementArrayBuffer);
  primitive.material = material;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(primitive);
  model.meshes.push_back(mesh);
  return static_cast<int>(model.meshes.size()) - 1;
}

// The mesh of a polyhedron: its triangles in its body frame, in the parts' material (0).
int add_mesh(tinygltf::Model& model, BufferWriter& buffer, const geometry::Polyhedron& polyhedron,
             const std::string& name) {
  return add_triangles(model, buffer, polyhedron.mesh.vertices_B, polyhedron.mesh.triangles, name, 0);
}

// A box of `size` centred at `centre` (axes those of the frame), appended to a mesh.
void add_box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size,
             std::vector<Eigen::Vector3d>& vertices, std::vector<Eigen::Vector3i>& triangles) {
  const int first = static_cast<int>(vertices.size());
  for (int i = 0; i < 8; ++i)
    vertices.push_back(centre + 0.5 * Eigen::Vector3d((i & 1) ? size.x() : -size.x(),
                                                      (i & 2) ? size.y() : -size.y(),
                                                      (i & 4) ? size.z() : -size.z()));
  // Two triangles per side, corners by their bits (x 1, y 2, z 4).
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    triangles.emplace_back(first + q[0], first + q[1], first + q[2]);
    triangles.emplace_back(first + q[0], first + q[2], first + q[3]);
  }
}

// The gripper's shape in its grasp frame G as replay checks it for collision (demons/finger_check.hpp):
// a parallel jaw's two finger boxes closed on the part at the grasp's width, or a suction cup and stem
// as one cylinder (32 sides) on the approach axis from the cup's lip above the face back to the robot.
void gripper_shape(const TimelineGripper& g, std::vector<Eigen::Vector3d>& vertices,
                   std::vector<Eigen::Vector3i>& triangles) {
  if (g.kind == recognition::GripperKind::kSuction) {
    constexpr int kSides = 32;
    const double near = -demons::kCupLip, far = -(demons::kCupLip + g.cup.stem_length);
    for (int i = 0; i < kSides; ++i) {
      const double a = 2.0 * geometry::kPi * i / kSides;
      vertices.emplace_back(g.cup.radius * std::cos(a), g.cup.radius * std::sin(a), near);
      vertices.emplace_back(g.cup.radius * std::cos(a), g.cup.radius * std::sin(a), far);
    }
    vertices.emplace_back(0, 0, near);
    vertices.emplace_back(0, 0, far);
    const int centre_near = 2 * kSides, centre_far = 2 * kSides + 1;
    for (int i = 0; i < kSides; ++i) {
      const int j = (i + 1) % kSides;
      triangles.emplace_back(2 * i, 2 * j, 2 * j + 1);
      triangles.emplace_back(2 * i, 2 * j + 1, 2 * i + 1);
      triangles.emplace_back(centre_near, 2 * j, 2 * i);
      triangles.emplace_back(centre_far, 2 * i + 1, 2 * j + 1);
    }
    return;
  }
  demons::Grasp grasp;
  grasp.width = g.width;
  const demons::FingerBoxes boxes = demons::finger_boxes(grasp, g.fingers);
  for (const Eigen::Isometry3d& X_GF : boxes.X_GF)
    add_box(X_GF.translation(), boxes.size, vertices, triangles);
}

// glTF's rotation is a unit quaternion (x, y, z, w).
std::vector<double> rotation_of(const Eigen::Isometry3d& X_WB) {
  const Eigen::Quaterniond q(X_WB.linear());
  return {q.x(), q.y(), q.z(), q.w()};
}

std::vector<double> translation_of(const Eigen::Isometry3d& X_WB) {
  const Eigen::Vector3d p = X_WB.translation();
  return {p.x(), p.y(), p.z()};
}

// Where an object is in world k: there, else waiting in the warehouse, else where it first appears.
const Eigen::Isometry3d& pose_at(const std::vector<world::World>& worlds, const world::World* waiting,
                                 std::size_t k, const std::string& name) {
  if (const world::WorldObject* object = worlds[k].find(name)) return object->X_WB;
  if (waiting != nullptr)
    if (const world::WorldObject* object = waiting->find(name)) return object->X_WB;
  const world::WorldObject* first = nullptr;
  for (auto it = worlds.rbegin(); it != worlds.rend(); ++it)
    if (const world::WorldObject* object = it->find(name)) first = object;
  APO_DEMAND(first != nullptr, "object " + name + " is in none of the worlds");
  return first->X_WB;
}

// One animation channel pair (translation, rotation) for node `node` from its poses at times `times`.
void add_motion(BufferWriter& buffer, tinygltf::Animation& animation, int node, int times,
                const std::vector<Eigen::Isometry3d>& poses) {
  std::vector<float> translations, rotations;
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    for (double v : translation_of(poses[k])) translations.push_back(static_cast<float>(v));
    // q and -q are one rotation; the one nearer the previous key keeps the interpolation the short way.
    Eigen::Quaterniond q(poses[k].linear());
    if (k > 0 && q.dot(previous) < 0) q.coeffs() = -q.coeffs();
    previous = q;
    for (double v : {q.x(), q.y(), q.z(), q.w()}) rotations.push_back(static_cast<float>(v));
  }
  const auto channel = [&](const std::vector<float>& values, int type, int per_element, const char* path) {
    tinygltf::AnimationSampler sampler;
    sampler.input = times;
    sampler.output = buffer.add(values, type, per_element, 0);
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel c;
    c.sampler = static_cast<int>(animation.samplers.size()) - 1;
    c.target_node = node;
    c.target_path = path;
    animation.channels.push_back(c);
  };
  channel(translations, TINYGLTF_TYPE_VEC3, 3, "translation");
  channel(rotations, TINYGLTF_TYPE_VEC4, 4, "rotation");
}

// A step channel of node `node`'s scale: 1 at the times `shown` holds, 0 at the others.
void add_visibility(BufferWriter& buffer, tinygltf::Animation& animation, int node, int times,
                    const std::vector<bool>& shown) {
  std::vector<float> scales;
  for (const bool on : shown)
    for (int a = 0; a < 3; ++a) scales.push_back(on ? 1.0f : 0.0f);
  tinygltf::AnimationSampler sampler;
  sampler.input = times;
  sampler.output = buffer.add(scales, TINYGLTF_TYPE_VEC3, 3, 0);
  sampler.interpolation = "STEP";
  animation.samplers.push_back(sampler);
  tinygltf::AnimationChannel c;
  c.sampler = static_cast<int>(animation.samplers.size()) - 1;
  c.target_node = node;
  c.target_path = "scale";
  animation.channels.push_back(c);
}

std::string glb_bytes(const tinygltf::Model& model) {
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  const bool written = writer.WriteGltfSceneToStream(&model, out, false, true);
  APO_DEMAND(written, "tinygltf could not write the model");
  return out.str();
}

// The program's poses of every object of `start` at each of its key frames, in order.
std::vector<std::map<std::string, Eigen::Isometry3d>> program_poses(
    const world::World& start, const std::vector<TimelineTask>& program) {
  std::map<std::string, Eigen::Isometry3d> X_W;
  for (const world::WorldObject& object : start.objects) X_W[object.name] = object.X_WB;
  std::vector<std::map<std::string, Eigen::Isometry3d>> out;
  for (const TimelineTask& task : program) {
    APO_DEMAND(X_W.contains(task.object), "task " + task.instance + "'s object is not in the start scene");
    for (const KeyPose& key : task.keys) {
      X_W[task.object] = key.X_WB;
      out.push_back(X_W);
    }
  }
  return out;
}

std::string glb_of(const std::vector<world::World>& worlds, const world::World* waiting,
                   const world::World* start, const std::vector<TimelineTask>* program);

}  // namespace

std::string world_glb(const world::World& world) { return worlds_glb({world}, nullptr); }

std::string worlds_glb(const std::vector<world::World>& worlds, const world::World* waiting) {
  return glb_of(worlds, waiting, nullptr, nullptr);
}

std::string worlds_glb(const std::vector<world::World>& worlds, const world::World* waiting,
                       const world::World& start, const std::vector<TimelineTask>& program) {
  return glb_of(worlds, waiting, &start, &program);
}

namespace {

// The program's grippers: one node per grasp held (a task's part and its grasp: the castle's top-x, held
// from its grasp to its release through three tasks, is one node), named "gripper PART GRASP", a child of
// the root, yellow, its mesh gripper_shape() in G. In the program's animation it follows X_WG at every key
// frame of its tasks and holds still elsewhere, shown (scale 1) at its tasks' key frames only (scale 0,
// stepped, elsewhere and in the unanimated scene).
void add_grippers(tinygltf::Model& model, BufferWriter& buffer, tinygltf::Animation& animation, int times,
                  const std::vector<TimelineTask>& program) {
  std::size_t count = 0;
  for (const TimelineTask& task : program) count += task.keys.size();
  std::map<std::string, int> node_of;  // by node name
  std::map<int, std::vector<std::optional<Eigen::Isometry3d>>> poses;
  std::size_t g = 0;
  for (const TimelineTask& task : program) {
    if (!task.gripper) {
      g += task.keys.size();
      continue;
    }
    const std::string name = "gripper " + task.object + " " + task.gripper->grasp;
    auto [it, added] = node_of.emplace(name, -1);
    if (added) {
      if (model.materials.size() < 2) {
        tinygltf::Material yellow;
        yellow.name = "apo-gripper";
        yellow.pbrMetallicRoughness.baseColorFactor = {0.85, 0.85, 0.0, 1.0};
        yellow.pbrMetallicRoughness.metallicFactor = 0.0;
        yellow.pbrMetallicRoughness.roughnessFactor = 0.6;
        yellow.doubleSided = true;
        model.materials.push_back(yellow);
      }
      std::vector<Eigen::Vector3d> vertices;
      std::vector<Eigen::Vector3i> triangles;
      gripper_shape(*task.gripper, vertices, triangles);
      tinygltf::Node node;
      node.name = name;
      node.mesh = add_triangles(model, buffer, vertices, triangles, name, 1);
      node.scale = {0.0, 0.0, 0.0};
      model.nodes.push_back(node);
      it->second = static_cast<int>(model.nodes.size()) - 1;
      model.nodes[0].children.push_back(it->second);
      poses[it->second].assign(count, std::nullopt);
    }
    for (const KeyPose& key : task.keys) {
      APO_DEMAND(key.X_WG.has_value(), "a key of a task with a gripper has no gripper pose");
      poses[it->second][g++] = key.X_WG;
    }
  }
  for (auto& [node, at] : poses) {
    // Still where it was before its first key frame and after its last.
    std::optional<Eigen::Isometry3d> previous;
    for (auto& X : at) {
      if (X)
        previous = X;
      else
        X = previous;
    }
    for (auto it = at.rbegin(); it != at.rend(); ++it) {
      if (*it)
        previous = *it;
      else
        *it = previous;
    }
    std::vector<Eigen::Isometry3d> filled;
    std::vector<bool> shown;
    std::size_t k = 0;
    for (const TimelineTask& task : program) {
      const bool mine =
          task.gripper && node_of.at("gripper " + task.object + " " + task.gripper->grasp) == node;
      for (std::size_t i = 0; i < task.keys.size(); ++i, ++k) {
        filled.push_back(*at[k]);
        shown.push_back(mine);
      }
    }
    add_motion(buffer, animation, node, times, filled);
    add_visibility(buffer, animation, node, times, shown);
  }
}

std::string glb_of(const std::vector<world::World>& worlds, const world::World* waiting,
                   const world::World* start, const std::vector<TimelineTask>* program) {
  APO_DEMAND(!worlds.empty(), "no world to export");
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "apo";
  BufferWriter buffer(model);

  // One grey, rough material for every part.
  tinygltf::Material material;
  material.name = "apo-part";
  material.pbrMetallicRoughness.baseColorFactor = {0.73, 0.75, 0.78, 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.8;
  model.materials.push_back(material);

  // The objects of all worlds in order of first appearance, a mesh per polyhedron.
  std::vector<const world::WorldObject*> objects;
  std::map<std::string, int> node_of;  // the index of each object's node: the root is node 0
  for (const world::World& world : worlds)
    for (const world::WorldObject& object : world.objects)
      if (node_of.emplace(object.name, static_cast<int>(objects.size()) + 1).second)
        objects.push_back(&object);
  std::map<const geometry::Polyhedron*, int> mesh_of;
  tinygltf::Scene scene;
  scene.name = worlds.back().name;
  // glTF's up is +y, apo's +z: one root node turns the world a quarter turn about x (z to y), so that
  // viewers show it upright and the objects' nodes keep apo's poses.
  tinygltf::Node root;
  root.name = kRootNodeName;
  root.rotation = {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};
  model.nodes.push_back(root);
  scene.nodes.push_back(0);
  for (const world::WorldObject* object : objects) {
    APO_DEMAND(object->polyhedron != nullptr, "object " + object->name + " has no polyhedron");
    auto [it, added] = mesh_of.emplace(object->polyhedron.get(), -1);
    if (added)
      it->second = add_mesh(model, buffer, *object->polyhedron,
                            object->model.empty() ? object->mesh_path.stem().string() : object->model);
    // The node's own transform: the pose in the last world that holds the object.
    const world::WorldObject* last = object;
    for (const world::World& world : worlds)
      if (const world::WorldObject* o = world.find(object->name)) last = o;
    tinygltf::Node node;
    node.name = object->name;
    node.mesh = it->second;
    node.translation = translation_of(last->X_WB);
    node.rotation = rotation_of(last->X_WB);
    model.nodes.push_back(node);
    model.nodes[0].children.push_back(static_cast<int>(model.nodes.size()) - 1);
  }
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  // The animation: key frame k at k seconds, a channel pair for each object that moves.
  if (worlds.size() > 1) {
    tinygltf::Animation animation;
    animation.name = kObservationsAnimation;
    std::vector<float> seconds;
    for (std::size_t k = 0; k < worlds.size(); ++k) seconds.push_back(static_cast<float>(k));
    const int times =
        buffer.add(seconds, TINYGLTF_TYPE_SCALAR, 1, 0, {0.0}, {static_cast<double>(worlds.size() - 1)});
    for (const world::WorldObject* object : objects) {
      std::vector<Eigen::Isometry3d> poses;
      for (std::size_t k = 0; k < worlds.size(); ++k)
        poses.push_back(pose_at(worlds, waiting, k, object->name));
      bool moves = false;
      for (const Eigen::Isometry3d& X_WB : poses)
        moves = moves || (X_WB.matrix() - poses.front().matrix()).cwiseAbs().maxCoeff() > 1e-12;
      if (moves) add_motion(buffer, animation, node_of.at(object->name), times, poses);
    }
    if (!animation.channels.empty()) model.animations.push_back(animation);
  }
  // The program's animation: key frame g at g seconds, a channel pair for each object it moves.
  if (program != nullptr) {
    const auto poses_at = program_poses(*start, *program);
    tinygltf::Animation animation;
    animation.name = kProgramAnimation;
    std::vector<float> seconds;
    for (std::size_t g = 0; g < poses_at.size(); ++g) seconds.push_back(static_cast<float>(g));
    if (poses_at.size() > 1) {
      const int times =
          buffer.add(seconds, TINYGLTF_TYPE_SCALAR, 1, 0, {0.0}, {static_cast<double>(poses_at.size() - 1)});
      for (const world::WorldObject* object : objects) {
        if (!poses_at.front().contains(object->name)) continue;
        std::vector<Eigen::Isometry3d> poses;
        for (const auto& at : poses_at) poses.push_back(at.at(object->name));
        bool moves = false;
        for (const Eigen::Isometry3d& X_WB : poses)
          moves = moves || (X_WB.matrix() - poses.front().matrix()).cwiseAbs().maxCoeff() > 1e-12;
        if (moves) add_motion(buffer, animation, node_of.at(object->name), times, poses);
      }
      add_grippers(model, buffer, animation, times, *program);
    }
    if (!animation.channels.empty()) model.animations.push_back(animation);
  }
  model.buffers[0].name = "apo";
  return glb_bytes(model);
}

}  // namespace

}  // namespace apo::view
