add_executable(domain_test domain_test.cpp game_setup_test.cpp geometry2d_test.cpp input_limits_test.cpp names_test.cpp
               report_records_test.cpp report_split_test.cpp)
target_link_libraries(domain_test rcll::domain GTest::gtest_main)
target_compile_definitions(domain_test PRIVATE RCLL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(domain_test)
