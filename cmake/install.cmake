# `cmake --install build --prefix P` puts the headers in P/include, the libraries in P/lib and a
# package config in P/lib/cmake/orbifold, so that an external project can write
#   find_package(orbifold REQUIRED)
#   target_link_libraries(app PRIVATE orbifold::orbifold)
# (scripts/test_install.sh does exactly that). The version is project(VERSION) of CMakeLists.txt.
include(CMakePackageConfigHelpers)

set(ORB_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/orbifold)
install(TARGETS orb_core orb_groups orb_embeddings orb_analysis orb_experiments orb_all suitesparse
  EXPORT orbifoldTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(layer core groups embeddings analysis experiments)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${layer}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(TARGETS orbifold orbifold_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})  # the launcher and its program
install(EXPORT orbifoldTargets NAMESPACE orbifold:: DESTINATION ${ORB_INSTALL_CMAKEDIR})

set(ORB_WITH_OPENMP ${OpenMP_CXX_FOUND})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/orbifoldConfig.cmake.in
  ${PROJECT_BINARY_DIR}/orbifoldConfig.cmake INSTALL_DESTINATION ${ORB_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/orbifoldConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/orbifoldConfig.cmake ${PROJECT_BINARY_DIR}/orbifoldConfigVersion.cmake
  DESTINATION ${ORB_INSTALL_CMAKEDIR})
