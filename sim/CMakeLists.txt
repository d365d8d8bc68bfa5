# rcll::sim: the sim component library, and its thin executable rcll-sim.
file(GLOB_RECURSE SIM_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SIM_SRC ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(rcll_sim STATIC ${SIM_SRC})
target_link_libraries(rcll_sim PUBLIC rcll::bus rcll::domain rcll::lcmtypes box2d::box2d PRIVATE nlohmann_json::nlohmann_json)
add_library(rcll::sim ALIAS rcll_sim)
add_executable(rcll-sim main.cpp)
target_link_libraries(rcll-sim PRIVATE rcll::sim)
