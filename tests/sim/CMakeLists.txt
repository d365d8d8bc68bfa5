# GoogleTest suite of rcll::sim, and the sim benchmark (not a ctest test).
add_executable(sim_test world_test.cpp controller_test.cpp node_test.cpp navigation_test.cpp skills_test.cpp mps_test.cpp faults_test.cpp config_test.cpp determinism_test.cpp fuzz_test.cpp bus_test.cpp profile_test.cpp)
target_link_libraries(sim_test rcll::sim nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(sim_test PRIVATE RCLL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(sim_test)
target_compile_options(sim_test PRIVATE -Wno-missing-field-initializers)
add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench rcll::sim)
target_compile_options(sim_bench PRIVATE -Wno-missing-field-initializers)
