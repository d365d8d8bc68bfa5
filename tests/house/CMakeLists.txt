# The house rules, checked from the sources: scripts/check-includes (dependency rule, include loops).
add_test(NAME House.DependencyRuleAndNoIncludeLoops
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-includes
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# The dependency rule enforced by the build: with each library's real compile flags, an include
# the rule forbids fails to compile and every allowed one compiles (cmake/IncludeViews.cmake).
add_test(NAME House.IncludeViews
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-include-views ${CMAKE_BINARY_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
