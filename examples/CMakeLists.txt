# C++ API examples, built with the project (and against an install prefix by
# scripts/test_install.sh). Each runs as a test; the README quotes embed_mesh.cpp.
add_executable(embed_mesh embed_mesh.cpp)
target_link_libraries(embed_mesh PRIVATE orbifold::orbifold)
set_target_properties(embed_mesh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(ORB_BUILD_TESTS)
  add_test(NAME example_embed_mesh COMMAND embed_mesh)
  set_tests_properties(example_embed_mesh PROPERTIES PASS_REGULAR_EXPRESSION "442: ok, [0-9]+ UVs, 0 flipped faces")
  # The README's C++ API block is the example's block between the markers, verbatim.
  add_test(NAME example_readme_in_sync COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_quote.sh
    ${CMAKE_CURRENT_SOURCE_DIR}/embed_mesh.cpp ${PROJECT_SOURCE_DIR}/README.md)
endif()
