# Closed-form and published-result checks of the spinning, inflated structure (THEORY §2–§3, §6).
# Unit tests (fast, every build):
spinflate_test(test_spin_rigid_body SOURCES test_spinning_rigid_body.cpp LIBS spinflate_modal)
