# onset/spinning_tube_map.yaml — a stability map in the (pressure, spin) plane: the open tube of
# pressure_divergence.yaml, turned to lie along the spin axis Z and spun about it, its two end
# bodies held in the turning frame (a rotor between bearings that turn with it). At each held
# pressure the spin is ramped slowly past the critical speed (an onset study, type: onset).
#
# In the turning frame a bend of the tube is loaded by its own centrifugal force ρA Ω² w, and the
# wall pressure of the open tube compresses it by N = (1 − 2ν) P πR² (pressure_divergence.yaml), so a
# static bend is possible where
#     EI w'''' + N w'' − ρA Ω² w = 0,   w = w' = 0 at both clamped ends:
#     2αβ (1 − cosh αL cos βL) + (α² − β²) sinh αL sin βL = 0,
#     α², −β² = [−N ± √(N² + 4 EI ρA Ω²)] / (2 EI)
# (the beam-column frequency equation of a clamped–clamped beam, with the rotating-frame Ω² in
# place of ω²). Its root Ω_cr(P) is the critical speed: 11.187 rad/s unpressurized (22.373 √(EI/ρA)/L²),
# falling to zero at the divergence pressure P_div = 39 478 Pa; roughly Ω_cr² ≈ Ω_cr(0)² (1 − P/P_div).
# The tube stays gyroscopically stable past Ω_cr (the modal sweep reports zero_frequency); its 1 mm
# bow grows as 1/(1 − Ω²/Ω_cr²), and Southwell's plot in Ω² gives Ω_cr from below it.
#
# Run:   spinflate run scenarios/onset/spinning_tube_map.yaml            (~3 min on 2 cores)
#        mpirun -np 4 spinflate-mpi run scenarios/onset/spinning_tube_map.yaml   (the points over ranks)
#        writes spinning_tube_map.h5 (/stability_map), per point spinning_tube_map.point<j>.h5 (/onset),
#        its log and its runs spinning_tube_map.point<j>.ramp<k>.h5
# Plot:  /usr/bin/python3 tools/plot_stability_map.py spinning_tube_map.h5
#
# SI units (m, kg, s, Pa; rad, rad/s). Section and wall of the seed's tube (docs/theory/model_facts.md §1).
scenario: spinning_tube_map
description: "Open tube held at both ends, spun about its axis: critical speed over inflation pressure, onset vs modal vs closed form"
bodies:
  - {name: root, shape: box, mass: 10.0, edges: [0.2, 0.2, 0.2], centroid: [0.0, 0.0, -0.1], support: fixed}
  - {name: tip, shape: box, mass: 10.0, edges: [0.2, 0.2, 0.2], centroid: [0.0, 0.0, 5.1], support: fixed}
tube:
  length: 5.0
  radius: 0.05
  thickness: 1.0e-3
  origin: [0.0, 0.0, 0.0]
  axis: [0.0, 0.0, 1.0]             # along the spin axis Z
  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0}
  mesh: {axial: 40, circumferential: 6}
  ends: {root: root, tip: tip}
  caps: false                       # open tube: the pressure acts on the wall only
  imperfection: {amplitude: 1.0e-3, harmonic: 1, axial_half_waves: 1, angle: 0.0}   # a 1 mm bow
analyses:
  - type: stability_map
    parameter: spin                 # ramped at each point (a frame turning about Z)
    held: [0.0, 10000.0, 20000.0, 30000.0]     # Pa: the pressure of each point
    references: [11.1866, 9.7049, 7.9237, 5.5548]   # rad/s: the clamped beam-column root above
    from: 0.0
    to: 12.0                        # rad/s
    ramp_durations: [40.0, 80.0]    # s for 0 -> 12 rad/s: 0.3 and 0.15 rad/s^2 at every point
    stop_at: 1.15                   # each run ends at 1.15 x its point's modal critical speed
    criterion: southwell            # in spin^2
    window: [0.3, 0.9]
    modal_points: 12
    threads: 0                      # one point per core
    output_interval: 0.25           # s
    formulation: index2
    damping: {mass: 0.2}            # 1/s
    rtol: 1.0e-6
    atol_position: 1.0e-7           # m
output:
  file: spinning_tube_map.h5
