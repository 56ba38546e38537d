# Mesh import through assimp (Collada/.zae, FBX, OBJ, glTF, ...), implementing io::MeshImporter.
avatara_add_library(avatara_plugin_assimp assimp_importer.cpp)
target_link_libraries(avatara_plugin_assimp PUBLIC avatara_runtime PRIVATE assimp::assimp)
