# inflation.yaml — the tube inflated slowly from 0 to 2000 Pa (seed §3.1's first stage), integrated
# in time with IDAS + KLU (stabilized index-2 formulation). The end state equals the static
# equilibrium at 2000 Pa of the statics module (tests/dae).
#
# Run:   spinflate run scenarios/inflation.yaml
# Plot:  /usr/bin/python3 tools/plot_transient.py inflation.h5
#
# SI units (m, kg, s, Pa; rad, rad/s). Structure as in spin_sweep.yaml (docs/theory/model_facts.md §1–3).
scenario: inflation
description: "Inflation ramp 0 -> 2000 Pa over 20 s, then 10 s at rest; IDAS index 2"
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
    duration: 30.0                  # s
    output_interval: 0.5            # s
    formulation: index2             # index2 (GGL) | index3
    initial: rest
    pressure: {from: 0.0, to: 2000.0, start: 0.0, duration: 20.0, shape: smooth}   # Pa, C1 ramp
    rtol: 1.0e-6
    atol_position: 1.0e-7           # m
    max_order: 2
output:
  file: inflation.h5
