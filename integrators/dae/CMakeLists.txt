# spinflate_dae: DAE time integration with SUNDIALS IDAS and the KLU sparse direct solver
# (THEORY §4): the DaeSystem interface, IdaIntegrator and the Jacobian check.
add_library(spinflate_dae ida_integrator.cpp)
target_include_directories(spinflate_dae PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spinflate_dae
  PUBLIC Eigen3::Eigen SUNDIALS::idas SUNDIALS::sunlinsolklu SUNDIALS::sunmatrixsparse SUNDIALS::nvecserial
  PRIVATE spinflate_warnings)
