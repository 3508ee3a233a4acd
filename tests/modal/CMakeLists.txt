spinflate_test(test_modal SOURCES test_free_tube.cpp LIBS spinflate_modal)
spinflate_test(test_seed_table2 SOURCES test_seed_table2.cpp LIBS spinflate_modal LABELS "validation")
