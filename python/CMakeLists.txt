# The Python module (pybind11): build/<preset>/python/spinflate, importable with
# PYTHONPATH=build/<preset>/python. Debian's /usr/bin/python3 (with numpy) by default: the
# python3 first on PATH may be another interpreter. docs/python.md.
set(PYBIND11_FINDPYTHON ON)
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "spinflate: pybind11 not found; the Python module is not built")
  set(SPINFLATE_HAVE_PYTHON OFF PARENT_SCOPE)
  return()
endif()
set(SPINFLATE_HAVE_PYTHON ON PARENT_SCOPE)
set(py_dir ${CMAKE_CURRENT_BINARY_DIR}/spinflate)
# NO_EXTRAS: no link-time optimization (the libraries are already optimized; LTO of all of them
# would only lengthen the link).
pybind11_add_module(spinflate_python MODULE NO_EXTRAS spinflate/module.cpp)
set_target_properties(spinflate_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${py_dir})
target_link_libraries(spinflate_python PRIVATE spinflate_study spinflate_linalg spinflate_warnings)
configure_file(spinflate/__init__.py ${py_dir}/__init__.py COPYONLY)
