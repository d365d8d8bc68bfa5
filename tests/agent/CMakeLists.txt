# GoogleTest suite of the agent's goal reasoning executive (goal trees, plan library, monitoring).
add_executable(agent_test fact_test.cpp goal_tree_test.cpp executive_test.cpp plan_library_test.cpp locks_test.cpp team_test.cpp pddl_mapping_test.cpp pddl_loop_test.cpp node_test.cpp)
target_link_libraries(agent_test rcll::agent GTest::gtest_main)
gtest_discover_tests(agent_test)

# Decision-step benchmark (a program, not a test): scripts/bench-agent
add_executable(agent_bench agent_bench.cpp)
target_link_libraries(agent_bench rcll::agent)
