# The house rules, checked from the sources: scripts/check-includes (dependency rule, include loops).
add_test(NAME House.DependencyRuleAndNoIncludeLoops
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-includes
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# The size rules (issue 11): no function over 80 lines, no file over 600, but for the exceptions
# named in size-allowlist.txt (which only shrinks).
add_test(NAME House.Size
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-size --allowlist ${CMAKE_CURRENT_SOURCE_DIR}/size-allowlist.txt
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# The dependency rule enforced by the build: with each library's real compile flags, an include
# the rule forbids fails to compile and every allowed one compiles (cmake/IncludeViews.cmake).
add_test(NAME House.IncludeViews
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-include-views ${CMAKE_BINARY_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# The size check itself bites (a fixture tree: long function, long file, table, stale entry).
add_test(NAME House.SizeCheckBites COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_size_test.py)
