#include "apps/live-help/clip_packet.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "runtime/core/json_writer.h"

namespace avatara::livehelp {

RestPose restPose(const gltf::HumanoidSkeleton& skeleton, float metresPerUnit) {
  RestPose rest;
  for (const gltf::HumanoidJoint& j : skeleton.joints) rest.names.push_back(j.name);
  rest.locals = gltf::restLocals(skeleton, metresPerUnit);
  return rest;
}

namespace {

void appendFloats(std::string& out, const std::vector<float>& values) {
  const std::size_t at = out.size();
  out.resize(at + values.size() * sizeof(float));
  std::memcpy(out.data() + at, values.data(), values.size() * sizeof(float));
}

}  // namespace

std::string clipPacket(const PacketInfo& info, const gltf::SampledPerformance& sampled, const gltf::JointTracks& tracks,
                       const RestPose& rest, const std::string& wav) {
  const std::size_t frames = sampled.times.size();
  // What moves: joints whose rotation leaves its rest, joints whose offset does, targets ever on.
  std::vector<std::size_t> turning, moving, targets;
  for (std::size_t j = 0; j < tracks.rotations.size(); ++j) {
    const bool turns = std::any_of(tracks.rotations[j].begin(), tracks.rotations[j].end(),
                                   [&](const glm::quat& q) { return 1.0f - std::fabs(glm::dot(q, rest.locals[j].rotation)) > 1e-7f; });
    const bool moves = std::any_of(tracks.translations[j].begin(), tracks.translations[j].end(),
                                   [&](const glm::vec3& t) { return glm::distance(t, rest.locals[j].translation) > 1e-5f; });
    if (turns) turning.push_back(j);
    if (moves) moving.push_back(j);
  }
  const std::size_t targetCount = sampled.weights.empty() ? 0 : sampled.weights.front().size();
  for (std::size_t t = 0; t < targetCount; ++t)
    if (std::any_of(sampled.weights.begin(), sampled.weights.end(), [&](const std::vector<float>& w) { return std::fabs(w[t]) > 1e-4f; }))
      targets.push_back(t);

  JsonWriter json(true);
  json.beginObject();
  json.key("type").value(info.type);
  json.key("answer").value(std::size_t(info.answer));
  json.key("index").value(std::size_t(info.index));
  if (!info.behaviour.empty()) json.key("behaviour").value(info.behaviour);
  json.key("text").value(info.text);
  json.key("fps").value(sampled.fps);
  json.key("frames").value(frames);
  json.key("lead").value(sampled.lead);
  json.key("duration").value(frames ? double(sampled.times.back()) : 0.0);
  json.key("joints").beginArray();
  for (std::size_t j : turning) json.value(rest.names[j]);
  json.endArray();
  json.key("translated").beginArray();
  for (std::size_t j : moving) json.value(rest.names[j]);
  json.endArray();
  json.key("targets").beginArray();
  for (std::size_t t : targets) json.value(t);
  json.endArray();
  json.key("words").beginArray();
  for (const gltf::TimedMark& w : sampled.words)
    json.beginObject().key("text").value(w.text).key("start").value(w.start).key("end").value(w.end).endObject();
  json.endArray();
  json.key("audioBytes").value(wav.size());
  json.endObject();
  std::string header = json.text();
  while (header.size() % 4) header += ' ';

  std::vector<float> rotations, translations, weights;
  rotations.reserve(frames * turning.size() * 4);
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t j : turning) {
      const glm::quat& q = tracks.rotations[j][f];
      rotations.insert(rotations.end(), {q.x, q.y, q.z, q.w});
    }
    for (std::size_t j : moving) {
      const glm::vec3& t = tracks.translations[j][f];
      translations.insert(translations.end(), {t.x, t.y, t.z});
    }
    for (std::size_t t : targets) weights.push_back(sampled.weights[f][t]);
  }
  std::string packet;
  const std::uint32_t headerBytes = std::uint32_t(header.size());
  packet.append(reinterpret_cast<const char*>(&headerBytes), 4);
  packet += header;
  appendFloats(packet, rotations);
  appendFloats(packet, translations);
  appendFloats(packet, weights);
  packet += wav;
  return packet;
}

}  // namespace avatara::livehelp
