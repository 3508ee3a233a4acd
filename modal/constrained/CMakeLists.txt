# spinflate_constrained_eigen: eigenvalues of the linearised constrained, gyroscopic system
# (augmented Lagrange form with scaled multipliers; docs/theory/rotating_frame_and_linearization.md §4.2). Kept apart from spinflate_modal
# so it depends on linear algebra only.
add_library(spinflate_constrained_eigen
  constrained_eigen.cpp
  mode_normalization.cpp
)
target_include_directories(spinflate_constrained_eigen PUBLIC ${SPINFLATE_INCLUDES})
target_link_libraries(spinflate_constrained_eigen
  PUBLIC Eigen3::Eigen Spectra::Spectra
  PRIVATE spinflate_linalg spinflate_warnings)
