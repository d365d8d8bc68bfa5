# Generate one C++ header per LCM struct into build/lcmtypes/rcll/, its string decoding hardened
# (harden.cmake).
file(GLOB LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(LCM_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR})
set(LCM_HEADERS)
foreach(f ${LCM_FILES})
  get_filename_component(n ${f} NAME_WE)
  list(APPEND LCM_HEADERS ${LCM_GEN_DIR}/rcll/${n}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${LCM_HEADERS}
  COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${LCM_GEN_DIR} ${LCM_FILES}
  COMMAND ${CMAKE_COMMAND} -DDIR=${LCM_GEN_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/harden.cmake
  DEPENDS ${LCM_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/harden.cmake
  COMMENT "lcm-gen: generating C++ message types"
  VERBATIM)
add_custom_target(rcll_lcmtypes_gen DEPENDS ${LCM_HEADERS})
add_library(rcll_lcmtypes INTERFACE)
add_dependencies(rcll_lcmtypes rcll_lcmtypes_gen)
target_include_directories(rcll_lcmtypes SYSTEM INTERFACE ${LCM_GEN_DIR})
target_link_libraries(rcll_lcmtypes INTERFACE lcm::lcm)
add_library(rcll::lcmtypes ALIAS rcll_lcmtypes)
