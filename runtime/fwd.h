// The runtime's types that headers name without needing their definitions, declared once:
// include this instead of writing the forward declarations again, and the full header only
// where the type is used.
#pragma once

namespace avatara::model {
struct Avatar;
struct DynamicMesh;
struct AvatarFrame;
struct MeshFrame;
struct Material;
}  // namespace avatara::model

namespace avatara::face {
struct FaceModel;
struct FaceKnowledge;
struct FacePose;
class FaceRig;
}  // namespace avatara::face

namespace avatara::body {
struct Rig;
struct Skeleton;
struct Clip;
}  // namespace avatara::body

namespace avatara::pipeline {
struct Schedule;
}

namespace avatara::player {
struct BodyLanguage;
class PerformancePlayer;
}

namespace avatara::speech {
struct Speech;
class TtsEngine;
}  // namespace avatara::speech

namespace avatara::motion {
class UnitLibrary;
}
