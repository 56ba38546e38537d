# glTF 2.0 export through tinygltf (Debian's libtinygltf-dev, a shared library): the skeleton,
# skinned meshes and the muscle face baked to morph targets, implementing io::Exporter. Images
# (the baked paint texture, graded textures) through stb (Debian's libstb-dev).
find_package(TinyGLTF REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
avatara_add_library(avatara_plugin_gltf gltf_export.cpp humanoid_skeleton.cpp joint_tracks.cpp morph_targets.cpp occlusion.cpp performance_animation.cpp talking_head.cpp texture_bake.cpp vrm_extension.cpp)
target_link_libraries(avatara_plugin_gltf PUBLIC avatara_runtime PRIVATE TinyGLTF::TinyGLTF PkgConfig::STB)
