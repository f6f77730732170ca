# analysis: distortion measures and statistics, point location modulo the group, pictures, CETM.
file(GLOB ORB_AN_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(orb_analysis STATIC ${ORB_AN_SRC})
target_include_directories(orb_analysis PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(orb_analysis PUBLIC orb_embeddings PkgConfig::CAIRO)
# zlib: the plane pictures' PNG encoder (src/png_encode.cpp)
find_package(ZLIB REQUIRED)
target_link_libraries(orb_analysis PRIVATE ZLIB::ZLIB)
# Ceres: the alternative CETM minimizer (cetm_ceres.cpp), private to the library.
find_package(Ceres REQUIRED)
target_link_libraries(orb_analysis PRIVATE Ceres::ceres)
