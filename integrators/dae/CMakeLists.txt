# spinflate_dae: DAE time integration with SUNDIALS IDAS and the KLU sparse direct solver
# (docs/theory/dae_formulations.md): the DaeSystem interface, IdaIntegrator and the Jacobian check.
add_library(spinflate_dae ida_integrator.cpp co_rotating_frame.cpp reduced_newton_solver.cpp)
target_include_directories(spinflate_dae PUBLIC ${SPINFLATE_INCLUDES})
target_link_libraries(spinflate_dae
  PUBLIC Eigen3::Eigen SUNDIALS::idas SUNDIALS::sunlinsolklu SUNDIALS::sunmatrixsparse SUNDIALS::nvecserial
  PRIVATE spinflate_linalg spinflate_warnings)

# spinflate_multibody_dae: the structure (SystemModel) as a DAE for IdaIntegrator: index 3 / GGL
# index 2, pressure, thrusters, damping, consistent initial values.
add_library(spinflate_multibody_dae multibody_dae.cpp)
target_include_directories(spinflate_multibody_dae PUBLIC ${SPINFLATE_INCLUDES})
target_link_libraries(spinflate_multibody_dae PUBLIC spinflate_dae spinflate_core PRIVATE spinflate_linalg spinflate_warnings)
