# spinflate_integrators: statics (relative equilibrium in the rotating frame); time integration
# (IDAS index-3 / index-2 GGL) arrives with issue #5.
add_library(spinflate_integrators static_equilibrium.cpp)
target_include_directories(spinflate_integrators PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spinflate_integrators PUBLIC spinflate_core PRIVATE spinflate_linalg spinflate_warnings)
add_subdirectory(dae)
