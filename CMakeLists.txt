cmake_minimum_required(VERSION 3.20)
project(orbifold VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code: the static libraries can be linked into shared libraries and modules.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# ccache, when installed, makes rebuilds in several checkouts cheap; the build never needs it.
find_program(ORB_CCACHE ccache)
if(ORB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${ORB_CCACHE})
endif()

option(ORB_BUILD_TESTS "Build the unit tests" ON)
option(ORB_BUILD_BENCH "Build the benchmark executables" ON)
option(ORB_BUILD_EXAMPLES "Build the C++ API examples (examples/)" ON)
option(ORB_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(ORB_FUZZ "Build libFuzzer targets (needs clang)" OFF)
include(cmake/python.cmake)
option(ORB_PYTHON "Build the Python module orbifold (python/; default: on when pybind11 is found)" ${ORB_PYTHON_DEFAULT})

if(ORB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# SuiteSparse (CHOLMOD, UMFPACK) as shipped by Debian 12: no CMake config, plain libraries.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIB cholmod REQUIRED)
find_library(UMFPACK_LIB umfpack REQUIRED)
find_library(AMD_LIB amd REQUIRED)
find_library(COLAMD_LIB colamd REQUIRED)
find_library(CAMD_LIB camd REQUIRED)
find_library(CCOLAMD_LIB ccolamd REQUIRED)
find_library(SSCONFIG_LIB suitesparseconfig REQUIRED)
add_library(suitesparse INTERFACE)
target_include_directories(suitesparse INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(suitesparse INTERFACE ${CHOLMOD_LIB} ${UMFPACK_LIB} ${AMD_LIB} ${COLAMD_LIB}
  ${CAMD_LIB} ${CCOLAMD_LIB} ${SSCONFIG_LIB})

find_package(Threads REQUIRED)
# OpenMP: the multigrid kernels (amg.cpp) split rows between threads. Optional (g++ has it; clang
# needs libomp-dev): without it the same kernels run on one thread, with the same results.
find_package(OpenMP)
if(NOT OpenMP_CXX_FOUND)
  message(STATUS "orbifold: OpenMP not found, the multigrid kernels run single-threaded")
endif()

# Git revision, recorded in every experiment output folder (of this project's checkout, also when
# orbifold is a subfolder of another project: PROJECT_SOURCE_DIR, not CMAKE_SOURCE_DIR).
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
  OUTPUT_VARIABLE ORB_GIT_REV OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ORB_GIT_REV)
  set(ORB_GIT_REV "unknown")
endif()

add_subdirectory(core)
add_subdirectory(groups)
add_subdirectory(embeddings)
add_subdirectory(analysis)
add_subdirectory(apps)
add_subdirectory(experiments)

# orbifold::orbifold: every layer (what an external project links); the layers one by one are
# orbifold::orb_core ... orbifold::orb_experiments.
add_library(orb_all INTERFACE)
target_link_libraries(orb_all INTERFACE orb_experiments)
set_target_properties(orb_all PROPERTIES EXPORT_NAME orbifold)
add_library(orbifold::orbifold ALIAS orb_all)
include(cmake/install.cmake)

if(ORB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ORB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(ORB_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(ORB_FUZZ)
  add_subdirectory(fuzz)
endif()
if(ORB_PYTHON)
  add_subdirectory(python)
endif()
