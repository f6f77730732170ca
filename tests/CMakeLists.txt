find_package(GTest REQUIRED)
include(GoogleTest)
# One executable per layer; test_support.h has the invariant kit and generated fixtures.
set(ORB_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Folder with shared/meshes (optional)")
foreach(layer core groups embeddings analysis experiments)
  file(GLOB T_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(T_SRC)
    add_executable(test_${layer} ${T_SRC})
    target_include_directories(test_${layer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    # Each layer's tests link only that layer (and what it depends on).
    target_link_libraries(test_${layer} PRIVATE orb_${layer} GTest::gtest_main)
    target_compile_definitions(test_${layer} PRIVATE ORB_SHARED_DIR="${ORB_SHARED_DIR}"
      ORB_SOURCE_DIR="${CMAKE_SOURCE_DIR}" ORB_CLI="$<TARGET_FILE:orbifold>")
    if(layer STREQUAL "core" AND OpenMP_CXX_FOUND)
      target_link_libraries(test_core PRIVATE OpenMP::OpenMP_CXX)  # test_amg.cpp: thread counts
    endif()
    if(layer STREQUAL "experiments")
      add_dependencies(test_${layer} orbifold)  # CLI tests run the binary
      target_link_libraries(test_${layer} PRIVATE orb_process)  # test_process_tuning.cpp
    endif()
    gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()
# The git revision is orbifold's own when orbifold is a subfolder of another project (issue 10.9).
add_test(NAME GitRevisionInOuterProject
  COMMAND ${CMAKE_COMMAND} -DORB_DIR=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/outer_project
          -P ${CMAKE_CURRENT_SOURCE_DIR}/experiments/git_revision_in_outer_project.cmake)
