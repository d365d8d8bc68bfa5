# rcll::gateway: framing, crypto, channel rules and config (gateway_test); the node stepped by hand
# with real loopback sockets (same binary); the .proto writer (protogen_test); one end-to-end game through rcll-bench (gateway_e2e_test).
add_executable(gateway_test frame_test.cpp config_test.cpp node_test.cpp writer_test.cpp)
target_link_libraries(gateway_test rcll::gateway GTest::gtest_main)
target_compile_definitions(gateway_test PRIVATE RCLL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(gateway_test PROPERTIES TIMEOUT 120)

# rcll-protogen's table reader (the .proto files of the build come from it).
add_executable(protogen_test protogen_test.cpp)
target_link_libraries(protogen_test rcll::protogen GTest::gtest_main)
target_compile_definitions(protogen_test PRIVATE RCLL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(protogen_test)

add_executable(gateway_e2e_test e2e_test.cpp)
target_link_libraries(gateway_e2e_test rcll::gateway GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(gateway_e2e_test PRIVATE RCLL_BENCH_EXE="$<TARGET_FILE:rcll-bench>"
  RCLL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(gateway_e2e_test rcll-bench rcll-sim rcll-refbox rcll-agent rcll-gateway)
gtest_discover_tests(gateway_e2e_test PROPERTIES TIMEOUT 300 DISCOVERY_TIMEOUT 30)
