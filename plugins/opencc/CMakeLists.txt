# Simplified ↔ traditional Chinese through OpenCC, implementing speech::ScriptConverter.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OPENCC REQUIRED IMPORTED_TARGET opencc)
avatara_add_library(avatara_plugin_opencc opencc_scripts.cpp)
target_link_libraries(avatara_plugin_opencc PUBLIC avatara_runtime PRIVATE PkgConfig::OPENCC)
