// The bundled MakeHuman avatar: its parts, meshes, regions and landmarks are what the
// description and the mesh file say, and the evaluated rest frame is the rest mesh.
#include <QtTest>

#include <glm/geometric.hpp>

#include "runtime/model/avatar_frame.h"
#include "test_support.h"

using namespace avatara;

class TestSampleAvatar : public QObject {
  Q_OBJECT

  model::Avatar avatar_;

 private slots:
  void initTestCase() {
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY2(avatar.ok(), avatar.ok() ? "" : avatar.error().message.c_str());
    avatar_ = std::move(avatar).value();
  }

  void partsAndCounts() {
    QCOMPARE(avatar_.name, std::string("MakeHuman"));
    QCOMPARE(avatar_.units, std::string("metre"));
    const model::Part* body = avatar_.findPart("body");
    const model::Part* head = avatar_.findPart("head");
    QVERIFY(body && head);
    QCOMPARE(body->kind, model::PartKind::Body);
    QCOMPARE(head->kind, model::PartKind::Head);
    const model::MeshInstance* skin = avatar_.findMesh("skin");
    const model::MeshInstance* eyes = avatar_.findMesh("eyes");
    QVERIFY(skin && eyes);
    QCOMPARE(skin->mesh.vertexCount(), std::size_t(13380));
    QCOMPARE(skin->mesh.sourceFaceCount, std::size_t(13378));
    QCOMPARE(eyes->mesh.vertexCount(), std::size_t(1064));
    // The mouth's accessories: teeth and a tongue, which the mesh lacks.
    const model::Part* mouth = avatar_.findPart("mouth");
    QVERIFY(mouth);
    QCOMPARE(mouth->kind, model::PartKind::Accessory);
    QVERIFY(avatar_.findMesh("teeth_upper") && avatar_.findMesh("teeth_lower") && avatar_.findMesh("tongue"));
    std::size_t accessories = 0;
    for (const auto& mesh : mouth->geometry.meshes) accessories += mesh.mesh.vertexCount();
    // The clothes: shells over the skin's regions, in the body part.
    const model::MeshInstance* shirt = avatar_.findMesh("shirt");
    const model::MeshInstance* trousers = avatar_.findMesh("trousers");
    QVERIFY(shirt && trousers);
    QCOMPARE(shirt->material, std::string("shirt"));
    QVERIFY(shirt->mesh.vertexCount() > 1000 && trousers->mesh.vertexCount() > 1000);
    // The hair: ribbons grown from the scalp, two vertices a point of every strand.
    const model::MeshInstance* hair = avatar_.findMesh("hair");
    QVERIFY(hair);
    QCOMPARE(hair->mesh.vertexCount(), std::size_t(1200 * 6 * 2));
    // The scarf: a band of 5 rows of 28 points round the neck, two ends of 12 rows of 4.
    const model::MeshInstance* scarf = avatar_.findMesh("scarf");
    QVERIFY(scarf);
    QCOMPARE(scarf->mesh.vertexCount(), std::size_t(5 * 28 + 2 * 12 * 4));
    QCOMPARE(avatar_.vertexCount(), std::size_t(13380 + 1064) + accessories + shirt->mesh.vertexCount() + trousers->mesh.vertexCount() +
                                        hair->mesh.vertexCount() + scarf->mesh.vertexCount());
  }

  void aStandingAdultInMetres() {
    const geometry::Aabb box = avatar_.bounds();
    const geometry::Aabb body = avatar_.findMesh("skin")->mesh.bounds();
    QVERIFY(std::abs(body.size().y - 1.66f) < 0.01f);  // 1.66 m tall, Y up
    QVERIFY(box.max.y - body.max.y < 0.02f);            // the hair lies close on the crown
    QVERIFY(box.min.y > -0.01f && box.min.y < 0.01f);  // standing on the floor
    QVERIFY(std::abs(box.center().x) < 0.01f);         // centred left-right
  }

