# libavatara_motiondb: the unit database (SQLite) — import, segmentation, annotation, pose
# features, the transition graph — and the runtime's UnitLibrary over it.
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

avatara_add_library(avatara_motiondb
  clip_codec.cpp
  clip_import.cpp
  database.cpp
  database_check.cpp
  database_edits.cpp
  database_graph.cpp
  database_import.cpp
  database_unit_library.cpp
  elan.cpp
  pose_features.cpp
  schema.cpp
  segmentation.cpp
  sqlite.cpp
  transition_graph.cpp
)
target_link_libraries(avatara_motiondb PUBLIC avatara_runtime PRIVATE SQLite::SQLite3 PkgConfig::XXHASH)
