# What the Python module (python/) needs: a Python 3 interpreter that has numpy, its development
# headers and pybind11 (Debian: python3-dev python3-numpy pybind11-dev). Sets ORB_PYTHON_DEFAULT to
# ON when all are found. The interpreter is the first `python3` on PATH that can import numpy (a
# venv or pyenv python without numpy earlier on PATH does not win); -DPython3_EXECUTABLE=... chooses
# another. Off by default in sanitizer and fuzzing builds (a module built with ASan cannot be
# loaded by a plain interpreter).
set(ORB_PYTHON_DEFAULT OFF)
if(ORB_SANITIZE OR ORB_FUZZ)
  return()
endif()
if(NOT Python3_EXECUTABLE)
  string(REPLACE ":" ";" _orb_path "$ENV{PATH}")
  foreach(_orb_dir IN LISTS _orb_path)
    if(EXISTS "${_orb_dir}/python3" AND NOT IS_DIRECTORY "${_orb_dir}/python3")
      execute_process(COMMAND "${_orb_dir}/python3" -c "import numpy" RESULT_VARIABLE _orb_rc OUTPUT_QUIET ERROR_QUIET)
      if(_orb_rc EQUAL 0)
        set(Python3_EXECUTABLE "${_orb_dir}/python3" CACHE FILEPATH "Python interpreter of the orbifold module")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 3.7 QUIET COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(ORB_PYTHON_DEFAULT ON)
else()
  message(STATUS "orbifold: Python module off by default (needs python3-dev, python3-numpy, pybind11-dev)")
endif()
