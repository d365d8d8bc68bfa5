# rcll-protogen: the llsf_msgs .proto files from gateway/msgs/llsf_msgs.yaml (protogen.h), run by
# the build before protoc. A host tool with its small library (tested in tests/gateway).
add_library(rcll_protogen STATIC protogen.cpp)
target_link_libraries(rcll_protogen PUBLIC rcll::domain)
add_library(rcll::protogen ALIAS rcll_protogen)
add_executable(rcll-protogen main.cpp)
target_link_libraries(rcll-protogen PRIVATE rcll::protogen)
