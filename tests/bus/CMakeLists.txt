add_executable(bus_test bus_test.cpp faults_test.cpp channels_test.cpp)
target_link_libraries(bus_test rcll::bus GTest::gtest_main)
target_compile_definitions(bus_test PRIVATE RCLL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(bus_test)
# The game-log reader alone (no LCM transport): part of the sanitized CI subset.
add_executable(log_reader_test log_reader_test.cpp)
target_link_libraries(log_reader_test rcll::bus GTest::gtest_main)
gtest_discover_tests(log_reader_test)
