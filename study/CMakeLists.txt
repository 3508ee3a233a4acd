# The study layer: scenario -> model -> analyses -> results on disk. It sits above core/,
# integrators/ and modal/ and is what the command line (tools/spinflate), the tests and any other
# front end (Python, an MPI farm) drive; docs/architecture.md.
add_library(spinflate_study
  build_model.cpp
  vis_surface.cpp
  run_sweep.cpp
  transient_cross_check.cpp
  run_transient.cpp
  onset_estimates.cpp
  run_onset.cpp
  run_stability_map.cpp
  run_scenario.cpp
)
target_include_directories(spinflate_study PUBLIC ${SPINFLATE_INCLUDES})
target_compile_definitions(spinflate_study PUBLIC SPINFLATE_VERSION="${PROJECT_VERSION}")
target_link_libraries(spinflate_study PUBLIC spinflate_core spinflate_modal spinflate_sweep spinflate_multibody_dae spinflate_transient
                      spinflate_integrators spinflate_scenario spinflate_output PRIVATE spinflate_warnings)

# The MPI task farm over the points of a stability map (optional: Debian's OpenMPI).
if(SPINFLATE_HAVE_MPI)
  add_library(spinflate_study_mpi stability_map_mpi.cpp)
  target_link_libraries(spinflate_study_mpi PUBLIC spinflate_study MPI::MPI_CXX PRIVATE spinflate_warnings)
endif()
