# spinflate_tracking: mode tracking across a parameter sweep (docs/theory/tracking_and_critical_points.md): MAC, optimal
# assignment, one tracking step, z-parity and crossing / veering / switch classification.
# Linear algebra only, so it is tested without a model.
add_library(spinflate_tracking mac.cpp assignment.cpp mode_tracker.cpp parity.cpp curve_events.cpp)
target_include_directories(spinflate_tracking PUBLIC ${SPINFLATE_INCLUDES})
target_link_libraries(spinflate_tracking PUBLIC Eigen3::Eigen PRIVATE spinflate_warnings)
