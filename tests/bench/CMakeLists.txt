# Unit tests of rcll::bench pieces that need no game: the game audit, run directories, and the
# workflow pieces (statistics, overrides, merge, charts), the figures' data, compare's verdicts.
add_executable(bench_test audit_test.cpp run_dir_test.cpp stats_test.cpp overrides_test.cpp results_test.cpp chart_test.cpp
               figure_data_test.cpp log_diff_test.cpp compare_test.cpp sweep_param_test.cpp)
target_link_libraries(bench_test rcll::bench GTest::gtest_main)
target_compile_definitions(bench_test PRIVATE RCLL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(bench_test PROPERTIES TIMEOUT 120 DISCOVERY_TIMEOUT 30)

# report.json's schema: records, refusals, and one in-process game read through it and the CLI.
add_executable(report_schema_test report_schema_test.cpp)
target_link_libraries(report_schema_test rcll::bench GTest::gtest_main)
target_compile_definitions(report_schema_test PRIVATE RCLL_BENCH_EXE="$<TARGET_FILE:rcll-bench>"
  RCLL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(report_schema_test rcll-bench)
gtest_discover_tests(report_schema_test PROPERTIES TIMEOUT 120 DISCOVERY_TIMEOUT 30)
