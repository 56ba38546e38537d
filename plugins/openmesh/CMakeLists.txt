# Topology work through OpenMesh: subdivision and decimation of runtime meshes.
find_package(OpenMesh CONFIG REQUIRED)
avatara_add_library(avatara_plugin_openmesh mesh_topology.cpp levels_of_detail.cpp)
target_link_libraries(avatara_plugin_openmesh PUBLIC avatara_runtime PRIVATE OpenMeshCore OpenMeshTools)
# OpenMesh's headers are not warning-clean under -Wshadow.
target_compile_options(avatara_plugin_openmesh PRIVATE -Wno-shadow)
