# The Python module against the command line (tests/python/test_module.py, pytest), where the
# module is built and Debian's Python has pytest, h5py and numpy.
if(NOT SPINFLATE_HAVE_PYTHON)
  return()
endif()
execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, h5py, numpy" RESULT_VARIABLE py_test_rc
                OUTPUT_QUIET ERROR_QUIET)
if(NOT py_test_rc EQUAL 0)
  message(STATUS "Python module test: ${Python_EXECUTABLE} lacks pytest/h5py/numpy, skipped")
  return()
endif()
add_test(NAME python_module
         COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_module PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SPINFLATE_SOURCE_DIR=${PROJECT_SOURCE_DIR};SPINFLATE_BINARY=$<TARGET_FILE:spinflate>")
