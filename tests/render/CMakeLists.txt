add_executable(render_test render_test.cpp)
target_link_libraries(render_test rcll::render GTest::gtest_main)
target_compile_definitions(render_test PRIVATE RCLL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(render_test)
