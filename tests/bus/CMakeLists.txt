add_executable(bus_test bus_test.cpp faults_test.cpp log_reader_test.cpp)
target_link_libraries(bus_test rcll::bus GTest::gtest_main)
gtest_discover_tests(bus_test)
