# onset/pressure_divergence.yaml — an open tube (no caps) held at both ends, inflated slowly past
# the pressure at which it buckles sideways: an onset study (type: onset) of three ramps. Without caps the wall pressure compresses the tube
# like a follower end load P·πR² while the hoop stress pulls it shorter through Poisson's ratio:
# the effective axial force is −(1 − 2ν) P πR², and the clamped–clamped Euler load gives
#     P_div = 4π² EI / ((1 − 2ν) π R² L²)       (EI = E π R³ t)
# = 39.5 kPa here. The tube is bowed by 1 mm (harmonic 1, one half-wave) so that the buckle has a
# direction; the lateral deflection (/transient/axis_deflection) grows as the pressure approaches
# P_div, and Southwell's plot of it gives the critical pressure from the pre-buckling response
# (docs/validation.md, "Onset studies"; tests/onset/test_pressure_divergence.cpp).
#
# Run:   spinflate run scenarios/onset/pressure_divergence.yaml     (~1 min on 2 cores)
#        writes pressure_divergence.h5 (/onset) and one transient per ramp, pressure_divergence.ramp<k>.h5
# Plot:  /usr/bin/python3 tools/plot_transient.py pressure_divergence.ramp2.h5
#
# SI units (m, kg, s, Pa; rad, rad/s). Section and wall of the seed's tube (docs/theory/model_facts.md §1).
scenario: pressure_divergence
description: "Open tube held at both ends, pressure ramps 0 -> 1.2 P_div over 30, 60, 120 s; Southwell onset vs modal divergence"
bodies:
  - {name: root, shape: box, mass: 10.0, edges: [0.2, 0.2, 0.2], centroid: [-0.1, 0.0, 0.0], support: fixed}
  - {name: tip, shape: box, mass: 10.0, edges: [0.2, 0.2, 0.2], centroid: [5.1, 0.0, 0.0], support: fixed}
tube:
  length: 5.0
  radius: 0.05
  thickness: 1.0e-3
  origin: [0.0, 0.0, 0.0]
  axis: [1.0, 0.0, 0.0]
  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0}
  mesh: {axial: 40, circumferential: 6}
  ends: {root: root, tip: tip}
  caps: false                       # open tube: the pressure acts on the wall only
  imperfection: {amplitude: 1.0e-3, harmonic: 1, axial_half_waves: 1, angle: 0.0}   # a 1 mm bow
analyses:
  - type: onset
    parameter: pressure
    from: 0.0
    to: 47400.0                     # Pa: 1.2 P_div
    ramp_durations: [30.0, 60.0, 120.0]   # s: one transient each (smooth C¹ ramps from rest)
    criterion: southwell            # Southwell's plot of /transient/axis_deflection
    window: [0.3, 0.9]              # fitted frames: 0.3 ... 0.9 × the modal critical pressure
    modal_points: 12                # modal sweeps 0 ... to of the perfect tube, both linearizations
    reference: 39478.4              # Pa: 4π² EI / ((1 − 2ν) π R² L²)
    # the runs' own keys, as for type: transient
    output_interval: 0.5            # s
    formulation: index2
    initial: rest
    damping: {mass: 0.2}            # 1/s: small rotations only; calms the start of each ramp
    rtol: 1.0e-6
    atol_position: 1.0e-7           # m
output:
  file: pressure_divergence.h5
