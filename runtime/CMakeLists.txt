# libavatara_runtime: plain C++20, no Qt, no SQLite, no plugin library.
configure_file(core/build_config.h.in "${PROJECT_BINARY_DIR}/runtime/core/build_config.h" @ONLY)

avatara_add_library(avatara_runtime
  core/atomic_file.cpp
  core/data_path.cpp
  core/file_reading.cpp
  core/json_writer.cpp
  core/nearest_names.cpp
  core/result.cpp
  core/xml_file.cpp
  core/xml_text.cpp
  geometry/cone_volume.cpp
  geometry/mesh.cpp
  geometry/shell.cpp
  geometry/triangle_bvh.cpp
  geometry/weld.cpp
  body/biped.cpp
  body/bvh.cpp
  body/clip.cpp
  body/keyframe_clip.cpp
  body/envelope_weights.cpp
  body/marker_fit.cpp
  body/retarget.cpp
  body/rig.cpp
  body/shoulder_rhythm.cpp
  body/skeleton.cpp
  body/rigid_regions.cpp
  body/skin_weights.cpp
  body/skinning.cpp
  body/skinning_avx2.cpp
  body/skinning_sse2.cpp
  body/weight_smoothing.cpp
  face/bound_knowledge.cpp
  face/face_blend.cpp
  face/face_knowledge.cpp
  face/knowledge_writer.cpp
  face/face_metrics.cpp
  face/face_model.cpp
  face/face_rig.cpp
  face/linear_muscle.cpp
  face/muscle_layout.cpp
  face/muscle_layout_writer.cpp
  face/rotator.cpp
  face/sphincter_muscle.cpp
  face/symmetry_report.cpp
  io/clip_importer.cpp
  io/exporters.cpp
  io/registry.cpp
  model/avatar.cpp
  model/avatar_description.cpp
  model/avatar_frame.cpp
  model/colour_grade.cpp
  model/avatar_report.cpp
  model/landmark_writer.cpp
  model/description_copy.cpp
  model/marker_writer.cpp
  model/region.cpp
  model/region_reader.cpp
  pipeline/compile_stage.cpp
  pipeline/control_protocol.cpp
  pipeline/lipsync_stage.cpp
  pipeline/parse_stage.cpp
  pipeline/pipeline.cpp
  pipeline/recommend_stage.cpp
  pipeline/schedule.cpp
  pipeline/scheduler.cpp
  pipeline/stages.cpp
  pipeline/streaming.cpp
  pipeline/tts_stage.cpp
  pipeline/word_timing.cpp
  motion/blend.cpp
  motion/point_cloud.cpp
  motion/splice_placement.cpp
  motion/splice_timeline.cpp
  motion/splicer.cpp
  player/avatar_evaluator.cpp
  player/blinks.cpp
  player/body_language.cpp
  player/clip_player.cpp
  player/life.cpp
  player/performance_metrics.cpp
  player/performance_player.cpp
  player/schedule_player.cpp
  speech/event_lip_sync.cpp
  speech/phoneme_map.cpp
  speech/mandarin_numbers.cpp
  speech/mandarin_reader.cpp
  speech/mandarin_tones.cpp
  speech/tts_engine.cpp
  speech/viseme_track.cpp
)
target_include_directories(avatara_runtime PUBLIC "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}>")
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
target_link_libraries(avatara_runtime PUBLIC glm::glm pugixml::pugixml Threads::Threads PRIVATE Eigen3::Eigen)
# Only this file is built for AVX2+FMA; SkinningJob calls it after checking the CPU.
set_source_files_properties(body/skinning_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
