# core: mesh, I/O, report, weights, cutting primitives, sparse solves. Knows nothing of groups.
file(GLOB ORB_CORE_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(orb_core STATIC ${ORB_CORE_SRC})
target_include_directories(orb_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(orb_core PUBLIC Eigen3::Eigen suitesparse Threads::Threads)
# Spectra (header-only Lanczos): extreme eigenvalues of a solved system (system_spectrum.cpp).
find_package(spectra CONFIG REQUIRED)
target_link_libraries(orb_core PRIVATE $<BUILD_INTERFACE:Spectra::Spectra>)  # header-only: nothing to export
if(OpenMP_CXX_FOUND)
  target_link_libraries(orb_core PRIVATE OpenMP::OpenMP_CXX)
endif()
