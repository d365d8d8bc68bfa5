# libFuzzer targets (scripts/fuzz). Only with -DRCLL_FUZZ=ON and clang; each links the reader
# it fuzzes and nothing else.
# Tests and fuzz targets may include every folder (the dependency rule, cmake/IncludeViews.cmake).
include_directories(${CMAKE_SOURCE_DIR})
add_library(rcll_fuzz_pddl STATIC ${CMAKE_SOURCE_DIR}/agent/pddl/pddl_domain.cpp)
target_link_libraries(rcll_fuzz_pddl PUBLIC rcll::domain)
foreach(t scenario pddl game_log gateway_frame)
  add_executable(fuzz_${t} ${t}_fuzz.cpp)
endforeach()
# one source, two readers: the suffix of the input file picks YAML layouts or JSON game reports
add_executable(fuzz_layout game_setup_fuzz.cpp)
target_compile_definitions(fuzz_layout PRIVATE RCLL_FUZZ_SUFFIX=".yaml")
add_executable(fuzz_refbox_report game_setup_fuzz.cpp)
target_compile_definitions(fuzz_refbox_report PRIVATE RCLL_FUZZ_SUFFIX=".json")
foreach(t scenario layout refbox_report pddl game_log gateway_frame)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scenario PRIVATE rcll::domain)
target_link_libraries(fuzz_layout PRIVATE rcll::domain)
target_link_libraries(fuzz_refbox_report PRIVATE rcll::domain)
target_link_libraries(fuzz_pddl PRIVATE rcll_fuzz_pddl)
target_link_libraries(fuzz_game_log PRIVATE rcll::bus)
target_link_libraries(fuzz_gateway_frame PRIVATE rcll::gateway)
