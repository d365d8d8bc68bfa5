# rcll::gateway: the 2019 refbox protocol (protobuf_comm over TCP/UDP) as a bus node, and its thin
# executable rcll-gateway. Messages: the .proto files rcll-protogen writes from the table
# msgs/llsf_msgs.yaml (the upstream wire contract), compiled by protoc.
find_package(Protobuf REQUIRED)
add_subdirectory(protogen)
# The files of msgs/llsf_msgs.yaml (rcll-protogen fails if the two lists differ).
set(GATEWAY_MSG_FILES AttentionMessage BeaconSignal GameInfo GameState MachineCommands MachineDescription MachineInfo
    MachineInstructions MachineReport OrderInfo Pose2D ProductColor RingInfo RobotCommands RobotInfo SimTimeSync Team
    Time VersionInfo WorkpieceInfo Zone)
set(GATEWAY_PROTO_DIR ${CMAKE_CURRENT_BINARY_DIR}/msgs)
file(MAKE_DIRECTORY ${GATEWAY_PROTO_DIR})
set(GATEWAY_PROTOS "")
foreach(n ${GATEWAY_MSG_FILES})
  list(APPEND GATEWAY_PROTOS ${GATEWAY_PROTO_DIR}/${n}.proto)
endforeach()
add_custom_command(OUTPUT ${GATEWAY_PROTOS}
  COMMAND rcll-protogen gateway/msgs/llsf_msgs.yaml ${GATEWAY_PROTO_DIR} ${GATEWAY_MSG_FILES}
  DEPENDS rcll-protogen ${CMAKE_CURRENT_SOURCE_DIR}/msgs/llsf_msgs.yaml
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "llsf_msgs .proto files from gateway/msgs/llsf_msgs.yaml" VERBATIM)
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
