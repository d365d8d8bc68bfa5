# The hash guard (scripts/hash-guard): fixed games in-process, every log hash against the golden
# values in log_hashes.txt. Changing them is a statement: see the script's header.
add_test(NAME HashGuard.ShippedScenariosTwoSeeds
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/hash-guard --bench $<TARGET_FILE:rcll-bench>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(HashGuard.ShippedScenariosTwoSeeds PROPERTIES TIMEOUT 600)
