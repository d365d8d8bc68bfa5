# Unit tests of rcll::bench pieces that need no game: the game audit, run directories.
add_executable(bench_test audit_test.cpp run_dir_test.cpp)
target_link_libraries(bench_test rcll::bench GTest::gtest_main)
gtest_discover_tests(bench_test)
