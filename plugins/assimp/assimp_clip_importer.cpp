#include "plugins/assimp/assimp_clip_importer.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/scene.h>

namespace avatara::plugins {

namespace {

glm::quat toGlm(const aiQuaternion& q) { return glm::quat(q.w, q.x, q.y, q.z); }
glm::vec3 toGlm(const aiVector3D& v) { return {v.x, v.y, v.z}; }

template <typename Key>
std::pair<std::size_t, float> bracket(const Key* keys, unsigned count, double time) {
  if (count == 0 || time <= keys[0].mTime) return {0, 0.0f};
  for (unsigned k = 0; k + 1 < count; ++k)
    if (time < keys[k + 1].mTime) {
      const double span = keys[k + 1].mTime - keys[k].mTime;
      return {k, span > 0.0 ? float((time - keys[k].mTime) / span) : 0.0f};
    }
  return {count - 1, 0.0f};
}

void collect(const aiNode& node, int parent, body::Skeleton& skeleton, std::map<std::string, std::size_t>& index) {
  aiVector3D scale, position;
  aiQuaternion rotation;
  node.mTransformation.Decompose(scale, rotation, position);
  body::Joint joint;
  joint.name = node.mName.C_Str();
  if (joint.name.empty() || index.count(joint.name)) joint.name += "#" + std::to_string(skeleton.size());
  joint.parent = parent;
  joint.offset = toGlm(position);
  joint.restRotation = glm::normalize(toGlm(rotation));
  const int self = int(skeleton.size());
  index[joint.name] = skeleton.size();
  skeleton.joints.push_back(std::move(joint));
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(*node.mChildren[c], self, skeleton, index);
}

}  // namespace

Result<ImportedClip> readClip(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return errorAt(file.string(), "no such file");
  Assimp::Importer importer;
  // Collapse FBX's pivot helper nodes into their joints.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  const aiScene* scene = importer.ReadFile(file.string(), 0);
  if (!scene) return errorAt(file.string(), std::string("cannot import: ") + importer.GetErrorString());
  if (!scene->mRootNode) return errorAt(file.string(), "holds no node tree");
  if (scene->mNumAnimations == 0) return errorAt(file.string(), "holds no animation");
  const aiAnimation& anim = *scene->mAnimations[0];

  ImportedClip out;
  std::map<std::string, std::size_t> index;
  collect(*scene->mRootNode, -1, out.skeleton, index);
  if (out.skeleton.size() > 4096) return errorAt(file.string(), "more than 4096 nodes");

  // Frames at the density of the keys: as many as the busiest channel has.
  unsigned keys = 2;
  for (unsigned c = 0; c < anim.mNumChannels; ++c)
    keys = std::max({keys, anim.mChannels[c]->mNumPositionKeys, anim.mChannels[c]->mNumRotationKeys});
  keys = std::min(keys, 100000u);
  const double ticksPerSecond = anim.mTicksPerSecond > 0.0 ? anim.mTicksPerSecond : 25.0;
  const double duration = std::max(anim.mDuration, 0.0);
  out.clip.name = anim.mName.length ? anim.mName.C_Str() : file.stem().string();
  out.clip.jointCount = out.skeleton.size();
  out.clip.frameTime = duration > 0.0 ? float(duration / ticksPerSecond / double(keys - 1)) : 1.0f / 30.0f;
  const std::size_t frames = duration > 0.0 ? keys : 1;
  out.clip.poses.resize(frames * out.skeleton.size());
  for (std::size_t f = 0; f < frames; ++f)
    for (std::size_t j = 0; j < out.skeleton.size(); ++j)
      out.clip.poses[f * out.skeleton.size() + j] = {out.skeleton.joints[j].offset, out.skeleton.joints[j].restRotation};

  for (unsigned c = 0; c < anim.mNumChannels; ++c) {
    const aiNodeAnim& ch = *anim.mChannels[c];
    auto it = index.find(ch.mNodeName.C_Str());
    if (it == index.end()) continue;
    for (std::size_t f = 0; f < frames; ++f) {
      const double time = frames > 1 ? duration * double(f) / double(frames - 1) : 0.0;
      body::JointPose& pose = out.clip.poses[f * out.skeleton.size() + it->second];
      if (ch.mNumPositionKeys > 0) {
        auto [k, w] = bracket(ch.mPositionKeys, ch.mNumPositionKeys, time);
        const unsigned next = std::min(unsigned(k) + 1, ch.mNumPositionKeys - 1);
        pose.translation = glm::mix(toGlm(ch.mPositionKeys[k].mValue), toGlm(ch.mPositionKeys[next].mValue), w);
      }
      if (ch.mNumRotationKeys > 0) {
        auto [k, w] = bracket(ch.mRotationKeys, ch.mNumRotationKeys, time);
        const unsigned next = std::min(unsigned(k) + 1, ch.mNumRotationKeys - 1);
        pose.rotation = glm::normalize(glm::slerp(toGlm(ch.mRotationKeys[k].mValue), toGlm(ch.mRotationKeys[next].mValue), w));
      }
    }
  }
  return out;
}

bool AssimpClipImporter::handles(const std::string& extension) const {
  return !extension.empty() && Assimp::Importer().IsExtensionSupported(extension.c_str());
}

io::ClipImporters clipImporters() {
  io::ClipImporters importers;
  importers.add(std::make_unique<AssimpClipImporter>());
  return importers;
}

}  // namespace avatara::plugins
