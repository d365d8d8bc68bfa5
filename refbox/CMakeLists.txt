# rcll::refbox: the refbox component library, and its thin executable rcll-refbox.
file(GLOB_RECURSE REFBOX_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM REFBOX_SRC ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(rcll_refbox STATIC ${REFBOX_SRC})
target_link_libraries(rcll_refbox PUBLIC rcll::bus rcll::domain rcll::lcmtypes)
add_library(rcll::refbox ALIAS rcll_refbox)
add_executable(rcll-refbox main.cpp)
target_link_libraries(rcll-refbox PRIVATE rcll::refbox)
