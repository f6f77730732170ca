# ctest script: configure a throw-away outer project (its own, empty git repository) that adds
# orbifold with add_subdirectory, and check that orbifold records its own git revision, not
# "unknown" or the outer project's. Args: -DORB_DIR=<orbifold source> -DWORK=<scratch folder>.
execute_process(COMMAND git -C ${ORB_DIR} rev-parse --short=12 HEAD OUTPUT_VARIABLE want
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_rc)
if(NOT git_rc EQUAL 0)
  message(STATUS "orbifold is not a git checkout here: nothing to check")
  return()
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/CMakeLists.txt [=[
cmake_minimum_required(VERSION 3.20)
project(outer LANGUAGES C CXX)
add_subdirectory(${ORB_DIR} orbifold)
get_directory_property(rev DIRECTORY ${ORB_DIR} DEFINITION ORB_GIT_REV)
message(STATUS "ORB_GIT_REV=${rev}")
]=])
execute_process(COMMAND git init -q WORKING_DIRECTORY ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK} -B ${WORK}/build -DORB_DIR=${ORB_DIR}
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
file(REMOVE_RECURSE ${WORK})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the outer project failed:\n${out}\n${err}")
endif()
string(REGEX MATCH "ORB_GIT_REV=([^\n]*)" _ "${out}")
if(NOT CMAKE_MATCH_1 STREQUAL want)
  message(FATAL_ERROR "orbifold inside another project records git revision '${CMAKE_MATCH_1}', expected '${want}'")
endif()
message(STATUS "git revision inside an outer project: ${CMAKE_MATCH_1}")
