spinflate_test(test_modal SOURCES test_free_tube.cpp test_coupled.cpp LIBS spinflate_modal spinflate_study)
spinflate_test(test_seed_table2 SOURCES test_seed_table2.cpp LIBS spinflate_modal LABELS "validation")
spinflate_test(test_seed_table3 SOURCES test_seed_table3.cpp LIBS spinflate_study LABELS "validation")
spinflate_test(test_mode_normalization SOURCES test_mode_normalization.cpp LIBS spinflate_constrained_eigen)
