# The application layer: scenario -> model -> analyses -> files, and the `spinflate` command.
add_library(spinflate_app spinflate/run_scenario.cpp spinflate/run_sweep.cpp spinflate/run_transient.cpp spinflate/transient_observers.cpp spinflate/co_rotating_frame.cpp spinflate/transient_cross_check.cpp spinflate/build_model.cpp spinflate/vis_surface.cpp)
target_include_directories(spinflate_app PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(spinflate_app PUBLIC SPINFLATE_VERSION="${PROJECT_VERSION}")
target_link_libraries(spinflate_app PUBLIC spinflate_core spinflate_modal spinflate_sweep spinflate_multibody_dae spinflate_integrators spinflate_scenario spinflate_output
                      PRIVATE spinflate_warnings)

add_executable(spinflate spinflate/main.cpp)
target_link_libraries(spinflate PRIVATE spinflate_app CLI11::CLI11 spinflate_warnings)

if(SPINFLATE_HAVE_MPI)
  add_executable(spinflate-mpi spinflate/main_mpi.cpp)
  target_link_libraries(spinflate-mpi PRIVATE spinflate_app spinflate_sweep_mpi CLI11::CLI11 spinflate_warnings)
endif()
