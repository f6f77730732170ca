# The Python module `orbifold` (pybind11): the compiled part orbifold._orbifold plus the pure-Python
# package python/orbifold/. Both land in <build>/python/orbifold, so `PYTHONPATH=build/python`
# imports it from the build tree; `cmake --install` puts the package in
# <prefix>/${ORB_PYTHON_INSTALL_DIR}. The tests (python/tests, pytest) run as the ctest test
# `python_tests`.
find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(ORB_PY_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/orbifold)
file(GLOB ORB_PY_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(orb_python MODULE ${ORB_PY_SRC})
target_link_libraries(orb_python PRIVATE orb_experiments)
# Argument conversion errors name the argument and its type.
target_compile_definitions(orb_python PRIVATE PYBIND11_DETAILED_ERROR_MESSAGES)
set_target_properties(orb_python PROPERTIES OUTPUT_NAME _orbifold LIBRARY_OUTPUT_DIRECTORY ${ORB_PY_PACKAGE_DIR})

# The pure-Python files, copied beside the compiled module at build time.
file(GLOB ORB_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/orbifold/*.py)
set(ORB_PY_COPIES)
foreach(f IN LISTS ORB_PY_FILES)
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${ORB_PY_PACKAGE_DIR}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${ORB_PY_PACKAGE_DIR}/${name}
    DEPENDS ${f} COMMENT "python/orbifold/${name}")
  list(APPEND ORB_PY_COPIES ${ORB_PY_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(orb_python_files ALL DEPENDS ${ORB_PY_COPIES})
add_dependencies(orb_python orb_python_files)

set(ORB_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
  CACHE STRING "Where `cmake --install` puts the Python package, relative to the prefix")
install(TARGETS orb_python LIBRARY DESTINATION ${ORB_PYTHON_INSTALL_DIR}/orbifold)
install(FILES ${ORB_PY_FILES} DESTINATION ${ORB_PYTHON_INSTALL_DIR}/orbifold)
# For scripts/test_install.sh: the interpreter the module was built for.
set(ORB_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "Python interpreter of the orbifold module")

if(ORB_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _orb_no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(_orb_no_pytest)
    message(WARNING "orbifold: pytest not found for ${Python3_EXECUTABLE}: the Python tests are not registered "
                    "(install python3-pytest)")
  else()
    add_test(NAME python_tests
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
      WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/python)
    set_tests_properties(python_tests PROPERTIES ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;ORB_CLI=${CMAKE_BINARY_DIR}/bin/orbifold")
  endif()
endif()