  void materials() {
    const model::Material* skin = avatar_.findMaterial(avatar_.findMesh("skin")->material);
    QVERIFY(skin);
    QCOMPARE(skin->id, std::string("skin"));
    const model::Material* eye = avatar_.findMaterial(avatar_.findMesh("eyes")->material);
    QVERIFY(eye);
    QVERIFY(!eye->diffuseMap.encoded.empty());  // brown_eye.png, from inside the .zae
  }

  void landmarksSitOnTheFace() {
    const auto* nose = avatar_.findLandmark("nose_tip");
    const auto* left = avatar_.findLandmark("mouth_corner_left");
    const auto* right = avatar_.findLandmark("mouth_corner_right");
    const auto* chin = avatar_.findLandmark("chin");
    QVERIFY(nose && left && right && chin);
    QVERIFY(nose->vertex && left->vertex);
    QVERIFY(glm::length(nose->position - glm::vec3(0.0f, 1.517f, 0.160f)) < 0.003f);
    // Snapped to real vertices, which the skin mesh holds at those ids.
    QCOMPARE(avatar_.findMesh("skin")->mesh.positions[*nose->vertex], nose->position);
    // The face is symmetric: the two corners mirror each other across x = 0.
    QVERIFY(std::abs(left->position.x + right->position.x) < 1e-4f);
    QVERIFY(std::abs(left->position.y - right->position.y) < 1e-4f);
    QVERIFY(left->position.x > 0.0f);  // the avatar faces +z, so its left is +x
    QVERIFY(chin->position.y < left->position.y && left->position.y < nose->position.y);
  }

  void regions() {
    const model::Region* head = avatar_.findRegion("head");
    const model::Region* mouth = avatar_.findRegion("mouth_interior");
    QVERIFY(head && mouth);
    QVERIFY(head->contains(*avatar_.findLandmark("nose_tip")->vertex));
    // The head is a small part of the body mesh; its lowest full-weight vertex is at the neck.
    QVERIFY(head->vertices.size() > 2000 && head->vertices.size() < 6000);
    const auto& positions = avatar_.findMesh("skin")->mesh.positions;
    for (std::size_t i = 0; i < head->vertices.size(); ++i) QVERIFY(positions[head->vertices[i]].y > 1.40f);
    // The inside of the mouth lies behind the lips.
    QVERIFY(!mouth->vertices.empty());
    for (auto v : mouth->vertices) QVERIFY(positions[v].z < 0.1433f && std::abs(positions[v].x) < 0.024f);
    QCOMPARE(mouth->material, std::string("mouth-interior"));
  }

  void restFrameIsTheRestMesh() {
    const model::AvatarFrame frame = model::restFrame(avatar_);
    QCOMPARE(frame.meshes.size(), std::size_t(9));  // skin, trousers, shirt, eyes, hair, scarf, upper and lower teeth, tongue
    QCOMPARE(frame.meshes[0].positions, avatar_.findMesh("skin")->mesh.positions);
  }

  void framesStartFromRestAndNormalsFollowTheirMesh() {
    // Shear the skin in a frame and re-derive its normals: the nose's normal turns; the eyes,
    // not touched, stay put; resetting the frame brings the rest pose back exactly.
    model::AvatarFrame frame = model::restFrame(avatar_);
    for (auto& p : frame.meshes[0].positions) p.z += 0.5f * p.y;
    model::updateNormals(frame, 0);
    const auto& rest = avatar_.findMesh("skin")->mesh;
    const std::size_t nose = *avatar_.findLandmark("nose_tip")->vertex;
    QVERIFY(glm::length(frame.meshes[0].normals[nose] - rest.normals[nose]) > 0.05f);
    QCOMPARE(frame.meshes[*avatar_.meshIndex("eyes")].positions, avatar_.findMesh("eyes")->mesh.positions);
    model::resetToRest(avatar_, frame);
    QCOMPARE(frame.meshes[0].positions, rest.positions);
    QCOMPARE(frame.meshes[0].normals, rest.normals);
  }
};

QTEST_APPLESS_MAIN(TestSampleAvatar)
#include "test_sample_avatar.moc"
