# The experiment scripts' own arguments, checked with the real scripts and binaries (few games).
add_test(NAME Scripts.FidelityCheckLayoutsAndSets
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fidelity_layouts_test.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE_DIR:rcll-bench>)
set_tests_properties(Scripts.FidelityCheckLayoutsAndSets PROPERTIES TIMEOUT 300)
add_test(NAME Scripts.FaultScenariosValidAndClean
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fault_scenarios_test.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE_DIR:rcll-bench>)
set_tests_properties(Scripts.FaultScenariosValidAndClean PROPERTIES TIMEOUT 300)
add_test(NAME Scripts.HashGuardKeep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hash_guard_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(Scripts.HashGuardKeep PROPERTIES TIMEOUT 60)
