// avatara bvh info: what a motion-capture file holds.
#include <iostream>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "apps/avatara/command_line.h"
#include "runtime/body/bvh.h"

namespace avatara::cli {

namespace {

const std::vector<FlagSpec> kFlags = {{"json", "", "print JSON instead of text"}};

}  // namespace

int runBvh(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << usage("avatara bvh info FILE.bvh [--json]",
                       "Reads a BVH file and prints its joints, channels, frames, frame time and duration.", kFlags);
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
    std::cout << usage("avatara bvh info FILE.bvh [--json]", "Describes a BVH file.", kFlags);
    return kExitOk;
  }
  if (file.empty()) return usageError("bvh", "bvh info needs a FILE.bvh");
  auto path = resolveDataArgument(file);
  if (!path) return fail("bvh", path.error().message);
  file = *path;
  auto motion = body::readBvh(file);
  if (!motion) return fail("bvh", motion.error().message);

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
    std::cout << QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
    return kExitOk;
  }
  std::cout << "file        " << file << "\n"
            << "joints      " << joints << " (+" << motion->skeleton.size() - joints << " end sites)\n"
            << "channels    " << motion->channelCount() << " per frame\n"
            << "frames      " << motion->frameCount << "\n"
            << "frame time  " << motion->frameTime << " s (" << 1.0 / double(motion->frameTime) << " Hz)\n"
            << "duration    " << duration << " s\n";
  return kExitOk;
}

}  // namespace avatara::cli
