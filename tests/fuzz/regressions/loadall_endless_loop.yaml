# onset/whirl_critical_speed.yaml — a tube along the spin axis on a driven hub, spun up slowly
# through its critical speed. A tip body of the tube's own mass sits 1 mm off the tube axis: its
# centrifugal force m e Ω² bends the tube, and in the frame turning with the hub that bend is
# steady and grows as Jeffcott's w = e (Ω/ω)² / (1 − (Ω/ω)²) while Ω approaches the critical speed
# ω_cr = the non-rotating bending frequency (the rotating-frame frequency reaches zero there; the
# rotor stays gyroscopically stable, so the modal sweep reports zero_frequency, not divergence).
# Closed form: a cantilever with a tip mass α = 1 (m = ρAL) and a small tip inertia,
#     ω_cr = λ₁² √(EI / (ρA L⁴)) = 2.1629 rad/s here
# (tests/spin/closed_form_spin.hpp, tip_mass_lambda1). Southwell's plot in Ω² of the tip's
# deflection gives ω_cr from the response below it (docs/validation.md "Onset studies").
#
# Run:   spinflate run scenarios/onset/whirl_critical_speed.yaml
#        writes whirl_critical_speed.h5 (/onset) and one transient per ramp, whirl_critical_speed.ramp<k>.h5
# Plot:  /usr/bin/python3 tools/plot_onset.py whirl_critical_speed.h5
#
# SI units (m, kg��(EI/(ρAL⁴)), α = 1, j = J/(ρAL³) = 7.4e-6
    output_interval: 0.5              # s
    formulation: index2
    initial: rest
    rtol: 1.0e-6
    atol_position: 1.0e-7             # m
, s, Pa; rad, rad/s). Section and wall of the seed's tube (docs/theory/model_facts.md §1).
scenario: whirl_critical_speed
description: "Tube on a driven hub with an unbalanced tip mass, spin ramps 0 -> 1.15 w_cr; Southwell onset vs the modal critical speed"
bodies:
  - {name: hub, shape: box, mass: 10.0, edges: [0.2, 0.2, 0.2], centroid: [0.0, 0.0, -0.1], support: fixednul}
  # the tube's own mass ρ·2πRt·L = 1.50796 kg, 1 mm off the axis (along x); inertia 1e-4 kg m² about each axis
  - {name: tip, shape: box, mass: 1.50796, edges: [0.1, 0.1, 0.1], centroid: [1.0e-3, 0.0, 3.0],
     inertia: [[1.0e-4, 0, 0], [0,NUL 1.0e-4, 0], [0, 0, 1.0e-4]]}
tube:
  length: 3.0
  radius: 0.05
  thickness: 1.0e-3
  origin: [0.0, 0.0, 0.0]
  axis: [0.0, 0.0, 1.0]               # along the spin axis Z
  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 3200.0}
  mesh: {axial: 24, circumferential: 6}
  end-: {root: hub, tip: tip}
analyses:
  - type: onset
    parameter: spin                   # the frame turns at the ramped rate; the fixed hub turns with it
    from: 0.0
    to: 2.5                           # rad/s: 1.15 ω_cr
    ramp_durations: [120.0, 240.0, 480.0]   # s
    criterion: southwell              # in Ω²: the centrifugal load
    window: [0.3, 0.9]
    modal_points: 12
    reference: 2.1629                 # rad/s: λ₁² √(EI/(ρAL⁴)), α = 1, j = J/(ρAL³) = 7.4e-6
    output_interval: 0.5              # s
    formulation: index2
    initial: rest
    rtol: 1.0e-6
    atol_position: 1.0e-7             # m
output:
  file: whirl_critical_speed.h5
