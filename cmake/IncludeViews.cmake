# The dependency rule, enforced by the build (architecture.md section 2, scripts/check-includes).
# No target sees the source root. Each library gets an include "view" instead: a directory in the
# build tree holding symlinks to exactly the source folders it may include, so that
# `#include "agent/executive.h"` in sim/ fails to compile ("No such file or directory").
# The generated LCM types (<rcll/...>) come with rcll::lcmtypes, the protobuf headers with
# rcll_gateway_msgs. bench, tests and fuzz see everything.
#
#   rcll_include_view(<target> <folder>...)   target may include "<folder>/..." for each folder
#
# The view is PUBLIC: a library's executable (rcll-sim) sees what the library sees, and whoever
# links a library sees at least its view (the link graph follows the same rule).
function(rcll_include_view target)
  set(view ${CMAKE_BINARY_DIR}/include-views/${target})
  file(REMOVE_RECURSE ${view})
  file(MAKE_DIRECTORY ${view})
  foreach(folder ${ARGN})
    if(NOT IS_DIRECTORY ${CMAKE_SOURCE_DIR}/${folder})
      message(FATAL_ERROR "rcll_include_view(${target}): no source folder '${folder}'")
    endif()
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${folder} ${view}/${folder} SYMBOLIC)
  endforeach()
  target_include_directories(${target} PUBLIC ${view})
endfunction()
