# The experiment scripts' own arguments, checked with the real scripts and binaries (few games).
add_test(NAME Scripts.FidelityCheckOwnLayouts
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fidelity_layouts_test.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE_DIR:rcll-bench>)
set_tests_properties(Scripts.FidelityCheckOwnLayouts PROPERTIES TIMEOUT 300)
