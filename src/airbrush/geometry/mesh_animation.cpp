#include "airbrush/geometry/mesh_animation.h"

#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "airbrush/core/error.h"
#include "airbrush/core/read_file.h"
#include "airbrush/geometry/internal/mesh_readers.h"
#include "airbrush/geometry/load_mesh.h"

namespace airbrush {

// What the importer read, the mesh as load_mesh reads it, and the animation.
struct MeshAnimation::State {
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  const aiAnimation* animation = nullptr;
  Mesh rest;
  std::string name;
  double ticks_per_second = 1.0, duration_ticks = 0.0;
};

namespace {

// The key pair around `t` and how far between them: keys (sorted by mTime) of any assimp key type.
template <class Key>
std::pair<const Key*, const Key*> around(const Key* keys, unsigned count, double t, float& f) {
  f = 0.0f;
  if (count == 0) return {nullptr, nullptr};
  if (count == 1 || t <= keys[0].mTime) return {&keys[0], &keys[0]};
  if (t >= keys[count - 1].mTime) return {&keys[count - 1], &keys[count - 1]};
  unsigned i = 0;
  while (i + 1 < count && keys[i + 1].mTime < t) ++i;
  const double span = keys[i + 1].mTime - keys[i].mTime;
  f = span > 0.0 ? float((t - keys[i].mTime) / span) : 0.0f;
  return {&keys[i], &keys[i + 1]};
}

aiVector3D lerp_keys(const aiVectorKey* keys, unsigned count, double t, const aiVector3D& fallback) {
  float f;
  const auto [a, b] = around(keys, count, t, f);
  return a ? a->mValue + (b->mValue - a->mValue) * f : fallback;
}

aiQuaternion slerp_keys(const aiQuatKey* keys, unsigned count, double t, const aiQuaternion& fallback) {
  float f;
  const auto [a, b] = around(keys, count, t, f);
  if (!a) return fallback;
  aiQuaternion q;
  aiQuaternion::Interpolate(q, a->mValue, b->mValue, f);
  return q.Normalize();
}

// Each node's transform at tick t: its channel's, or its own.
void globals(const aiNode& node, const aiMatrix4x4& parent, const std::map<const aiNode*, aiMatrix4x4>& local,
             std::map<const aiNode*, aiMatrix4x4>& out) {
  const auto it = local.find(&node);
  const aiMatrix4x4 global = parent * (it != local.end() ? it->second : node.mTransformation);
  out[&node] = global;
  for (unsigned c = 0; c < node.mNumChildren; ++c) globals(*node.mChildren[c], global, local, out);
}

}  // namespace

MeshAnimation::MeshAnimation(std::unique_ptr<State> state) : state_(std::move(state)) {}
MeshAnimation::MeshAnimation(MeshAnimation&&) noexcept = default;
MeshAnimation& MeshAnimation::operator=(MeshAnimation&&) noexcept = default;
MeshAnimation::~MeshAnimation() = default;

MeshAnimation MeshAnimation::load(const std::string& path) {
  if (path.rfind("builtin:", 0) == 0) throw Error(path, "holds no animation (a built-in mesh)");
  std::string bytes = read_file_bytes(path, "a mesh file");
  auto state = std::make_unique<State>();
  std::string ext =
      path.size() > 3 && path.substr(path.size() - 3) == ".gz" ? path.substr(0, path.size() - 3) : path;
  ext = ext.substr(ext.find_last_of('.') + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext != "gltf" && ext != "glb")
    throw Error(path, "an animation is read from glTF or GLB files only (use a mesh sequence, --sequence)");
  state->rest = load_mesh_from_memory(bytes, path);  // the checks and the mesh load_mesh gives
  bytes = detail::gunzip_bytes(bytes, path);
  state->scene = &detail::import_with_assimp(state->importer, bytes, ext, path);
  if (state->scene->mNumAnimations == 0 || !state->scene->mAnimations[0])
    throw Error(path, "holds no animation (it draws as a still mesh)");
  state->animation = state->scene->mAnimations[0];
  state->name = state->animation->mName.C_Str();
  // assimp's glTF importer counts in milliseconds; a file that says nothing, 25 ticks a second (assimp's
  // own).
  state->ticks_per_second =
      state->animation->mTicksPerSecond > 0.0 ? state->animation->mTicksPerSecond : 25.0;
  state->duration_ticks = std::max(0.0, state->animation->mDuration);
  return MeshAnimation(std::move(state));
}

const std::string& MeshAnimation::name() const {
  return state_->name;
}

double MeshAnimation::duration_seconds() const {
  return state_->duration_ticks / state_->ticks_per_second;
}

int MeshAnimation::frame_count(int fps) const {
  return static_cast<int>(std::floor(duration_seconds() * fps + 1e-9)) + 1;
}

Mesh MeshAnimation::pose(double seconds) const {
  const State& s = *state_;
  const aiScene& scene = *s.scene;
  const aiAnimation& anim = *s.animation;
  const double t = std::clamp(seconds * s.ticks_per_second, 0.0, s.duration_ticks);
  // The animated nodes' local transforms at t, then every node's global one.
  std::map<const aiNode*, aiMatrix4x4> local, global;
  for (unsigned c = 0; c < anim.mNumChannels; ++c) {
    const aiNodeAnim& ch = *anim.mChannels[c];
    const aiNode* node = scene.mRootNode->FindNode(ch.mNodeName);
    if (!node) continue;
    aiVector3D scale, position;
    aiQuaternion rotation;
    node->mTransformation.Decompose(scale, rotation, position);
    local[node] = aiMatrix4x4(lerp_keys(ch.mScalingKeys, ch.mNumScalingKeys, t, scale),
                              slerp_keys(ch.mRotationKeys, ch.mNumRotationKeys, t, rotation),
                              lerp_keys(ch.mPositionKeys, ch.mNumPositionKeys, t, position));
  }
  globals(*scene.mRootNode, aiMatrix4x4(), local, global);
  // Morph weights at t, by the node whose meshes they weigh (assimp names the channel by the node).
  std::map<const aiNode*, std::vector<float>> morph;
  for (unsigned c = 0; c < anim.mNumMorphMeshChannels; ++c) {
    const aiMeshMorphAnim& ch = *anim.mMorphMeshChannels[c];
    const aiNode* node = scene.mRootNode->FindNode(ch.mName);
    if (!node || ch.mNumKeys == 0) continue;
    float f;
    const auto [a, b] = around(ch.mKeys, ch.mNumKeys, t, f);
    std::vector<float>& w = morph[node];
    for (const auto& [key, share] : {std::pair{a, 1.0f - f}, std::pair{b, f}})
      for (unsigned k = 0; k < key->mNumValuesAndWeights; ++k) {
        const unsigned target = key->mValues[k];
        if (target >= w.size()) w.resize(target + 1, 0.0f);
        w[target] += share * float(key->mWeights[k]);
      }
  }
  // The vertices, in the order the reader appends them (node by node, depth first, mesh by mesh).
  Mesh out = s.rest;
  std::size_t next = 0;
  std::vector<aiVector3D> morphed, skinned;
  std::vector<float> weight;
  const auto visit = [&](const auto& self, const aiNode& node) -> void {
    const aiMatrix4x4& g = global.at(&node);
    const auto weights = morph.find(&node);
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
      const aiMesh& src = *scene.mMeshes[node.mMeshes[m]];
      morphed.assign(src.mVertices, src.mVertices + src.mNumVertices);
      for (unsigned k = 0; k < src.mNumAnimMeshes; ++k) {
        const aiAnimMesh& target = *src.mAnimMeshes[k];
        const float w = weights != morph.end() ? (k < weights->second.size() ? weights->second[k] : 0.0f)
                                               : target.mWeight;
        if (w == 0.0f || !target.mVertices) continue;
        for (unsigned v = 0; v < src.mNumVertices; ++v)
          morphed[v] += (target.mVertices[v] - src.mVertices[v]) * w;
      }
      // Skinned: each vertex by its joints (their transforms now times their inverse bind matrices); a vertex
      // no joint weighs stays with the mesh's node.
      skinned.assign(src.mNumVertices, aiVector3D(0.0f));
      weight.assign(src.mNumVertices, 0.0f);
      for (unsigned b = 0; b < src.mNumBones; ++b) {
        const aiBone& bone = *src.mBones[b];
        const aiNode* joint = scene.mRootNode->FindNode(bone.mName);
        if (!joint) continue;
        const aiMatrix4x4 skin = global.at(joint) * bone.mOffsetMatrix;
        for (unsigned k = 0; k < bone.mNumWeights; ++k) {
          const aiVertexWeight& vw = bone.mWeights[k];
          if (vw.mVertexId >= src.mNumVertices) continue;
          skinned[vw.mVertexId] += (skin * morphed[vw.mVertexId]) * vw.mWeight;
          weight[vw.mVertexId] += vw.mWeight;
        }
      }
      for (unsigned v = 0; v < src.mNumVertices && next < out.positions.size(); ++v, ++next) {
        const aiVector3D p = weight[v] > 0.0f ? skinned[v] / weight[v] : g * morphed[v];
        out.positions[next] = {p.x, p.y, p.z};
      }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) self(self, *node.mChildren[c]);
  };
  visit(visit, *scene.mRootNode);
  if (next != out.positions.size())
    throw Error(out.source, "the animation's scene and the mesh read from it differ", Error::Kind::internal);
  return out;
}

}  // namespace airbrush
