# onset/beck_flutter.yaml — an open tube (no caps) clamped at its root and free at its tip, held
# at an inflation pressure above the one at which it flutters. Without caps the wall pressure
# acts on the bent tube as a compressive end load P·πR² that follows the tip's tangent: Beck's
# column (Beck 1952), which never buckles statically but loses stability by flutter at
#     F L² / EI = 20.05,  i.e.  P_F = 20.05 EI / (π R² L²)       (EI = E π R³ t)
# = 8 020 Pa here; the modal sweep of this mesh finds the flutter at 7 949 Pa (docs/validation.md,
# "Onset studies"). At 9 000 Pa the modal root is r = 1.776 ± 5.38i 1/s: the tip's sideways
# oscillation must grow as e^{1.776 t}. The tube is bowed by 10 µm so that the oscillation has a
# plane to start in; the pressure rises smoothly over 0.5 s from rest, then holds.
# `growth_fit` fits the growth rate of the tip's oscillation after the run (from 1 s on, up to
# an amplitude of 5 cm, L/100: the linear regime). Below P_F (--set analyses.0.pressure.to=7000)
# the oscillation does not grow.
#
# Run:   spinflate run scenarios/onset/beck_flutter.yaml          (~15 s on 2 cores)
# Plot:  /usr/bin/python3 tools/plot_transient.py beck_flutter.h5
# Modal: spinflate run scenarios/onset/beck_flutter.yaml --set 'analyses=[{type: modal, pressure: 9000, modes: 4}]'
#        (the perfect tube: add --set tube.imperfection.amplitude=0)
#
# SI units (m, kg, s, Pa; rad, rad/s). Section and wall of the seed's tube (docs/theory/model_facts.md §1).
scenario: beck_flutter
description: "Open cantilevered tube at 9 kPa, above its follower-load flutter pressure (Beck's column, P_F = 8.02 kPa): the tip's growth rate vs the modal root"
bodies:
  - {name: root, shape: box, mass: 10.0, edges: [0.2, 0.2, 0.2], centroid: [-0.1, 0.0, 0.0], support: fixed}
tube:
  length: 5.0
  radius: 0.05
  thickness: 1.0e-3
  origin: [0.0, 0.0, 0.0]
  axis: [1.0, 0.0, 0.0]
  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0}
  mesh: {axial: 40, circumferential: 6}
  ends: {root: root}                  # the tip ring is free
  caps: false                         # open tube: the pressure acts on the wall only
  imperfection: {amplitude: 1.0e-5, harmonic: 1, axial_half_waves: 1, angle: 0.0}   # a 10 µm bow
analyses:
  - type: transient
    duration: 6.0                     # s
    output_interval: 0.02             # s: ~30 frames per half-cycle of the ~0.85 Hz flutter
    pressure: {from: 0.0, to: 9000.0, start: 0.0, duration: 0.5}   # Pa, smooth rise, then held
    formulation: index3               # index 2 resolves the wall's kHz breathing with 30 µs steps
    initial: rest
    rtol: 1.0e-6
    atol_position: 1.0e-7             # m
    growth_fit: {from: 1.0, until: 0.05}   # s, m
output:
  file: beck_flutter.h5
