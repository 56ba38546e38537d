// What the editor writes and picks with, in the libraries where the command line can use it
// too: a muscle layout saves and loads back number for number; saving over the sample keeps
// its text wherever nothing changed (byte for byte when nothing did) and its comments where
// something did; painted weights are refused on another mesh; a ray finds the same surface
// point as testing every triangle, on the real face, deformed; an avatar saved under another
// name elsewhere takes its own files along and still finds the ones it shares.
#include <QtTest>

#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include <glm/geometric.hpp>

#include "runtime/core/angles.h"
#include "runtime/core/xml_text.h"
#include "runtime/face/face_model.h"
#include "runtime/face/knowledge_writer.h"
#include "runtime/face/muscle_layout_writer.h"
#include "runtime/face/symmetry_report.h"
#include "runtime/geometry/triangle_bvh.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/model/description_copy.h"
#include "test_support.h"

using namespace avatara;
namespace fs = std::filesystem;

namespace {

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

fs::path sampleLayoutPath() { return test::sourcePath("samples/avatars/makehuman/face/muscles.xml"); }

face::MuscleLayout loadOrFail(const fs::path& file) {
  auto layout = face::loadMuscleLayout(file);
  if (!layout) qFatal("%s", layout.error().message.c_str());
  return std::move(layout).value();
}

// Every triangle, no hierarchy: the reference the tree must agree with.
std::optional<geometry::SurfaceHit> bruteForce(const geometry::Ray& ray, std::span<const glm::vec3> positions,
                                               std::span<const geometry::Triangle> triangles) {
  geometry::TriangleBvh one;
  std::optional<geometry::SurfaceHit> best;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    one.build(positions, triangles.subspan(t, 1));
    auto hit = one.intersect(ray, positions);
    if (hit && (!best || hit->distance < best->distance)) {
      hit->triangle = static_cast<std::uint32_t>(t);
      best = hit;
    }
  }
  return best;
}

}  // namespace

