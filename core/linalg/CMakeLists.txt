# spinflate_linalg: sparse direct solvers shared by statics, eigen and time integration.
add_library(spinflate_linalg klu_lu.cpp umfpack_lu.cpp sparse_lu.cpp supernodal_cholesky.cpp blas_info.cpp
            allocator_tuning.cpp)
target_include_directories(spinflate_linalg PUBLIC ${SPINFLATE_INCLUDES})
target_link_libraries(spinflate_linalg PUBLIC Eigen3::Eigen PRIVATE SuiteSparse::KLU SuiteSparse::UMFPACK
                      SuiteSparse::CHOLMOD ${CMAKE_DL_LIBS} spinflate_warnings)
