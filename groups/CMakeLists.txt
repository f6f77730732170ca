# groups: the wallpaper-group table (data), its verification and JSON form. Depends on core.
file(GLOB ORB_GROUPS_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(orb_groups STATIC ${ORB_GROUPS_SRC})
target_include_directories(orb_groups PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(orb_groups PUBLIC orb_core nlohmann_json::nlohmann_json)
