// Writes an avatar as glTF binary with the installed libraries; prints what it wrote.
#include <iostream>

#include "plugins/assimp/assimp_importer.h"
#include "plugins/gltf/gltf_export.h"
#include "runtime/core/data_path.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_description.h"

int main(int argc, char** argv) {
  using namespace avatara;
  if (argc != 3) return 2;
  const plugins::AssimpImporter importer;
  auto avatar = model::loadAvatar(argv[1], importer, DataSearchPath::fromEnvironment());
  if (!avatar) return std::cerr << avatar.error().message << "\n", 1;
  auto face = face::loadFaceModel(*avatar);
  if (!face) return std::cerr << face.error().message << "\n", 1;
  auto written = gltf::writeGlb(*avatar, &*face, argv[2]);
  if (!written) return std::cerr << written.error().message << "\n", 1;
  std::cout << "glb " << written->bytes << " bytes, " << written->targets << " morph targets\n";
  return 0;
}
