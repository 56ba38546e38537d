// A spoken sentence exported as a glTF animation, as an engine plays it: the file is evaluated
// here the way glTF says a player must (each node's sampled translation and rotation, linear
// morph weights, four-joint linear skinning) and every vertex is compared with Avatara's own
// frame of the same moment — the face through its channel targets, the head, gaze and the
// spliced gestures through the joints. The timings beside the file (its extras and the
// TalkingHead JSON) are the schedule's, on the animation's clock.
#include <QtTest>

#include <set>

#include <cmath>
#include <map>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "motiondb/database.h"
#include "motiondb/database_unit_library.h"
#include "plugins/espeak/espeak_engine.h"
#include "plugins/gltf/gltf_export.h"
#include "plugins/gltf/performance_animation.h"
#include "plugins/gltf/talking_head.h"
#include "runtime/body/rig.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/pipeline/scheduler.h"
#include "runtime/player/performance_player.h"
#include "fixtures/motion_database.h"
#include "test_support.h"
#include "web_support.h"

using namespace avatara;

namespace {

const unsigned char* bytesOf(const tinygltf::Model& model, int viewIndex, std::size_t offset) {
  const tinygltf::BufferView& view = model.bufferViews[std::size_t(viewIndex)];
  return model.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset + offset;
}

// An accessor's float components, dense or sparse, `width` per element.
std::vector<float> readFloats(const tinygltf::Model& model, int index, std::size_t width) {
  const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
  std::vector<float> out(a.count * width, 0.0f);
  if (a.bufferView >= 0) std::memcpy(out.data(), bytesOf(model, a.bufferView, a.byteOffset), out.size() * sizeof(float));
  if (a.sparse.isSparse) {
    const unsigned char* indices = bytesOf(model, a.sparse.indices.bufferView, std::size_t(a.sparse.indices.byteOffset));
    const unsigned char* values = bytesOf(model, a.sparse.values.bufferView, std::size_t(a.sparse.values.byteOffset));
    for (int k = 0; k < a.sparse.count; ++k) {
      std::uint32_t i = 0;
      std::memcpy(&i, indices + 4 * k, 4);
      std::memcpy(&out[i * width], values + width * 4 * std::size_t(k), width * 4);
    }
  }
  return out;
}

std::vector<glm::vec3> readVec3(const tinygltf::Model& model, int index) {
  const std::vector<float> f = readFloats(model, index, 3);
  std::vector<glm::vec3> out(f.size() / 3);
  std::memcpy(out.data(), f.data(), f.size() * sizeof(float));
  return out;
}

// The file posed at sample `frame` of its first animation, as glTF defines it: every mesh's
// vertices in world space (metres), by mesh name.
std::map<std::string, std::vector<glm::vec3>> poseFile(const tinygltf::Model& model, std::size_t frame) {
  std::vector<glm::vec3> translation(model.nodes.size(), glm::vec3(0.0f));
  std::vector<glm::quat> rotation(model.nodes.size(), glm::quat(1, 0, 0, 0));
  std::vector<std::vector<float>> weights(model.nodes.size());
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const tinygltf::Node& node = model.nodes[n];
    if (node.translation.size() == 3) translation[n] = glm::vec3(node.translation[0], node.translation[1], node.translation[2]);
    if (node.rotation.size() == 4) rotation[n] = glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2]));
  }
  const tinygltf::Animation& animation = model.animations.at(0);
  for (const tinygltf::AnimationChannel& c : animation.channels) {
    const tinygltf::AnimationSampler& s = animation.samplers[std::size_t(c.sampler)];
    const std::size_t node = std::size_t(c.target_node);
    if (c.target_path == "translation") {
      const auto v = readFloats(model, s.output, 3);
      translation[node] = glm::vec3(v[3 * frame], v[3 * frame + 1], v[3 * frame + 2]);
    } else if (c.target_path == "rotation") {
      const auto v = readFloats(model, s.output, 4);
      rotation[node] = glm::normalize(glm::quat(v[4 * frame + 3], v[4 * frame], v[4 * frame + 1], v[4 * frame + 2]));
    } else if (c.target_path == "weights") {
      const std::size_t targets = model.meshes[std::size_t(model.nodes[node].mesh)].primitives[0].targets.size();
      const auto v = readFloats(model, s.output, 1);
      weights[node].assign(v.begin() + long(frame * targets), v.begin() + long((frame + 1) * targets));
    }
  }
  std::vector<int> parent(model.nodes.size(), -1);
  for (std::size_t n = 0; n < model.nodes.size(); ++n)
    for (int c : model.nodes[n].children) parent[std::size_t(c)] = int(n);
  std::function<glm::mat4(std::size_t)> world = [&](std::size_t n) {
    const glm::mat4 local = glm::translate(glm::mat4(1.0f), translation[n]) * glm::mat4_cast(rotation[n]);
    return parent[n] < 0 ? local : world(std::size_t(parent[n])) * local;
  };
  const tinygltf::Skin& skin = model.skins.at(0);
  const std::vector<float> ibm = readFloats(model, skin.inverseBindMatrices, 16);
  std::vector<glm::mat4> jointMatrices(skin.joints.size());
  for (std::size_t j = 0; j < skin.joints.size(); ++j)
    jointMatrices[j] = world(std::size_t(skin.joints[j])) * glm::make_mat4(&ibm[16 * j]);

  std::map<std::string, std::vector<glm::vec3>> out;
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const tinygltf::Node& node = model.nodes[n];
    if (node.mesh < 0) continue;
    const tinygltf::Primitive& p = model.meshes[std::size_t(node.mesh)].primitives[0];
    std::vector<glm::vec3> positions = readVec3(model, p.attributes.at("POSITION"));
    for (std::size_t t = 0; t < p.targets.size() && t < weights[n].size(); ++t) {
      if (weights[n][t] == 0.0f) continue;
      const std::vector<glm::vec3> delta = readVec3(model, p.targets[t].at("POSITION"));
      for (std::size_t v = 0; v < positions.size(); ++v) positions[v] += weights[n][t] * delta[v];
    }
    const tinygltf::Accessor& ja = model.accessors[std::size_t(p.attributes.at("JOINTS_0"))];
    const auto* joints = reinterpret_cast<const std::uint16_t*>(bytesOf(model, ja.bufferView, ja.byteOffset));
    const std::vector<float> w = readFloats(model, p.attributes.at("WEIGHTS_0"), 4);
    for (std::size_t v = 0; v < positions.size(); ++v) {
      glm::mat4 m(0.0f);
      for (int k = 0; k < 4; ++k) m += w[4 * v + std::size_t(k)] * jointMatrices[joints[4 * v + std::size_t(k)]];
      positions[v] = glm::vec3(m * glm::vec4(positions[v], 1.0f));
    }
    out[node.name] = std::move(positions);
  }
  return out;
}

