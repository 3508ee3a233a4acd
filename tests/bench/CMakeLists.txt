find_package(benchmark REQUIRED)
# The spin-up's Newton matrices, shared by the linear-solver benchmarks.
add_library(spinflate_bench_matrices STATIC newton_matrix.cpp)
target_link_libraries(spinflate_bench_matrices PUBLIC spinflate_multibody_dae spinflate_study PRIVATE spinflate_warnings)
target_include_directories(spinflate_bench_matrices PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(spinflate_bench_matrices PRIVATE SPINFLATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_spinflate bench_shell.cpp bench_constrained.cpp bench_spin.cpp bench_dae.cpp bench_linear_solvers.cpp bench_pencil_cholesky.cpp)
target_link_libraries(bench_spinflate PRIVATE spinflate_modal spinflate_sweep spinflate_multibody_dae spinflate_study benchmark::benchmark spinflate_warnings)
target_include_directories(bench_spinflate PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_spinflate PRIVATE SPINFLATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The solver comparison (bench_linear_solvers.cpp) calls KLU and UMFPACK directly.
find_library(SPINFLATE_UMFPACK_LIBRARY umfpack REQUIRED)
find_library(SPINFLATE_CHOLMOD_LIBRARY cholmod REQUIRED)
target_link_libraries(bench_spinflate PRIVATE spinflate_bench_matrices SuiteSparse::KLU ${SPINFLATE_UMFPACK_LIBRARY} ${SPINFLATE_CHOLMOD_LIBRARY})

# SuperLU (supernodal) and MUMPS (multifrontal) on the same matrices: a separate executable,
# because Debian's MUMPS is its MPI build. Built where both libraries and MPI are found
# (tools/install-deps.sh installs them).
find_path(SPINFLATE_SUPERLU_INCLUDE slu_ddefs.h PATH_SUFFIXES superlu)
find_library(SPINFLATE_SUPERLU_LIBRARY superlu)
find_path(SPINFLATE_MUMPS_INCLUDE dmumps_c.h)
find_library(SPINFLATE_DMUMPS_LIBRARY dmumps)
find_library(SPINFLATE_MUMPS_COMMON_LIBRARY mumps_common)
find_package(MPI COMPONENTS C QUIET)
if(SPINFLATE_SUPERLU_INCLUDE AND SPINFLATE_SUPERLU_LIBRARY AND SPINFLATE_MUMPS_INCLUDE AND SPINFLATE_DMUMPS_LIBRARY
   AND SPINFLATE_MUMPS_COMMON_LIBRARY AND MPI_C_FOUND)
  add_executable(bench_sparse_direct bench_sparse_direct.cpp)
  target_include_directories(bench_sparse_direct PRIVATE ${SPINFLATE_SUPERLU_INCLUDE} ${SPINFLATE_MUMPS_INCLUDE})
  # The C interface only (OpenMPI's mpi.h otherwise pulls in its C++ bindings).
  target_compile_definitions(bench_sparse_direct PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  target_link_libraries(bench_sparse_direct PRIVATE spinflate_bench_matrices benchmark::benchmark MPI::MPI_C
                        ${SPINFLATE_SUPERLU_LIBRARY} ${SPINFLATE_DMUMPS_LIBRARY} ${SPINFLATE_MUMPS_COMMON_LIBRARY}
                        spinflate_warnings)
else()
  message(STATUS "spinflate: SuperLU, MUMPS or MPI not found; bench_sparse_direct is not built")
endif()
