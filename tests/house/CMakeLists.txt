# The house rules, checked from the sources: scripts/check-includes (dependency rule, include loops).
add_test(NAME House.DependencyRuleAndNoIncludeLoops
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-includes
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