class TestAuthoring : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  fs::path folder() const { return dir_.path().toStdString(); }
  static fs::path folder_(const QTemporaryDir& dir) { return dir.path().toStdString(); }

 private slots:
  void numbersReadBackExactly() {
    for (float v : {0.0f, 1.0f, -0.0065f, 0.1f, 1.4867f, 3.0e-7f, 12345.678f, -2.5e6f}) {
      const std::string text = xml_text::number(v);
      QCOMPARE(std::stof(text), v);
    }
    QCOMPARE(xml_text::number(28.0f * kDegree, kDegree), std::string("28"));
    const float odd = 0.4321987f;
    QCOMPARE(std::stof(xml_text::number(odd, kDegree)) * kDegree, odd);
    QCOMPARE(xml_text::number(-0.0f), std::string("0"));
  }

  void elementSpansReadQuotesCommentsAndNesting() {
    const std::string text = "<a>\n  <b x=\"1>2\"/>\n  <c><!-- </c> --><c/></c>\n</a>\n";
    const std::size_t b = text.find("<b"), c = text.find("<c>");
    QCOMPARE(text.substr(b, xml_text::elementSpan(text, b).end - b), std::string("<b x=\"1>2\"/>"));
    QCOMPARE(text.substr(c, xml_text::elementSpan(text, c).end - c), std::string("<c><!-- </c> --><c/></c>"));
    const auto lines = xml_text::wholeLines(text, xml_text::elementSpan(text, b));
    QCOMPARE(text.substr(lines.begin, lines.end - lines.begin), std::string("  <b x=\"1>2\"/>\n"));
    QCOMPARE(xml_text::elementSpan("<a><b></a>", 0).end, std::size_t(0));  // not well formed
  }

  void anAttributeIsSetWhereItStands() {
    using xml_text::withAttribute;
    QCOMPARE(withAttribute("<landmark name=\"a\" near=\"1 2 3\"/>", "near", "4 5 6"), std::string("<landmark name=\"a\" near=\"4 5 6\"/>"));
    QCOMPARE(withAttribute("<landmark near='1' name=\"a\">", "name", "b<"), std::string("<landmark near='1' name=\"b&lt;\">"));
    QCOMPARE(withAttribute("<x title=\"near=1\"/>", "near", "2"), std::string("<x title=\"near=1\" near=\"2\"/>"));
    QCOMPARE(withAttribute("<x\n   near=\"1\"/>", "near", "2"), std::string("<x\n   near=\"2\"/>"));
  }

  void aLayoutRoundTrips() {
    const face::MuscleLayout sample = loadOrFail(sampleLayoutPath());
    const fs::path fresh = folder() / "fresh.xml";
    std::ofstream(fresh) << face::formatMuscleLayout(sample);
    face::MuscleLayout again = loadOrFail(fresh);
    QCOMPARE(again.regions.size(), sample.regions.size());
    QVERIFY(again.regions == sample.regions);
    QVERIFY(again.linear == sample.linear);
    QVERIFY(again.sphincters == sample.sphincters);
    QVERIFY(again.rotators == sample.rotators);
    QCOMPARE(again.mesh, sample.mesh);
    // And the fresh text is itself stable.
    QCOMPARE(face::formatMuscleLayout(again), face::formatMuscleLayout(sample));
  }

  void savingAnUnchangedLayoutKeepsEveryByte() {
    const fs::path copy = folder() / "unchanged.xml";
    fs::copy_file(sampleLayoutPath(), copy, fs::copy_options::overwrite_existing);
    QVERIFY(face::saveMuscleLayout(loadOrFail(copy), copy).ok());
    QCOMPARE(readAll(copy), readAll(sampleLayoutPath()));
  }

  void savingAChangeRewritesOnlyThatElement() {
    const fs::path copy = folder() / "changed.xml";
    fs::copy_file(sampleLayoutPath(), copy, fs::copy_options::overwrite_existing);
    face::MuscleLayout layout = loadOrFail(copy);
    QVERIFY(layout.linear.size() > 3);
    layout.linear[1].muscle.elasticity = 0.0123f;
    layout.linear[1].muscle.insertion.y += 0.001f;
    const std::string removed = layout.linear[2].muscle.name;
    layout.linear.erase(layout.linear.begin() + 2);
    face::LinearMuscleSpec added = layout.linear[0];
    added.muscle.name = "risorius_test_left";
    added.mirror = "risorius_test_right";
    layout.linear.push_back(added);
    model::RegionShape painted;
    painted.kind = model::RegionShape::Kind::Painted;
    painted.signature = "13380v26756t-0123456789abcdef";
    painted.vertices = {3, 17, 4000};
    painted.weights = {1.0f, 0.25f, 0.5f};
    layout.regions.push_back({"painted_test", {{model::RegionGroup{{painted}}}, {}}});
    QVERIFY(face::saveMuscleLayout(layout, copy).ok());

    const face::MuscleLayout again = loadOrFail(copy);
    QVERIFY(again.linear == layout.linear);
    QVERIFY(again.regions == layout.regions);
    QVERIFY(again.rotators == layout.rotators);
    const std::string before = readAll(sampleLayoutPath()), after = readAll(copy);
    // The comments stay, the removed muscle goes, and the text around the changes is the
    // original's: the file grew by about what was added, not by a reformatting.
    QVERIFY(after.find("<!-- Brow muscles. -->") != std::string::npos);
    QVERIFY(after.find("<!-- Regions restricting what may move. -->") != std::string::npos);
    QVERIFY(after.find("\"" + removed + "\"") == std::string::npos);
    QVERIFY(after.find("risorius_test_left") != std::string::npos);
    QCOMPARE(after.substr(0, 400), before.substr(0, 400));
    QVERIFY(std::abs(double(after.size()) - double(before.size())) < 1200);
  }

  void expressionsRoundTripAndKeepTheirText() {
    const fs::path folder = test::sourcePath("samples/avatars/makehuman/face");
    auto knowledge = face::loadFaceKnowledge(folder / "action_units.xml", folder / "expressions.xml", folder / "visemes.xml");
    QVERIFY2(knowledge.ok(), knowledge.ok() ? "" : knowledge.error().message.c_str());
    const std::string original = readAll(folder / "expressions.xml");
    // Unchanged: every byte.
    QCOMPARE(face::mergeExpressions(original, knowledge->expressions, knowledge->expressions), original);
    // Changed, removed, added: read back as written, the rest of the text kept.
    std::vector<face::Expression> after = knowledge->expressions;
    after[0].actionUnits[12] = 0.85f;  // joy
    after.erase(after.begin() + 3);    // anger
    face::Expression wink{"wink_test", "one eye closed", {{46, 1.0f}, {12, 0.3f}}, "", 1.0f, 0};
    after.push_back(wink);
    const fs::path file = folder_(dir_) / "expressions.xml";
    std::ofstream(file, std::ios::binary) << face::mergeExpressions(original, knowledge->expressions, after);
    fs::copy_file(folder / "action_units.xml", folder_(dir_) / "action_units.xml", fs::copy_options::overwrite_existing);
    fs::copy_file(folder / "visemes.xml", folder_(dir_) / "visemes.xml", fs::copy_options::overwrite_existing);
    const std::string text = readAll(file);
    QVERIFY(text.find("<!-- About 60 named expressions") != std::string::npos);
    QVERIFY(text.find("name=\"joy_mild\" base=\"joy\" intensity=\"0.4\"") != std::string::npos);  // still based
    auto again = face::loadFaceKnowledge(folder_(dir_) / "action_units.xml", file, folder_(dir_) / "visemes.xml");
    // AU 46 is not in the sample's table: the file reads, the knowledge base refuses to bind it.
    QVERIFY2(again.ok(), again.ok() ? "" : again.error().message.c_str());
    QCOMPARE(again->expressions.size(), after.size());
    for (std::size_t i = 0; i < after.size(); ++i) {
      const face::Expression* e = again->findExpression(after[i].name);
      QVERIFY2(e, after[i].name.c_str());
      // Expressions based on joy follow the new joy, as written.
      if (e->base == "joy") continue;
      QVERIFY2(e->actionUnits == after[i].actionUnits, after[i].name.c_str());
    }
    QVERIFY(std::abs(again->findExpression("joy_mild")->actionUnits.at(12) - 0.85f * 0.4f) < 1e-6f);
  }

  void visemesRoundTripAndKeepTheirText() {
    const fs::path folder = test::sourcePath("samples/avatars/makehuman/face");
    auto knowledge = face::loadFaceKnowledge(folder / "action_units.xml", folder / "expressions.xml", folder / "visemes.xml");
    QVERIFY(knowledge.ok());
    const std::string original = readAll(folder / "visemes.xml");
    QCOMPARE(face::mergeVisemes(original, knowledge->visemes, knowledge->visemes), original);

    // Viseme 9 ("a") opens less and gains a pair; viseme 2 loses its jaw channel.
    std::vector<face::Viseme> after = knowledge->visemes;
    face::Viseme& a = *std::find_if(after.begin(), after.end(), [](const face::Viseme& v) { return v.id == 9; });
    a.actionUnits[26] = 0.8f;
    a.channels.push_back({"risorius_left", 0.25f, 0});
    a.channels.push_back({"risorius_right", 0.25f, 0});
    face::Viseme& f = *std::find_if(after.begin(), after.end(), [](const face::Viseme& v) { return v.id == 2; });
    f.channels.clear();
    const std::string merged = face::mergeVisemes(original, knowledge->visemes, after);
    QVERIFY(merged.find("<pair name=\"risorius\" value=\"0.25\"/>") != std::string::npos);
    QVERIFY(merged.find("<!-- The 20 visemes of the paper's Table 1") != std::string::npos);
    // Only the two changed elements' lines differ.
    auto lines = [](const std::string& text) {
      std::vector<std::string> out;
      std::istringstream in(text);
      for (std::string line; std::getline(in, line);) out.push_back(line);
      return out;
    };
    const auto was = lines(original), now = lines(merged);
    QCOMPARE(now.size(), was.size());
    int differing = 0;
    for (std::size_t i = 0; i < was.size(); ++i) differing += was[i] != now[i];
    QCOMPARE(differing, 2);  // the children's line of each

    const fs::path dir = folder_(dir_) / "visemes";
    fs::create_directories(dir);
    std::ofstream(dir / "visemes.xml", std::ios::binary) << merged;
    auto again = face::loadFaceKnowledge(folder / "action_units.xml", folder / "expressions.xml", dir / "visemes.xml");
    QVERIFY2(again.ok(), again.ok() ? "" : again.error().message.c_str());
    for (const face::Viseme& v : after) QVERIFY2(again->findViseme(v.id)->sameAs(v), v.name.c_str());
  }

  void mirroringWorksFromEitherSide() {
    face::MuscleLayout layout;
    layout.mesh = "skin";
    layout.symmetryX = 0.01f;
    face::LinearMuscleSpec right;
    right.muscle = {"buccinator_right", {-0.03f, 1.49f, 0.09f}, {-0.04f, 1.48f, 0.12f}, 0.5f, 0.03f, 0.05f, 0.005f};
    right.side = face::Side::Right;
    right.mirror = "buccinator_left";
    layout.linear.push_back(right);
    face::mirrorPartners(layout);
    QCOMPARE(layout.linear.size(), std::size_t(2));
    const face::LinearMuscleSpec& left = layout.linear[1];
    QCOMPARE(left.muscle.name, std::string("buccinator_left"));
    QCOMPARE(left.side, face::Side::Left);
    QVERIFY(std::abs(left.muscle.attachment.x - 0.05f) < 1e-6f);
    QCOMPARE(face::mirroredName("zygomatic_left"), std::string("zygomatic_right"));
    QCOMPARE(face::mirroredName("orbicularis"), std::string("orbicularis"));
  }

  void theSymmetryReportFindsALopsidedFace() {
    face::MuscleLayout layout = loadOrFail(sampleLayoutPath());
    QVERIFY(face::symmetryReport(layout).empty());  // the sample writes one side; the other follows
    // Written out both sides, then one side nudged: a smile that pulls further on the right.
    face::MuscleLayout both = layout;
    face::mirrorPartners(both);
    for (auto& spec : both.linear) {
      spec.mirror.clear();
      if (spec.muscle.name == "zygomatic_major_right") {
        spec.muscle.insertion.y += 0.002f;
        spec.muscle.elasticity *= 1.2f;
      }
    }
    const auto report = face::symmetryReport(both);
    QCOMPARE(report.size(), std::size_t(2));
    QCOMPARE(report[0].element, std::string("zygomatic_major_left"));
    QCOMPARE(report[0].partner, std::string("zygomatic_major_right"));
    QVERIFY2(report[0].what.find("insertion 2.0 mm") != std::string::npos, report[0].what.c_str());
    QVERIFY(report[1].what.find("elasticity") != std::string::npos);
    // A left muscle whose right partner is missing altogether.
    face::MuscleLayout lonely = layout;
    lonely.linear[0].mirror.clear();
    const auto alone = face::symmetryReport(lonely);
    QCOMPARE(alone.size(), std::size_t(1));
    QVERIFY(alone[0].what.find("no partner on the right") != std::string::npos);
  }

  void paintedWeightsAreRefusedOnAnotherMesh() {
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY2(avatar.ok(), avatar.ok() ? "" : avatar.error().message.c_str());
    face::MuscleLayout layout = loadOrFail(sampleLayoutPath());
    const geometry::Mesh& skin = avatar->findMesh("skin")->mesh;
    model::RegionShape painted;
    painted.kind = model::RegionShape::Kind::Painted;
    painted.signature = geometry::meshSignature(skin);
    painted.vertices = {10, 11};
    painted.weights = {0.5f, 1.0f};
    layout.regions.push_back({"cheek_paint", {{model::RegionGroup{{painted}}}, {}}});
    layout.linear[0].region = "cheek_paint";
    auto rig = face::FaceRig::bind(layout, *avatar);
    QVERIFY2(rig.ok(), rig.ok() ? "" : rig.error().message.c_str());

    layout.regions.back().definition.include[0].shapes[0].signature = "100v196t-00000000000000ff";
    auto refused = face::FaceRig::bind(layout, *avatar);
    QVERIFY(!refused.ok());
    QVERIFY2(refused.error().message.find("cheek_paint") != std::string::npos, refused.error().message.c_str());
    QVERIFY2(refused.error().message.find("painted on mesh 100v196t") != std::string::npos, refused.error().message.c_str());

    // And through the file: a <painted> region reads back with its weights.
    const fs::path file = folder() / "painted.xml";
    layout.regions.back().definition.include[0].shapes[0].signature = geometry::meshSignature(skin);
    QVERIFY(face::saveMuscleLayout(layout, file).ok());
    const face::MuscleLayout again = loadOrFail(file);
    QVERIFY(again.regions.back() == layout.regions.back());
  }

  void aBadPaintedRegionNamesItsLine() {
    const fs::path file = folder() / "bad_paint.xml";
    std::ofstream(file) << "<muscle-layout version=\"1\" mesh=\"skin\">\n  <region name=\"r\">\n"
                           "    <painted signature=\"x\">1 0.5 2 nan</painted>\n  </region>\n</muscle-layout>\n";
    auto layout = face::loadMuscleLayout(file);
    QVERIFY(!layout.ok());
    QVERIFY2(layout.error().message.find("bad_paint.xml:3") != std::string::npos, layout.error().message.c_str());
    QVERIFY2(layout.error().message.find("vertex 2") != std::string::npos, layout.error().message.c_str());
  }

  void rebindingOneMuscleEqualsBindingTheLayout() {
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY(avatar.ok());
    face::MuscleLayout layout = loadOrFail(sampleLayoutPath());
    face::mirrorPartners(layout);
    auto rig = face::FaceRig::bind(layout, *avatar);
    QVERIFY(rig.ok());
    for (auto& spec : layout.linear)
      if (spec.muscle.name == "zygomatic_major_left") {
        spec.muscle.elasticity *= 1.5f;
        spec.muscle.insertion.y += 0.004f;
      }
    QVERIFY(rig->rebindLinear(layout, *avatar, "zygomatic_major_left").ok());
    auto whole = face::FaceRig::bind(layout, *avatar);
    QVERIFY(whole.ok());
    for (std::size_t c = 0; c < whole->channelCount(); ++c) {
      const face::BoundField* a = rig->field(c);
      const face::BoundField* b = whole->field(c);
      QCOMPARE(a == nullptr, b == nullptr);
      if (!a) continue;
      QCOMPARE(a->vertices, b->vertices);
      QVERIFY(a->full == b->full);
    }
    QVERIFY(!rig->rebindLinear(layout, *avatar, "no_such_muscle").ok());
  }

  void theTreeFindsWhatEveryTriangleFinds() {
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY(avatar.ok());
    auto face = face::loadFaceModel(*avatar);
    QVERIFY(face.ok());
    // Smiling, so the tree is tested refitted to a deformed face, not only at rest.
    face::FaceBlend blend(face->rig, face->bound);
    blend.addActionUnits({{12, 1.0f}, {26, 0.6f}});
    model::AvatarFrame frame = model::restFrame(*avatar);
    const geometry::Mesh& skin = avatar->findMesh("skin")->mesh;
    geometry::TriangleBvh tree;
    tree.build(skin.positions, skin.triangles);
    face::evaluate(*avatar, face->rig, blend.pose(), frame);
    const auto& positions = frame.meshes[face->rig.faceMesh()].positions;
    tree.refit(positions);
    int hits = 0;
    for (float x = -0.06f; x <= 0.06f; x += 0.02f)
      for (float y = 1.46f; y <= 1.60f; y += 0.035f) {
        const geometry::Ray ray{{x, y, 1.0f}, {0.05f * x, 0.0f, -1.0f}};
        const auto fast = tree.intersect(ray, positions);
        const auto slow = bruteForce(ray, positions, skin.triangles);
        QCOMPARE(fast.has_value(), slow.has_value());
        if (!fast) continue;
        ++hits;
        QCOMPARE(fast->triangle, slow->triangle);
        QVERIFY(std::abs(fast->distance - slow->distance) < 1e-5f);
        QVERIFY(glm::dot(fast->normal, ray.direction) < 0.0f);
      }
    QVERIFY(hits > 20);  // the rays were on the face
    QVERIFY(!tree.intersect({{0.0f, 1.5f, 1.0f}, {0.0f, 0.0f, 1.0f}}, positions));  // looking away
  }

  // Save As: the copy names the same avatar from another folder; the original is untouched.
  void anAvatarSavedElsewhereTakesItsFilesAndFindsTheShared() {
    const fs::path samples = folder() / "copy-source/samples";
    fs::create_directories(samples.parent_path());
    fs::copy(test::sourcePath("samples"), samples, fs::copy_options::recursive);
    const fs::path original = samples / "avatars/makehuman/avatar.xml";
    const std::string before = readAll(original);
    const fs::path target = folder() / "elsewhere/deep/mine.xml";
    const DataSearchPath search = DataSearchPath::fromEnvironment();

    auto plan = model::planDescriptionCopy(original, target, search);
    QVERIFY2(plan, plan ? "" : plan.error().message.c_str());
    std::vector<std::string> copied;
    for (const auto& file : plan->files) copied.push_back(file.to.lexically_relative(fs::weakly_canonical(target.parent_path())).generic_string());
    std::sort(copied.begin(), copied.end());
    const std::vector<std::string> expected{"accessories/teeth.obj", "accessories/tongue.obj", "face/action_units.xml",
                                            "face/expressions.xml",  "face/muscles.xml",       "face/visemes.xml"};
    QCOMPARE(copied, expected);

    QVERIFY(model::copyDescription(original, target, search));
    QCOMPARE(readAll(original), before);
    for (const std::string& file : expected) QCOMPARE(readAll(target.parent_path() / file), readAll(original.parent_path() / file));
    // Only references changed: same lines, same comments.
    const std::string text = readAll(target);
    QCOMPARE(std::count(text.begin(), text.end(), '\n'), std::count(before.begin(), before.end(), '\n'));
    QVERIFY(text.find("<!-- The MakeHuman sample avatar") != std::string::npos);
    QVERIFY(text.find("src=\"Collada/human.zae\"") != std::string::npos);  // found on the search path from anywhere

    auto a = test::loadAvatarFile(original.string());
    auto b = test::loadAvatarFile(target.string());
    QVERIFY2(b, b ? "" : b.error().message.c_str());
    QVERIFY(a);
    QCOMPARE(b->vertexCount(), a->vertexCount());
    QCOMPARE(b->triangleCount(), a->triangleCount());
    const model::Part* head = b->findPart("head");
    QVERIFY(head);
    QCOMPARE(fs::weakly_canonical(head->motion.face.muscles), fs::weakly_canonical(target.parent_path() / "face/muscles.xml"));
    QCOMPARE(fs::weakly_canonical(head->motion.phonemeMaps.at("en")), fs::weakly_canonical(samples / "speech/phonemes_en.xml"));
    QCOMPARE(fs::weakly_canonical(b->findPart("body")->motion.bipedTemplate), fs::weakly_canonical(samples / "skeletons/biped.xml"));
    QCOMPARE(b->findLandmark("nose_tip")->position, a->findLandmark("nose_tip")->position);

    // Onto itself it is refused; a reference that leads nowhere names its line.
    auto itself = model::copyDescription(original, original, search);
    QVERIFY(!itself);
    QVERIFY(itself.error().message.find("save it instead") != std::string::npos);
    const fs::path broken = folder() / "broken/avatar.xml";
    fs::create_directories(broken.parent_path());
    std::ofstream(broken) << "<avatar name=\"x\" version=\"1\">\n  <part name=\"body\" kind=\"body\">\n"
                             "    <mesh id=\"m\" src=\"missing.obj\"/>\n  </part>\n</avatar>\n";
    auto missing = model::copyDescription(broken, folder() / "broken-copy/avatar.xml", search);
    QVERIFY(!missing);
    QVERIFY2(missing.error().message.find("avatar.xml:3") != std::string::npos, missing.error().message.c_str());
    QVERIFY(!fs::exists(folder() / "broken-copy/avatar.xml"));
  }
};

QTEST_GUILESS_MAIN(TestAuthoring)
#include "test_authoring.moc"
