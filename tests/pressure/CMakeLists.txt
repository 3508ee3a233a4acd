spinflate_test(test_pressure SOURCES test_pressure.cpp LIBS spinflate_core)
