# rcll::gateway: the 2019 refbox protocol (protobuf_comm over TCP/UDP) as a bus node, and its thin
# executable rcll-gateway. Messages: our own .proto files in msgs/ (the upstream wire contract).
find_package(Protobuf REQUIRED)
file(GLOB GATEWAY_PROTOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/msgs/*.proto)
protobuf_generate_cpp(GATEWAY_PB_SRCS GATEWAY_PB_HDRS ${GATEWAY_PROTOS})
add_library(rcll_gateway_msgs STATIC ${GATEWAY_PB_SRCS} ${GATEWAY_PB_HDRS})
target_include_directories(rcll_gateway_msgs SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(rcll_gateway_msgs PUBLIC protobuf::libprotobuf)
target_compile_options(rcll_gateway_msgs PRIVATE -w)

add_library(rcll_gateway STATIC frame.cpp protocol.cpp translate.cpp config.cpp sockets.cpp tcp_server.cpp udp_peers.cpp writer.cpp
            gateway_node.cpp outbound.cpp inbound.cpp client.cpp)
target_link_libraries(rcll_gateway PUBLIC rcll::bus rcll::domain rcll::lcmtypes rcll_gateway_msgs OpenSSL::Crypto
                      nlohmann_json::nlohmann_json Threads::Threads)
add_library(rcll::gateway ALIAS rcll_gateway)
add_executable(rcll-gateway main.cpp)
target_link_libraries(rcll-gateway PRIVATE rcll::gateway)
