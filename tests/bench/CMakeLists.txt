find_package(benchmark REQUIRED)
add_executable(bench_spinflate bench_shell.cpp bench_constrained.cpp bench_spin.cpp bench_dae.cpp bench_linear_solvers.cpp)
target_link_libraries(bench_spinflate PRIVATE spinflate_modal spinflate_sweep spinflate_multibody_dae spinflate_study benchmark::benchmark spinflate_warnings)
target_include_directories(bench_spinflate PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_spinflate PRIVATE SPINFLATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The solver comparison (bench_linear_solvers.cpp) calls KLU and UMFPACK directly.
find_library(SPINFLATE_UMFPACK_LIBRARY umfpack REQUIRED)
find_library(SPINFLATE_CHOLMOD_LIBRARY cholmod REQUIRED)
target_link_libraries(bench_spinflate PRIVATE SuiteSparse::KLU ${SPINFLATE_UMFPACK_LIBRARY} ${SPINFLATE_CHOLMOD_LIBRARY})
