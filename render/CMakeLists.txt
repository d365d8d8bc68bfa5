# rcll::render: off-screen pictures (OSMesa + libpng) of the field from world states.
file(GLOB RENDER_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM RENDER_SRC ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(rcll_render STATIC ${RENDER_SRC})
target_link_libraries(rcll_render PUBLIC rcll::domain rcll::bus rcll::lcmtypes PkgConfig::OSMESA PNG::PNG)
# Labels need FreeType and the DejaVu fonts; without FreeType the frames have no text.
if(TARGET Freetype::Freetype)
  target_link_libraries(rcll_render PRIVATE Freetype::Freetype)
  target_compile_definitions(rcll_render PRIVATE RCLL_RENDER_FREETYPE=1)
endif()
add_library(rcll::render ALIAS rcll_render)
