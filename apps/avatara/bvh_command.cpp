// avatara bvh info: what a motion-capture file holds.
#include <iostream>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "apps/avatara/command_line.h"
#include "apps/avatara/mapping_flags.h"
#include "runtime/body/bvh.h"
#include "runtime/body/rig.h"
#include "runtime/body/skeleton_mapping.h"
#include "runtime/model/avatar.h"

namespace avatara::cli {

namespace {

const std::vector<FlagSpec> kFlags = {
    {"json", "", "print JSON instead of text"},
    {"avatar", "FILE", "read the skeleton against this avatar's biped and joint maps (default: the biped's joint names, --joint-maps)"},
    {"joint-maps", "FILE", "joint maps to name the convention by, without --avatar"},
    kUpFlag,
    kUnitFlag,
};

const char* kSummary =
    "Reads a BVH file and prints its joints, channels, frames, frame time and duration, and how\n"
    "its skeleton is read: the naming convention detected, its up axis and unit, each joint's\n"
    "limb on the biped, the joints left over; or why it cannot play on an avatar.";

}  // namespace

int runBvh(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << usage("avatara bvh info FILE.bvh [--avatar FILE] [--up AXIS] [--unit UNIT] [--json]", kSummary, kFlags);
    return args.empty() ? kExitUsage : kExitOk;
  }
  if (args[0] != "info") return usageError("bvh", "unknown subcommand '" + args[0] + "' (expected info)");
  std::vector<std::string> rest(args.begin() + 1, args.end());
  std::string file;
  if (!rest.empty() && rest[0].rfind("--", 0) != 0) {
    file = rest[0];
    rest.erase(rest.begin());
  }
  auto flags = Flags::parse(rest, kFlags);
  if (!flags) return usageError("bvh", flags.error().message);
  if (flags->wantsHelp()) {
    std::cout << usage("avatara bvh info FILE.bvh [--avatar FILE] [--up AXIS] [--unit UNIT] [--json]", kSummary, kFlags);
    return kExitOk;
  }
  if (file.empty()) return usageError("bvh", "bvh info needs a FILE.bvh");
  auto path = resolveDataArgument(file);
  if (!path) return fail("bvh", path.error().message);
  file = *path;
  auto motion = body::readBvh(file);
  if (!motion) return fail("bvh", motion.error().message);

  auto overrides = mappingOverrides(*flags);
  if (!overrides) return usageError("bvh", overrides.error().message);
  std::vector<body::JointMap> maps;
  body::Skeleton target;  // empty: the biped's names, unchecked
  if (auto avatarFile = flags->get("avatar")) {
    auto avatar = loadAvatarFile(*avatarFile);
    if (!avatar) return fail("bvh", avatar.error().message);
    if (const body::Rig* rig = avatar->rig()) target = rig->skeleton;
    if (!avatar->jointMaps().empty()) {
      auto loaded = body::loadJointMaps(avatar->jointMaps());
      if (!loaded) return fail("bvh", loaded.error().message);
      maps = std::move(loaded).value();
    }
  } else if (auto mapsFile = flags->get("joint-maps")) {
    auto loaded = body::loadJointMaps(*mapsFile);
    if (!loaded) return fail("bvh", loaded.error().message);
    maps = std::move(loaded).value();
  }
  const body::Clip clip = motion->toClip();
  auto reading = body::readSkeleton(motion->skeleton, &clip, maps, target, *overrides);

  std::size_t joints = 0;
  for (const auto& j : motion->skeleton.joints) joints += !j.endSite;
  const double duration = motion->frameCount > 1 ? double(motion->frameCount - 1) * motion->frameTime : 0.0;
  if (flags->has("json")) {
    QJsonArray list;
    for (std::size_t j = 0; j < motion->skeleton.size(); ++j) {
      const auto& joint = motion->skeleton.joints[j];
      QJsonArray channels;
      for (auto c : motion->channels[j]) channels.append(body::toString(c));
      list.append(QJsonObject{{"name", QString::fromStdString(joint.name)},
                              {"parent", joint.parent < 0 ? QJsonValue() : QJsonValue(QString::fromStdString(motion->skeleton.joints[std::size_t(joint.parent)].name))},
                              {"offset", QJsonArray{joint.offset.x, joint.offset.y, joint.offset.z}},
                              {"endSite", joint.endSite},
                              {"channels", channels}});
    }
    const QJsonObject root{{"file", QString::fromStdString(file)},
                           {"joints", qint64(joints)},
                           {"endSites", qint64(motion->skeleton.size() - joints)},
                           {"channels", qint64(motion->channelCount())},
                           {"frames", qint64(motion->frameCount)},
                           {"frameTime", double(motion->frameTime)},
                           {"framesPerSecond", 1.0 / double(motion->frameTime)},
                           {"duration", duration},
                           {"hierarchy", list}};
    QJsonObject read;
    if (reading) {
      QJsonObject mapping;
      for (const auto& [from, to] : reading->map.joints) mapping[QString::fromStdString(from)] = QString::fromStdString(to);
      auto strings = [](const std::vector<std::string>& v) {
        QJsonArray a;
        for (const auto& s : v) a.append(QString::fromStdString(s));
        return a;
      };
      read = QJsonObject{{"convention", QString::fromStdString(reading->convention)},
                         {"conventionJoints", qint64(reading->conventionJoints)},
                         {"byStructure", reading->byStructure},
                         {"upAxis", QString::fromStdString(reading->upAxis)},
                         {"unit", QString::fromStdString(reading->unit)},
                         {"metresPerUnit", reading->metresPerUnit > 0 ? QJsonValue(double(reading->metresPerUnit)) : QJsonValue()},
                         {"mapping", mapping},
                         {"leftOver", strings(reading->leftOver)},
                         {"notes", strings(reading->notes)},
                         {"playable", true}};
    } else {
      read = QJsonObject{{"playable", false}, {"reason", QString::fromStdString(reading.error().message)}};
    }
    QJsonObject withReading = root;
    withReading["skeleton"] = read;
    std::cout << QJsonDocument(withReading).toJson(QJsonDocument::Indented).toStdString();
    return kExitOk;
  }
  std::cout << "file        " << file << "\n"
            << "joints      " << joints << " (+" << motion->skeleton.size() - joints << " end sites)\n"
            << "channels    " << motion->channelCount() << " per frame\n"
            << "frames      " << motion->frameCount << "\n"
            << "frame time  " << motion->frameTime << " s (" << 1.0 / double(motion->frameTime) << " Hz)\n"
            << "duration    " << duration << " s\n";
  if (!reading) {
    std::cout << "playable    no: " << reading.error().message << "\n";
    return kExitOk;
  }
  std::cout << "convention  " << reading->convention << (reading->byStructure ? " (limbs read from the hierarchy)" : "")
            << (maps.empty() ? " (no joint maps to name it by: --avatar or --joint-maps)" : "") << "\n"
            << "up axis     " << reading->upAxis << (reading->upGiven ? " (given)" : "") << "\n"
            << "unit        " << reading->unit << "\n";
  for (const auto& [from, to] : reading->map.joints) std::cout << "  " << from << " -> " << to << "\n";
  if (!reading->leftOver.empty()) {
    std::cout << "left over  ";
    for (const auto& j : reading->leftOver) std::cout << " " << j;
    std::cout << "\n";
  }
  for (const auto& n : reading->notes) std::cout << "note        " << n << "\n";
  return kExitOk;
}

}  // namespace avatara::cli
