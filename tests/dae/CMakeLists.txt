spinflate_test(test_ida_integrator SOURCES test_ida_integrator.cpp LIBS spinflate_dae)
spinflate_test(test_multibody_dae SOURCES test_multibody_dae.cpp LIBS spinflate_multibody_dae spinflate_app)
spinflate_test(test_inflation_transient SOURCES test_inflation_transient.cpp LIBS spinflate_multibody_dae spinflate_app
               LABELS "validation")
