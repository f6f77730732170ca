# embeddings: cut graph for a group, tile matching, the solver parts (frames, glued assembly,
# measurement, shape fix), the orbifold-Tutte and fixed-boundary Tutte methods.
file(GLOB ORB_EMB_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(orb_embeddings STATIC ${ORB_EMB_SRC})
target_include_directories(orb_embeddings PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(orb_embeddings PUBLIC orb_groups)
