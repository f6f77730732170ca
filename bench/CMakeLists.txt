# Benchmarks: orbifold_bench (always) and the optional CGAL peer (only if CGAL is found).
add_executable(orbifold_bench bench_main.cpp)
target_link_libraries(orbifold_bench PRIVATE orb_experiments orb_process)
set_target_properties(orbifold_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# CGAL peer: CGAL::Surface_mesh_parameterization::Orbifold_Tutte_parameterizer_3 on the same mesh.
# CGAL 5.x is header-only (Debian: libcgal-dev); nothing is required when it is absent.
option(ORB_BUILD_CGAL_PEER "Build orbifold_cgal_peer if CGAL is found" ON)
if(ORB_BUILD_CGAL_PEER)
  find_package(CGAL QUIET)
  if(CGAL_FOUND)
    add_executable(orbifold_cgal_peer cgal_peer.cpp)
    target_link_libraries(orbifold_cgal_peer PRIVATE orb_core orb_process CGAL::CGAL Eigen3::Eigen nlohmann_json::nlohmann_json)
    # Orbifold_Tutte_parameterizer_3's default solver (Eigen SparseLU) needs CGAL_EIGEN3_ENABLED.
    target_compile_definitions(orbifold_cgal_peer PRIVATE CGAL_EIGEN3_ENABLED)
    set_target_properties(orbifold_cgal_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    message(STATUS "orbifold: CGAL ${CGAL_VERSION} found, building orbifold_cgal_peer")
  else()
    message(STATUS "orbifold: CGAL not found, orbifold_cgal_peer not built (optional)")
  endif()
endif()

# Negative-cotan-weight policy table (README "Negative cotan weights"): scripts/weight_policies.sh
add_executable(orbifold_weight_policies weight_policies.cpp)
target_link_libraries(orbifold_weight_policies PRIVATE orb_embeddings orb_process nlohmann_json::nlohmann_json)
set_target_properties(orbifold_weight_policies PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Surface-map point location at 40K-164K vertices (README "Surface-to-surface maps")
add_executable(orbifold_map_bench map_bench.cpp)
target_link_libraries(orbifold_map_bench PRIVATE orb_analysis orb_process nlohmann_json::nlohmann_json)
set_target_properties(orbifold_map_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# 3D rasterizer speed (analysis/render3d.h): orbifold_render_bench, icospheres 20K-1.3M faces
add_executable(orbifold_render_bench render_bench.cpp)
target_link_libraries(orbifold_render_bench PRIVATE orb_analysis orb_process)
set_target_properties(orbifold_render_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# CETM against the orbifold-Tutte embedding (time, iterations, distortion): README "CETM"
add_executable(orbifold_bench_cetm cetm_bench.cpp)
target_link_libraries(orbifold_bench_cetm PRIVATE orb_analysis orb_process nlohmann_json::nlohmann_json)
set_target_properties(orbifold_bench_cetm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Output writer throughput (MB/s, against a raw write of the same size) and read-back exactness
add_executable(orbifold_io_bench io_bench.cpp)
target_link_libraries(orbifold_io_bench PRIVATE orb_analysis orb_process)
set_target_properties(orbifold_io_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# --cones auto (suggest_marks) against the full-tree farthest-point sampling it replaced
add_executable(orbifold_marks_bench marks_bench.cpp)
target_link_libraries(orbifold_marks_bench PRIVATE orb_embeddings orb_process)
set_target_properties(orbifold_marks_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# CHOLMOD against AMG-CG on real meshes and icospheres (the `auto` rule, bench/README.md)
add_executable(orbifold_solver_bench solver_bench.cpp)
target_link_libraries(orbifold_solver_bench PRIVATE orb_embeddings orb_process)
set_target_properties(orbifold_solver_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The whole `orbifold embed` process against the CGAL peer's process (bench/README.md "End to end")
add_executable(orbifold_e2e_bench e2e_bench.cpp)
target_link_libraries(orbifold_e2e_bench PRIVATE orb_experiments orb_process nlohmann_json::nlohmann_json)
set_target_properties(orbifold_e2e_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Plane pictures (tile.png, tiling.png): Cairo path fills against the class raster + stamps
add_executable(orbifold_picture_bench picture_bench.cpp)
target_link_libraries(orbifold_picture_bench PRIVATE orb_analysis orb_process)
set_target_properties(orbifold_picture_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
