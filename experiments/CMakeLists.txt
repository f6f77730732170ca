# experiments: JSON experiment format, runner, and the `orbifold` command-line tool.
file(GLOB_RECURSE ORB_EXP_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)  # src/kinds/ too
add_library(orb_experiments STATIC ${ORB_EXP_SRC})
target_include_directories(orb_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(orb_experiments PRIVATE ORB_GIT_REV="${ORB_GIT_REV}" ORB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(orb_experiments PUBLIC orb_analysis)

add_executable(orbifold app/main.cpp)
target_link_libraries(orbifold PRIVATE orb_experiments)
set_target_properties(orbifold PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
