# Onset studies (study/run_onset.hpp): estimators on closed-form responses (unit) and the positive
# cases of docs/validation.md "Onset studies" (validation, about a minute each).
spinflate_test(test_onset_estimates SOURCES test_onset_estimates.cpp LIBS spinflate_study)
spinflate_test(test_oscillation_growth SOURCES test_oscillation_growth.cpp LIBS spinflate_study)
spinflate_test(test_onset_cases SOURCES test_onset_cases.cpp LIBS spinflate_study LABELS "validation")
spinflate_test(test_map_points SOURCES test_map_points.cpp LIBS spinflate_study)
# The stability maps of scenarios/onset/spinning_tube_map.yaml (~105 s on 2 cores) and
# thickness_map.yaml (cut down, ~15 s).
spinflate_test(test_stability_map_case SOURCES test_stability_map_case.cpp LIBS spinflate_study LABELS "validation")
# Beck's flutter of the open cantilevered tube in time (scenarios/onset/beck_flutter.yaml, ~30 s).
spinflate_test(test_beck_flutter SOURCES test_beck_flutter.cpp LIBS spinflate_study LABELS "validation")
# Collapse in bending: the static limit point, the loaded frequency through zero and the dynamic
# runaway on one mesh (scenarios/onset/brazier_bending.yaml, brazier_runaway.yaml; ~50 s).
spinflate_test(test_brazier_bending SOURCES test_brazier_bending.cpp LIBS spinflate_study LABELS "validation")
# An onset study that finds nothing says so, with how close it came (~3 s).
spinflate_test(test_onset_messages SOURCES test_onset_messages.cpp LIBS spinflate_study)
# Rings held to ground and loads on tube nodes (issue #15 item 4; ~1 s).
spinflate_test(test_ring_supports SOURCES test_ring_supports.cpp LIBS spinflate_study)
# Imperfections in the shape of a computed mode, against the clamped beam and the free ring (~2 s).
spinflate_test(test_mode_imperfection SOURCES test_mode_imperfection.cpp LIBS spinflate_study)
# An onset over thrust: the seed's structure, hub held, goes slack where the static path of the
# thruster as a follower load says, alone and over pressure (scenarios/onset/seed_thrust_slack.yaml,
# seed_thrust_map.yaml; ~35 s each).
spinflate_test(test_thrust_onset SOURCES test_thrust_onset.cpp LIBS spinflate_study LABELS "validation")
# An onset over a load fixed in space, on a coarse tube (~4 s).
spinflate_test(test_load_onset SOURCES test_load_onset.cpp LIBS spinflate_study)
spinflate_test(test_prescribed_support SOURCES test_prescribed_support.cpp LIBS spinflate_study)
# Supports moved in time (support_motion): a tube pulled slowly stretches as the bar does (~2 s).
spinflate_test(test_support_motion SOURCES test_support_motion.cpp LIBS spinflate_study)
