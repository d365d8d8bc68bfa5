# GoogleTest suite of rcll::sim, and the sim benchmark (not a ctest test).
add_executable(sim_test world_test.cpp node_test.cpp)
target_link_libraries(sim_test rcll::sim GTest::gtest_main)
gtest_discover_tests(sim_test)
