# Shared settings for every Avatara target: warnings on our own code, sanitizers when asked.

function(avatara_configure_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(AVATARA_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Static libraries are linked into sanitized executables; their objects need the flags, and so
# does the final link, which avatara_configure_target gives each executable.
function(avatara_add_library target)
  add_library(${target} STATIC ${ARGN})
  target_include_directories(${target} PUBLIC "${PROJECT_SOURCE_DIR}")
  avatara_configure_target(${target})
endfunction()
