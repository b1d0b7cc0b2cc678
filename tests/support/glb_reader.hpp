// The tests' reading of a .glb file through assimp, a glTF 2.0 reader independent of the tinygltf that
// writes it: each named node's transform, its mesh's vertex count and bounding box (in the node's own
// frame), and the first and last key frames of its channel in each animation. Header-only (assimp).
#pragma once

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace apo::testing {

/// A node's channel in one animation.
struct GlbKeys {
  Eigen::Isometry3d X_WB_first = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WB_last = Eigen::Isometry3d::Identity();
  std::size_t count = 0;  ///< Position keys.
};

/// One node of a glTF scene as assimp reads it.
struct GlbNode {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< The node's transform (its own, unanimated).
  std::size_t vertex_count = 0;                            ///< Of its meshes, all together.
  Eigen::AlignedBox3d box_B;                               ///< Of its meshes' vertices, node frame.
  std::optional<Eigen::Isometry3d> X_WB_first_key;         ///< Its pose at the animation's first key.
  std::optional<Eigen::Isometry3d> X_WB_last_key;          ///< Its pose at the animation's last key.
  std::size_t key_count = 0;                               ///< Position keys of its channel (0: none).
  /// The keys of its channel in each animation that moves it, by the animation's name. The fields
  /// above are those of the first animation.
  std::map<std::string, GlbKeys> animations;
};

/// The nodes of a .glb file by name, in file order (`order`). Throws std::runtime_error with assimp's
/// message when it cannot read the bytes.
struct GlbScene {
  std::map<std::string, GlbNode> nodes;
  std::vector<std::string> order;
  std::size_t animation_count = 0;
  std::vector<std::string> animation_names;  ///< In file order.
  /// The transform of the parent of the first named node (the identity when it is the root).
  Eigen::Isometry3d X_parent = Eigen::Isometry3d::Identity();
};

inline Eigen::Isometry3d isometry_of(const aiMatrix4x4& m) {
  Eigen::Matrix4d matrix;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) matrix(r, c) = m[r][c];
  Eigen::Isometry3d X;
  X.matrix() = matrix;
  return X;
}

inline GlbScene read_glb(const std::string& bytes) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), 0, "glb");
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw std::runtime_error(std::string("assimp cannot read the .glb: ") + importer.GetErrorString());
  GlbScene out;
  // The nodes: assimp puts the scene's nodes under one root it makes when there are several.
  std::vector<const aiNode*> stack{scene->mRootNode};
  std::vector<const aiNode*> named;
  for (std::size_t i = 0; i < stack.size(); ++i) {
    const aiNode* node = stack[i];
    if (node->mNumMeshes > 0) named.push_back(node);
    for (unsigned c = 0; c < node->mNumChildren; ++c) stack.push_back(node->mChildren[c]);
  }
  if (!named.empty() && named.front()->mParent != nullptr)
    out.X_parent = isometry_of(named.front()->mParent->mTransformation);
  for (const aiNode* node : named) {
    GlbNode n;
    n.X_WB = isometry_of(node->mTransformation);
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
      n.vertex_count += mesh->mNumVertices;
      for (unsigned v = 0; v < mesh->mNumVertices; ++v)
        n.box_B.extend(Eigen::Vector3d(mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z));
    }
    out.order.push_back(node->mName.C_Str());
    out.nodes[node->mName.C_Str()] = n;
  }
  // The animation's last key of each channel.
  out.animation_count = scene->mNumAnimations;
  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    const aiAnimation* animation = scene->mAnimations[a];
    out.animation_names.push_back(animation->mName.C_Str());
    for (unsigned c = 0; c < animation->mNumChannels; ++c) {
      const aiNodeAnim* channel = animation->mChannels[c];
      auto it = out.nodes.find(channel->mNodeName.C_Str());
      if (it == out.nodes.end() || channel->mNumPositionKeys == 0 || channel->mNumRotationKeys == 0) continue;
      const auto key = [&](unsigned position, unsigned rotation) {
        const aiVector3D& p = channel->mPositionKeys[position].mValue;
        const aiQuaternion& q = channel->mRotationKeys[rotation].mValue;
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
        X.translation() = Eigen::Vector3d(p.x, p.y, p.z);
        return X;
      };
      const GlbKeys keys{key(0, 0), key(channel->mNumPositionKeys - 1, channel->mNumRotationKeys - 1),
                         channel->mNumPositionKeys};
      it->second.animations[animation->mName.C_Str()] = keys;
      if (a != 0) continue;
      it->second.X_WB_first_key = keys.X_WB_first;
      it->second.X_WB_last_key = keys.X_WB_last;
      it->second.key_count = keys.count;
    }
  }
  return out;
}

}  // namespace apo::testing
