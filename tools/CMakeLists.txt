# The `spinflate` command line: argument parsing, printing and exit codes over the study layer (study/).
add_executable(spinflate spinflate/main.cpp)
target_link_libraries(spinflate PRIVATE spinflate_study spinflate_linalg CLI11::CLI11 spinflate_warnings)

if(SPINFLATE_HAVE_MPI)
  add_executable(spinflate-mpi spinflate/main_mpi.cpp)
  target_link_libraries(spinflate-mpi PRIVATE spinflate_study spinflate_linalg spinflate_sweep_mpi spinflate_study_mpi CLI11::CLI11 spinflate_warnings)
endif()
