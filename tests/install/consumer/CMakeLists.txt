# A program outside Avatara's tree that embeds it as an integrator would: found through the
# installed CMake package (tests/install/check_install.cmake builds and runs it).
cmake_minimum_required(VERSION 3.25)
project(AvataraConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(Avatara 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE Avatara::runtime Avatara::espeak Avatara::opencc)
# The glTF export, as a web integrator embeds it: the installed sample written as .glb.
add_executable(consumer-gltf gltf.cpp)
target_link_libraries(consumer-gltf PRIVATE Avatara::runtime Avatara::assimp Avatara::gltf)
