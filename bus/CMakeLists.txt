# rcll::bus: the lockstep bus over LCM (udpm:// and memq://), node runner, master, faults.
file(GLOB BUS_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rcll_bus STATIC ${BUS_SRC})
target_link_libraries(rcll_bus PUBLIC rcll::domain rcll::lcmtypes lcm::lcm Threads::Threads CLI11::CLI11)
add_library(rcll::bus ALIAS rcll_bus)
