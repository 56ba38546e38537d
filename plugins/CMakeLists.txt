add_subdirectory(assimp)
