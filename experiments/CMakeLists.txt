# experiments: JSON experiment format, runner, and the `orbifold` command-line tool.
file(GLOB_RECURSE ORB_EXP_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)  # src/kinds/ too
add_library(orb_experiments STATIC ${ORB_EXP_SRC})
target_include_directories(orb_experiments PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(orb_experiments PRIVATE ORB_GIT_REV="${ORB_GIT_REV}" ORB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ORB_VERSION="${PROJECT_VERSION}")
target_link_libraries(orb_experiments PUBLIC orb_analysis)

# The command-line tool: main.cpp maps errors to exit codes; one file per verb in app/verbs/.
file(GLOB ORB_VERB_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/verbs/*.cpp)
add_executable(orbifold_cli app/main.cpp ${ORB_VERB_SRC})
target_link_libraries(orbifold_cli PRIVATE orb_experiments orb_process)
set_target_properties(orbifold_cli PROPERTIES OUTPUT_NAME orbifold-cli RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# `orbifold`, what users run: a small launcher that starts orbifold-cli (same folder) in the tuned
# allocator environment with a single exec (app/launcher.cpp). Building it builds the program too.
add_executable(orbifold app/launcher.cpp)
target_link_libraries(orbifold PRIVATE orb_process)
set_target_properties(orbifold PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_dependencies(orbifold orbifold_cli)
