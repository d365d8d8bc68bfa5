# Unit tests of the agent's building blocks: PDDL action model, mutexes, world-model sync.
add_executable(agent_core_test pddl_test.cpp mutex_manager_test.cpp wm_sync_test.cpp)
target_link_libraries(agent_core_test rcll::agent GTest::gtest_main)
gtest_discover_tests(agent_core_test)
