# Scenario loading and result files: everything at the edges of the program.
spinflate_test(test_scenario SOURCES test_scenario.cpp test_scenario_bodies.cpp test_scenario_rigid_scenes.cpp LIBS spinflate_scenario)
spinflate_test(test_output SOURCES test_output.cpp LIBS spinflate_output HDF5::HDF5)
spinflate_test(test_scenario_sweep SOURCES test_scenario_sweep.cpp LIBS spinflate_scenario)
spinflate_test(test_sweep_output SOURCES test_sweep_output.cpp LIBS spinflate_output HDF5::HDF5)
spinflate_test(test_transient_output SOURCES test_transient_output.cpp LIBS spinflate_output HDF5::HDF5)
