# Forced alignment of recorded English speech with its transcript through libpocketsphinx, speech
# recognition constrained to a domain's sentences (phrase_recogniser.h), and
# the recording reader built on it (decoding through the ffmpeg plugin, espeak-ng for words
# the dictionary lacks).
find_package(PkgConfig REQUIRED)
pkg_check_modules(POCKETSPHINX REQUIRED pocketsphinx sphinxbase)
avatara_add_library(avatara_plugin_pocketsphinx transcript_aligner.cpp recording_reader.cpp phrase_recogniser.cpp)
# Debian's sphinxbase.pc names /usr/include/sphinxbase, which the package does not make (its
# headers are under the multiarch folder): only the folders that exist.
foreach(dir ${POCKETSPHINX_INCLUDE_DIRS})
  if(EXISTS "${dir}")
    target_include_directories(avatara_plugin_pocketsphinx SYSTEM PRIVATE "${dir}")
  endif()
endforeach()
target_link_libraries(avatara_plugin_pocketsphinx PUBLIC avatara_runtime PRIVATE avatara_plugin_ffmpeg avatara_plugin_espeak ${POCKETSPHINX_LIBRARIES})
