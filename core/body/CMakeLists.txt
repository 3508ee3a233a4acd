# spinflate_body: rigid bodies in natural coordinates (docs/theory/ncf_bodies_and_constraints.md) and satellite mass properties.
add_library(spinflate_body
  ncf_body.cpp
  rigid_shapes.cpp
)
target_include_directories(spinflate_body PUBLIC ${SPINFLATE_INCLUDES})
target_link_libraries(spinflate_body PUBLIC Eigen3::Eigen PRIVATE spinflate_warnings)
