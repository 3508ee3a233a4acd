cmake_minimum_required(VERSION 3.22)
project(spinflate VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPINFLATE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SPINFLATE_BUILD_BENCH "Build the Google Benchmark suite (tests/bench)" ON)
option(SPINFLATE_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(SPINFLATE_OPENMP "Evaluate shell elements in parallel with OpenMP" ON)
option(SPINFLATE_NATIVE "Optimize for the building machine (-march=native): AVX2/FMA for the element kernels" ON)
option(SPINFLATE_PYTHON "Build the Python module (python/, pybind11) when pybind11 is found" ON)
# The libraries go into the Python module (a shared object) and may be installed for others to
# link: position-independent code throughout.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
# The libraries' include directory: the source tree here, include/spinflate once installed.
set(SPINFLATE_INCLUDES "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>" "$<INSTALL_INTERFACE:include/spinflate>"
    "$<INSTALL_INTERFACE:include>")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Spectra REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(SuiteSparseKLU REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS idas sunlinsolklu sunmatrixsparse nvecserial)
if(SPINFLATE_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()
# MPI task farm for sweeps (spinflate-mpi): built when OpenMPI is found, unless switched off.
option(SPINFLATE_MPI "Build the MPI task farm for sweeps (spinflate-mpi) when MPI is found" ON)
set(SPINFLATE_HAVE_MPI OFF)
if(SPINFLATE_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(SPINFLATE_HAVE_MPI ON)
  else()
    message(STATUS "spinflate: MPI not found; spinflate-mpi is not built")
  endif()
endif()

# Warnings for our own targets only.
add_library(spinflate_warnings INTERFACE)
target_compile_options(spinflate_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                       -Wno-deprecated-copy
                       # GCC 12 reports false "may be used uninitialized" inside its own AVX-512 intrinsics
                       # when Eigen is compiled with -march=native; likewise "array subscript is partly
                       # outside array bounds" for fixed-size 3-vectors inside _mm512 loads.
                       -Wno-maybe-uninitialized -Wno-array-bounds)
if(SPINFLATE_NATIVE)
  add_compile_options(-march=native)
endif()
option(SPINFLATE_FUZZ "Build only the scenario-loader fuzz target (clang, libFuzzer + ASan + UBSan; preset fuzz)" OFF)
if(SPINFLATE_FUZZ)
  # Coverage-instrument and sanitize everything built here; the fuzz target adds libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SPINFLATE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(core)
add_subdirectory(integrators)
add_subdirectory(modal)
add_subdirectory(study)
add_subdirectory(tools)
set(SPINFLATE_HAVE_PYTHON OFF)
if(SPINFLATE_PYTHON)
  add_subdirectory(python)
endif()

include(cmake/SpinflateInstall.cmake)

if(SPINFLATE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SPINFLATE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
