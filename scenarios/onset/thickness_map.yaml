# onset/thickness_map.yaml — a stability map over a structure key: the pressure divergence of the
# open tube held at both ends (onset/pressure_divergence.yaml) at three wall thicknesses. The
# closed form P_div = 4π² EI / ((1 − 2ν) π R² L²) with EI = E π R³ t is linear in t:
#     P_div = 4π² E R t / ((1 − 2ν) L²) = 3.948e7 Pa/m · t   → 31.6, 39.5, 49.3 kPa
# `held_key: tube.thickness` rebuilds the model at each `held` value (as --set tube.thickness=…
# would); every point is an onset study of two pressure ramps from its equilibrium at zero
# pressure, each run stopping at 1.15 × its modal divergence pressure (`stop_at`).
#
# Run:   spinflate run scenarios/onset/thickness_map.yaml        (~2 min on 2 cores, two points at a time)
#        writes thickness_map.h5 (/stability_map) and per point thickness_map.point<j>.h5, .log, .ramp<k>.h5
# Plot:  /usr/bin/python3 tools/plot_stability_map.py thickness_map.h5
#
# SI units (m, kg, s, Pa; rad, rad/s).
scenario: thickness_map
description: "Open tube held at both ends: divergence pressure over wall thickness 0.8 ... 1.25 mm (P_div linear in t)"
bodies:
  - {name: root, shape: box, mass: 10.0, edges: [0.2, 0.2, 0.2], centroid: [-0.1, 0.0, 0.0], support: fixed}
  - {name: tip, shape: box, mass: 10.0, edges: [0.2, 0.2, 0.2], centroid: [5.1, 0.0, 0.0], support: fixed}
tube:
  length: 5.0
  radius: 0.05
  thickness: 1.0e-3                 # m; the map sets it at each point
  origin: [0.0, 0.0, 0.0]
  axis: [1.0, 0.0, 0.0]
  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0}
  mesh: {axial: 40, circumferential: 6}
  ends: {root: root, tip: tip}
  caps: false                       # open tube: the pressure acts on the wall only
  imperfection: {amplitude: 1.0e-3, harmonic: 1, axial_half_waves: 1, angle: 0.0}   # a 1 mm bow
analyses:
  - type: stability_map
    parameter: pressure
    from: 0.0
    to: 59220.0                     # Pa: 1.2 × the thickest wall's P_div
    held_key: tube.thickness
    held: [0.8e-3, 1.0e-3, 1.25e-3] # m
    references: [31583.0, 39478.4, 49348.0]   # Pa: 3.948e7 Pa/m · t
    ramp_durations: [75.0, 150.0]   # s
    stop_at: 1.15                   # each run ends at 1.15 × its modal divergence pressure
    criterion: southwell
    window: [0.3, 0.9]
    modal_points: 12
    threads: 2
    output_interval: 0.5            # s
    formulation: index2
    damping: {mass: 0.2}            # 1/s: small rotations only; calms the start of each ramp
    rtol: 1.0e-6
    atol_position: 1.0e-7           # m
output:
  file: thickness_map.h5
