# spinflate_linalg: sparse direct solvers shared by statics, eigen and (later) time integration.
add_library(spinflate_linalg klu_lu.cpp)
target_include_directories(spinflate_linalg PUBLIC ${SPINFLATE_INCLUDES})
target_link_libraries(spinflate_linalg PUBLIC Eigen3::Eigen PRIVATE SuiteSparse::KLU spinflate_warnings)
