# GoogleTest suites of the agent, mirroring agent/: the executive and its rules here (goal trees,
# formulation, plan library, world rules, the typed facts, monitoring, teams, the node), the
# PDDL layer in pddl/, the team coordination (locks, mutexes, world-model sync) in coord/.
add_executable(agent_test fact_test.cpp goal_formulation_test.cpp world_rules_test.cpp goal_tree_test.cpp
  executive_test.cpp geometry_test.cpp plan_library_test.cpp team_test.cpp node_test.cpp
  pddl/pddl_mapping_test.cpp pddl/pddl_loop_test.cpp pddl/fact_pddl_test.cpp coord/locks_test.cpp)
target_link_libraries(agent_test rcll::agent GTest::gtest_main)
target_include_directories(agent_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # fake_world.h, fact_helper.h
gtest_discover_tests(agent_test)

# The agent's building blocks alone: PDDL action model, mutexes, world-model sync.
add_executable(agent_core_test pddl/pddl_test.cpp pddl/pddl_limits_test.cpp coord/mutex_manager_test.cpp
  coord/wm_sync_test.cpp)
target_link_libraries(agent_core_test rcll::agent GTest::gtest_main)
gtest_discover_tests(agent_core_test)

# The PDDL reader alone (no executive): small enough for the sanitized CI subset
# (scripts/check-sanitizers --ci).
add_executable(pddl_reader_test pddl/pddl_test.cpp pddl/pddl_limits_test.cpp
  ${CMAKE_SOURCE_DIR}/agent/pddl/pddl_domain.cpp ${CMAKE_SOURCE_DIR}/agent/pddl/state.cpp
  ${CMAKE_SOURCE_DIR}/agent/pddl/action_model.cpp)
target_link_libraries(pddl_reader_test rcll::domain rcll::lcmtypes GTest::gtest_main)
target_compile_definitions(pddl_reader_test PRIVATE RCLL_AGENT_PDDL_DIR="${CMAKE_SOURCE_DIR}/agent/pddl")
gtest_discover_tests(pddl_reader_test TEST_PREFIX "pddl_reader.")

# Decision-step benchmark (a program, not a test): scripts/bench-agent
add_executable(agent_bench agent_bench.cpp)
target_link_libraries(agent_bench rcll::agent)
