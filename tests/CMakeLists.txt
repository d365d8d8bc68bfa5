# One sub-folder of tests per library; each adds its own GoogleTest executables.
include(GoogleTest)
# Tests and fuzz targets may include every folder (the dependency rule, cmake/IncludeViews.cmake).
include_directories(${CMAKE_SOURCE_DIR})
file(GLOB TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${TEST_DIRS})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
