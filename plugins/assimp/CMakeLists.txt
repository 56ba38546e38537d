# Mesh import through assimp (Collada/.zae, FBX, OBJ, glTF, ...), implementing io::MeshImporter.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
avatara_add_library(avatara_plugin_assimp assimp_clip_importer.cpp assimp_importer.cpp source_order.cpp)
target_link_libraries(avatara_plugin_assimp PUBLIC avatara_runtime PRIVATE assimp::assimp pugixml::pugixml PkgConfig::LIBZIP)
