# overpressure.yaml — the dynamic check of the seed's Fig. 11: the structure spinning at 0.5 rad/s
# (hub free on its revolute joint, equations in the co-rotating frame), the pressure ramped slowly
# from 2000 Pa to 2.5e5 Pa. The seed's modal analysis finds the tube's lowest out-of-plane mode
# diverging near 2.2e5 Pa; with the correct linearization there is no critical pressure in this
# range (docs/validation.md §4–6). The run reports the wrinkle / buckling onset (if any) beside
# both modal sweeps over pressure at 0.5 rad/s.
#
# Run:   spinflate run scenarios/overpressure.yaml        (a few minutes on 2 cores)
# Plot:  /usr/bin/python3 tools/plot_transient.py overpressure.h5 --snapshots 0 120 240
#
# SI units (m, kg, s, Pa; rad, rad/s). Structure as in spinup.yaml (docs/theory/model_facts.md §1–3).
scenario: overpressure
description: "Seed Fig. 11, dynamically: spinning at 0.5 rad/s, pressure ramped 2000 -> 2.5e5 Pa"
bodies:
  - name: hub
    shape: hexagonal_prism
    mass: 20.0
    side: 0.35
    height: 1.8
    inertia: [0.27, 0.27, 0.27]      # kg m^2, seed §3.1
    centroid: [0.0, 0.0, 0.0]
    support: {type: revolute, axis: [0.0, 0.0, 1.0], point: [0.0, 0.0, 0.0]}
  - name: sub_satellite
    shape: box
    mass: 5.0
    edges: [0.4, 0.4, 0.4]
    inertia: [6.9, 6.9, 11.8]        # kg m^2, seed §3.1
    centroid: [3.503109, 0.0, 0.0]
tube:
  length: 3.0
  radius: 0.05
  thickness: 1.0e-3
  origin: [0.303109, 0.0, 0.0]
  axis: [1.0, 0.0, 0.0]
  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0}
  mesh: {axial: 60, circumferential: 6}
  # rigid end rings: the ring tangents turn with the bodies, so wall and caps enclose the gas
  # exactly and the follower pressure is conservative. With the seed's pinned rings (ring: pinned)
  # the volume leaks at the rings, the pressure can do work on closed cycles, and in the time
  # domain it pumps energy into the end rings (a spurious ovalization after a few seconds of
  # spin-up; docs/validation.md §6).
  ends: {root: hub, tip: sub_satellite, ring: rigid}
  caps: true
element:
  quadrature: 3
analyses:
  - type: transient
    duration: 240.0                 # s
    output_interval: 1.0            # s
    formulation: index3
    frame: co_rotating              # follows the hub (its spin drifts as the tube stiffens)
    spin: 0.5                       # rad/s, the initial spin (static equilibrium at 0.5 rad/s)
    initial: equilibrium            # statics at 2000 Pa and 0.5 rad/s
    pressure: {from: 2000.0, to: 2.5e5, start: 10.0, duration: 200.0, shape: smooth}   # Pa, C1 ramp
    rtol: 1.0e-5
    atol_position: 1.0e-6           # m
    max_order: 2
    wrinkle_threshold: 0.01         # n >= 2 ring amplitude / radius
    modal_snapshots: {every: 20, modes: 6}
    cross_check: {points: 26, to: 2.5e5}   # modal sweeps over pressure 0..2.5e5 Pa at 0.5 rad/s
output:
  file: overpressure.h5
