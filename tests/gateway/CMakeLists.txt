# rcll::gateway: framing, crypto, channel rules and config (gateway_test); the node stepped by hand
# with real loopback sockets (same binary); the .proto writer (protogen_test); end-to-end games through rcll-bench (gateway_e2e_test);
# an independent client (interop_test.py).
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

# An outside client that shares no code with the bench (python3 + python3-cryptography + protoc,
# from the protocol digest only) plays a realtime game as referee and external team.
add_test(NAME GatewayInterop.IndependentClient
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interop_test.py $<TARGET_FILE:rcll-bench> ${CMAKE_BINARY_DIR}/gateway/msgs ${CMAKE_SOURCE_DIR})
set_tests_properties(GatewayInterop.IndependentClient PROPERTIES TIMEOUT 180)
