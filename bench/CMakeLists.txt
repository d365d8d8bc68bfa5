# rcll::bench: run games (multi-process or in-process), reports, layouts; rcll-bench.
file(GLOB BENCH_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM BENCH_SRC ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(rcll_bench STATIC ${BENCH_SRC})
target_link_libraries(rcll_bench PUBLIC rcll::bus rcll::domain rcll::lcmtypes rcll::sim rcll::refbox rcll::agent
  rcll::render rcll::gateway OpenSSL::Crypto CLI11::CLI11 nlohmann_json::nlohmann_json)
add_library(rcll::bench ALIAS rcll_bench)
add_executable(rcll-bench main.cpp)
target_link_libraries(rcll-bench PRIVATE rcll::bench)
