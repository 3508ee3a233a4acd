# spinflate_scenario: YAML scenario files -> validated ScenarioSpec (docs/scenario_reference.md).
add_library(spinflate_scenario
  scenario_error.cpp
  yaml_reader.cpp
  overrides.cpp
  body_reader.cpp
  scenario_loader.cpp
)
target_include_directories(spinflate_scenario PUBLIC ${SPINFLATE_INCLUDES})
target_link_libraries(spinflate_scenario PUBLIC Eigen3::Eigen yaml-cpp PRIVATE spinflate_warnings)
