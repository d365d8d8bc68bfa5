cmake_minimum_required(VERSION 3.16)
project(rcll_bench CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# Determinism: no fused multiply-add anywhere (architecture.md section 5).
add_compile_options(-ffp-contract=off -Wall -Wextra -Wno-unused-parameter)

# A compiler cache when the machine has one (never required; CI builds without it).
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Sanitized builds (scripts/check-sanitizers, the sanitized CI subset): -DRCLL_SANITIZE=ON.
# Fuzzing (scripts/fuzz, clang only): -DRCLL_FUZZ=ON instruments everything for libFuzzer.
option(RCLL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RCLL_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(RCLL_SANITIZE OR RCLL_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RCLL_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(box2d 2.4 CONFIG REQUIRED)
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Freetype)

# LCM 1.3.1 ships no CMake config and its .pc file is unusable (platform.md).
find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp REQUIRED)
find_library(LCM_LIBRARY lcm REQUIRED)
find_program(LCM_GEN lcm-gen REQUIRED)
add_library(lcm::lcm UNKNOWN IMPORTED)
set_target_properties(lcm::lcm PROPERTIES IMPORTED_LOCATION ${LCM_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${LCM_INCLUDE_DIR})

include(cmake/IncludeViews.cmake)

add_subdirectory(lcmtypes)
add_subdirectory(domain)
add_subdirectory(bus)
add_subdirectory(sim)
add_subdirectory(refbox)
add_subdirectory(agent)
add_subdirectory(render)
add_subdirectory(gateway)
add_subdirectory(bench)

# The dependency rule (architecture.md section 2), one line per library: the folders it may include.
# scripts/check-includes checks the same rule from the sources; House.IncludeViews checks both agree.
rcll_include_view(rcll_domain  domain)
rcll_include_view(rcll_bus     bus domain)
foreach(c sim refbox agent render gateway)
  rcll_include_view(rcll_${c}  ${c} bus domain)
endforeach()
rcll_include_view(rcll_bench   domain bus sim refbox agent render gateway bench)
rcll_include_view(rcll_protogen gateway domain)  # the build's .proto writer (gateway/protogen)
if(RCLL_FUZZ)
  add_subdirectory(fuzz)
endif()

option(RCLL_BUILD_TESTS "Build the GoogleTest suites" ON)
if(RCLL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
