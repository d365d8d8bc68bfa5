# End-to-end tests: run rcll-bench as a user does and check exit codes, reports, determinism.
add_executable(e2e_test game_test.cpp cli_test.cpp crash_test.cpp play_test.cpp hostile_test.cpp workflow_test.cpp fidelity_test.cpp render_cli_test.cpp)
target_link_libraries(e2e_test GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(e2e_test PRIVATE RCLL_BENCH_EXE="$<TARGET_FILE:rcll-bench>"
  RCLL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(e2e_test rcll-bench rcll-sim rcll-refbox rcll-agent)
gtest_discover_tests(e2e_test PROPERTIES TIMEOUT 900 DISCOVERY_TIMEOUT 30)
