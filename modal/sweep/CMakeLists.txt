# spinflate_sweep: operating points (equilibrium + linearization + eigen) and Campbell sweeps with
# mode tracking and critical points.
add_library(spinflate_sweep operating_point.cpp sweep.cpp critical_points.cpp sweep_serialize.cpp)
target_include_directories(spinflate_sweep PUBLIC ${SPINFLATE_INCLUDES})
target_link_libraries(spinflate_sweep PUBLIC spinflate_modal spinflate_integrators spinflate_tracking
                      PRIVATE spinflate_warnings)
if(SPINFLATE_OPENMP)
  target_link_libraries(spinflate_sweep PRIVATE OpenMP::OpenMP_CXX)
endif()

# The MPI task farm over sweep lines (optional: Debian's OpenMPI).
if(SPINFLATE_HAVE_MPI)
  add_library(spinflate_sweep_mpi sweep_mpi.cpp)
  target_link_libraries(spinflate_sweep_mpi PUBLIC spinflate_sweep MPI::MPI_CXX PRIVATE spinflate_warnings)
endif()
