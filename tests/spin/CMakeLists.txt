# Closed-form and published-result checks of the spinning, inflated structure (docs/theory/ncf_bodies_and_constraints.md, docs/theory/rotating_frame_and_linearization.md, docs/theory/follower_pressure_and_caps.md, docs/theory/wrinkling_criteria.md).
# Unit tests (fast, every build):
spinflate_test(test_spin_rigid_body SOURCES test_spinning_rigid_body.cpp LIBS spinflate_modal)
spinflate_test(test_spin_references SOURCES test_spin_references.cpp LIBS Eigen3::Eigen)
spinflate_test(test_spin_tube SOURCES test_spin_tube.cpp LIBS spinflate_sweep spinflate_study)
# Sweeps with located critical points (several seconds each):
spinflate_test(test_spin_critical SOURCES test_spin_critical.cpp LIBS spinflate_sweep spinflate_study LABELS "validation")
spinflate_test(test_spin_extremes SOURCES test_extremes.cpp LIBS spinflate_sweep spinflate_study LABELS "validation")
