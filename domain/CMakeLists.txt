file(GLOB DOMAIN_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rcll_domain STATIC ${DOMAIN_SRC})
target_link_libraries(rcll_domain PUBLIC yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen)
add_library(rcll::domain ALIAS rcll_domain)
