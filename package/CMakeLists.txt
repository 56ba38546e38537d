# libavatara_package: the one-file `.avatara` package (SQLite, docs/package.md) — written from an
# avatar description, checked and mounted so every reader of the runtime reads it, unpacked
# back into a folder. It uses the motion database's SQLite layer and embeds a motion database.
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
avatara_add_library(avatara_package package.cpp)
target_link_libraries(avatara_package PUBLIC avatara_runtime PRIVATE avatara_motiondb PkgConfig::XXHASH)
