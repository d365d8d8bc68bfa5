# GoogleTest suite of bench/paper_compare (report --against paper), bench/monitoring and bench/failure_causes
# (report --causes) on a fixed recorded report.
add_executable(paper_compare_test paper_compare_test.cpp failure_causes_test.cpp monitoring_test.cpp)
target_link_libraries(paper_compare_test rcll::bench GTest::gtest_main)
target_compile_definitions(paper_compare_test PRIVATE RCLL_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
gtest_discover_tests(paper_compare_test)
