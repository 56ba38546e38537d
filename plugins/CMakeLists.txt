add_subdirectory(assimp)
add_subdirectory(openmesh)
add_subdirectory(espeak)
add_subdirectory(ffmpeg)
