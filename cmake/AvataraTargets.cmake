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
# Headers are included by their path from the source root ("runtime/core/result.h"), in the
# source tree and, installed, under include/avatara.
function(avatara_add_library target)
  add_library(${target} STATIC ${ARGN})
  target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>" "$<INSTALL_INTERFACE:include/avatara>")
  avatara_configure_target(${target})
endfunction()
