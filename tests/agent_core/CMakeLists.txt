# Unit tests of the agent's building blocks: PDDL action model, mutexes, world-model sync.
add_executable(agent_core_test pddl_test.cpp pddl_limits_test.cpp mutex_manager_test.cpp wm_sync_test.cpp)
target_link_libraries(agent_core_test rcll::agent GTest::gtest_main)
gtest_discover_tests(agent_core_test)

# The PDDL reader alone (no executive): small enough for the sanitized CI subset
# (scripts/check-sanitizers --ci).
add_executable(pddl_reader_test pddl_test.cpp pddl_limits_test.cpp
  ${CMAKE_SOURCE_DIR}/agent/pddl/pddl_domain.cpp ${CMAKE_SOURCE_DIR}/agent/pddl/state.cpp
  ${CMAKE_SOURCE_DIR}/agent/pddl/action_model.cpp)
target_link_libraries(pddl_reader_test rcll::domain rcll::lcmtypes GTest::gtest_main)
target_compile_definitions(pddl_reader_test PRIVATE RCLL_AGENT_PDDL_DIR="${CMAKE_SOURCE_DIR}/agent/pddl")
gtest_discover_tests(pddl_reader_test TEST_PREFIX "pddl_reader.")
