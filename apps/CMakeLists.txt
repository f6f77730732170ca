# Support for the executables only (orbifold, orbifold_bench, the CGAL peer): process-level
# settings that a library must not impose on the programs that link it. Not installed.
add_library(orb_process STATIC process/src/process_tuning.cpp)
target_include_directories(orb_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/process/include)
