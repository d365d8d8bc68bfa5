# rcll::agent: the agent component library, and its thin executable rcll-agent.
file(GLOB_RECURSE AGENT_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM AGENT_SRC ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(rcll_agent STATIC ${AGENT_SRC})
target_link_libraries(rcll_agent PUBLIC rcll::bus rcll::domain rcll::lcmtypes PRIVATE nlohmann_json::nlohmann_json)
add_library(rcll::agent ALIAS rcll_agent)
add_executable(rcll-agent main.cpp)
target_link_libraries(rcll-agent PRIVATE rcll::agent)
target_compile_definitions(rcll_agent PUBLIC RCLL_AGENT_PDDL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/pddl")