struct Key {
  std::uint32_t x, y, z;
  bool operator<(const Key& o) const { return std::tie(x, y, z) < std::tie(o.x, o.y, o.z); }
};
Key keyOf(const glm::vec3& p) {
  Key k;
  std::memcpy(&k.x, &p.x, 4), std::memcpy(&k.y, &p.y, 4), std::memcpy(&k.z, &p.z, 4);
  return k;
}

}  // namespace

class TestExportAnimation : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  std::optional<model::Avatar> avatar_;
  std::optional<face::FaceModel> face_;
  std::optional<player::PerformancePlayer> performance_, linear_;  // as Avatara plays it; skinned as glTF skins
  gltf::BakedTargets baked_;
  gltf::SampledPerformance sampled_;
  QString glb_;
  tinygltf::Model model_;

 private slots:
  void initTestCase() {
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY2(avatar.ok(), avatar.ok() ? "" : avatar.error().message.c_str());
    avatar_ = std::move(*avatar);
    auto face = face::loadFaceModel(*avatar_);
    QVERIFY(face.ok());
    face_ = std::move(*face);

    // Gestures from the real captures: a greeting wave and an offer, spliced on their words.
    motiondb::Database db = test::makeDatabase(dir_.filePath("gestures.db"));
    test::importGestures(db, {"rest.xml", "wave.xml", "offer.xml"});
    if (QTest::currentTestFailed()) return;
    auto library = motiondb::DatabaseUnitLibrary::load(db);
    QVERIFY(library.ok());

    auto engine = plugins::EspeakEngine::create();
    QVERIFY(engine.ok());
    const QString script = dir_.filePath("script.xml");
    QFile file(script);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("<script version=\"1\"><sentence><gesture function=\"greeting\">Hello</gesture> there, I can show you "
               "<gesture function=\"offer\">this</gesture> form.</sentence></script>");
    file.close();
    pipeline::ScheduleRequest request;
    request.script = script.toStdString();
    request.framesPerSecond = 15;
    auto scheduler = pipeline::Scheduler::create(*avatar_, **engine, request);
    QVERIFY(scheduler.ok());
    auto job = (*scheduler)->wait();
    QVERIFY2(job.ok(), job.ok() ? "" : job.error().message.c_str());
    performance_.emplace(*avatar_, &*face_, *job->schedule, player::PerformanceOptions{.audioDuration = job->audio->duration()});
    auto body = performance_->realiseGestures(**library);
    QVERIFY2(body.ok(), body.ok() ? "" : body.error().message.c_str());
    QCOMPARE((*body)->splice.units.size(), std::size_t(2));
    linear_.emplace(*avatar_, &*face_, *job->schedule,
                    player::PerformanceOptions{.audioDuration = job->audio->duration(), .linearSkinning = true});
    QVERIFY(linear_->realiseGestures(**library).ok());

    baked_ = gltf::bakeTargets(*avatar_, *face_);
    sampled_ = gltf::samplePerformance(*avatar_, *performance_, &*face_, baked_, 15.0);
    sampled_.audio = "hello.wav";
    glb_ = dir_.filePath("hello.glb");
    auto written = gltf::writeGlb(*avatar_, &*face_, glb_.toStdString(), {.progress = {}, .targets = &baked_, .animation = &sampled_});
    QVERIFY2(written.ok(), written.ok() ? "" : written.error().message.c_str());
    QCOMPARE(written->animationFrames, sampled_.times.size());
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    QVERIFY2(loader.LoadBinaryFromFile(&model_, &error, &warning, glb_.toStdString()), error.c_str());
  }

  void theKhronosValidatorFindsNoError() {
    const QJsonObject report = test::validateGltf(glb_);
    QVERIFY2(!report.contains("failure") && report["errors"].toInt() == 0, QJsonDocument(report).toJson().constData());
    QCOMPARE(report["info"].toObject()["animationCount"].toInt(), 1);
  }

  void theAnimationMovesTheFaceTheHeadTheEyesAndTheArms() {
    QCOMPARE(model_.animations.size(), std::size_t(1));
    const tinygltf::Animation& a = model_.animations[0];
    std::set<std::string> rotated, weighted;
    for (const auto& c : a.channels) {
      const std::string& name = model_.nodes[std::size_t(c.target_node)].name;
      (c.target_path == "weights" ? weighted : rotated).insert(name);
    }
    for (const char* joint : {"Head", "Neck", "LeftEye", "RightEye", "RightArm", "RightForeArm", "RightHand"})
      QVERIFY2(rotated.count(joint), joint);
    for (const char* mesh : {"Head", "eyes", "teeth_lower", "tongue"}) QVERIFY2(weighted.count(mesh), mesh);
    // The speech's last viseme ends inside the animation; it starts at 0.
    const tinygltf::Accessor& time = model_.accessors[std::size_t(a.samplers[0].input)];
    QCOMPARE(time.minValues[0], 0.0);
    QVERIFY(time.maxValues[0] >= sampled_.visemes.back().end - 1e-6);
  }

  // The heart of it: what an engine shows is what Avatara shows, vertex by vertex.
  void everyVertexOfTheFileFollowsAvatarasFrame() {
    const model::Avatar& avatar = *avatar_;
    // Each glTF mesh's vertices → the avatar mesh's vertices at the same rest position.
    std::map<std::string, std::size_t> frameMeshOf;
    model::AvatarFrame frame = model::restFrame(avatar);
    for (std::size_t m = 0; m < frame.meshes.size(); ++m) frameMeshOf[avatar.meshAt(m)->id] = m;
    frameMeshOf["Head"] = frameMeshOf["Body"] = frameMeshOf.at(avatar.rig()->mesh);
    std::set<std::string> dynamic;
    for (const model::Part& part : avatar.parts)
      for (const model::DynamicMesh& d : part.motion.dynamics) dynamic.insert(d.mesh);
    std::map<std::string, std::vector<std::vector<std::uint32_t>>> sources;
    for (const tinygltf::Mesh& mesh : model_.meshes) {
      const std::size_t m = frameMeshOf.at(mesh.name);
      std::map<Key, std::vector<std::uint32_t>> byPosition;
      const auto& rest = avatar.meshAt(m)->mesh.positions;
      for (std::uint32_t v = 0; v < rest.size(); ++v) byPosition[keyOf(rest[v] * avatar.metresPerUnit)].push_back(v);
      auto& list = sources[mesh.name];
      for (const glm::vec3& p : readVec3(model_, mesh.primitives[0].attributes.at("POSITION"))) list.push_back(byPosition.at(keyOf(p)));
    }

    // Against the same performance skinned linearly, the file must agree but for the face's
    // linear blend; against Avatara's own (dual quaternions at the shoulders), by what linear
    // skinning loses there.
    model::AvatarFrame linearFrame = frame;
    double worstFace = 0.0, worstLinear = 0.0, worstOwn = 0.0;
    std::string worstOwnMesh;
    std::size_t checked = 0;
    for (std::size_t f = 0; f < sampled_.times.size(); f += 3) {
      const auto posed = poseFile(model_, f);
      performance_->evaluate(performance_->timeOfFrame(f, sampled_.fps), frame);
      linear_->evaluate(linear_->timeOfFrame(f, sampled_.fps), linearFrame);
      for (const auto& [name, positions] : posed) {
        // Hair and cloth are simulated by Avatara; the file carries them rigidly with the head
        // (a glTF player simulates nothing), so they are not compared.
        if (dynamic.count(name)) continue;
        const std::size_t m = frameMeshOf.at(name);
        const auto distance = [&](const model::AvatarFrame& to) {
          double worst = 0.0;
          for (std::size_t v = 0; v < positions.size(); ++v) {
            double best = INFINITY;  // of the avatar's vertices at this rest position
            for (std::uint32_t s : sources[name][v])
              best = std::min(best, double(glm::distance(positions[v], to.meshes[m].positions[s] * avatar.metresPerUnit)));
            worst = std::max(worst, best);
          }
          return worst;
        };
        const double linear = distance(linearFrame), own = distance(frame);
        if (name == "Body" || baked_.morphingMeshes.end() == std::find(baked_.morphingMeshes.begin(), baked_.morphingMeshes.end(), m))
          worstLinear = std::max(worstLinear, linear);
        else
          worstFace = std::max(worstFace, linear);
        if (own > worstOwn) worstOwn = own, worstOwnMesh = name;
      }
      ++checked;
    }
    qInfo("%zu frames: the face within %.2f mm of Avatara's, the rest of the body within %.3f mm; "
          "with Avatara's dual-quaternion shoulders, within %.1f mm (%s)",
          checked, worstFace * 1000.0, worstLinear * 1000.0, worstOwn * 1000.0, worstOwnMesh.c_str());
    // The face's targets blend linearly where the muscles and rotators do not quite.
    QVERIFY2(worstFace < 0.003, qPrintable(QString("the face strays %1 mm").arg(worstFace * 1000.0)));
    QVERIFY2(worstLinear < 0.0002, qPrintable(QString("the body strays %1 mm").arg(worstLinear * 1000.0)));
    QVERIFY2(worstOwn < 0.05, qPrintable(QString("the shoulders stray %1 mm").arg(worstOwn * 1000.0)));
  }

  void theTimingsBesideTheFileAreTheSchedulesOnTheAnimationsClock() {
    const tinygltf::Value& extras = model_.animations[0].extras;
    QCOMPARE(extras.Get("audio").Get<std::string>(), std::string("hello.wav"));
    const double lead = extras.Get("speechStart").GetNumberAsDouble();
    QCOMPARE(lead, performance_->lead());
    QVERIFY2(lead > 0.1, "the wave on the first word is prepared before the speech");
    const pipeline::Schedule& schedule = performance_->schedule();
    const tinygltf::Value& words = extras.Get("words");
    QCOMPARE(words.ArrayLen(), schedule.words.size());
    for (std::size_t i = 0; i < schedule.words.size(); ++i) {
      QCOMPARE(words.Get(int(i)).Get("text").Get<std::string>(), schedule.words[i].text);
      QCOMPARE(words.Get(int(i)).Get("start").GetNumberAsDouble(), schedule.words[i].start + lead);
    }
    const QJsonObject head = QJsonDocument::fromJson(QByteArray::fromStdString(gltf::talkingHeadJson(sampled_))).object();
    const QJsonArray wtimes = head["wtimes"].toArray(), visemes = head["visemes"].toArray(), vtimes = head["vtimes"].toArray();
    QCOMPARE(head["words"].toArray().size(), qsizetype(schedule.words.size()));
    QCOMPARE(wtimes[0].toInt(), int(std::lround((schedule.words[0].start + lead) * 1000.0)));
    QCOMPARE(visemes.size(), qsizetype(schedule.visemes.size()));
    const QStringList oculus = {"sil", "PP", "FF", "TH", "DD", "kk", "CH", "SS", "nn", "RR", "aa", "E", "I", "O", "U"};
    bool lipsMeet = false;
    for (qsizetype i = 0; i < visemes.size(); ++i) {
      QVERIFY2(oculus.contains(visemes[i].toString()), qPrintable(visemes[i].toString()));
      if (i) QVERIFY(vtimes[i].toInt() >= vtimes[i - 1].toInt());
      lipsMeet = lipsMeet || visemes[i].toString() == "PP";
    }
    QVERIFY2(lipsMeet, "the m of 'form' closes the lips");
  }
};

QTEST_GUILESS_MAIN(TestExportAnimation)
#include "test_export_animation.moc"
