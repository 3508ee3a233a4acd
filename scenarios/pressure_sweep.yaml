# pressure_sweep.yaml — the seed's §3.2 pressure study (Fig. 11): the structure of Fig. 2 spinning
# at 0.5 rad/s about Z, inflated from 0 to 2.5e5 Pa; frequencies in the frame that spins with it.
#
# The seed's claims (Fig. 11): the in-plane bending and torsion-breathing modes switch at 1.95e5 Pa;
# the 1st out-of-plane bending frequency reaches zero at 2.2e5 Pa. docs/theory/model_facts.md §4: the correct
# linearization (the default) finds no critical pressure up to 2.5e5 Pa; the seed's Eq. 28 as written
# (no constraint-Hessian term) reproduces the zero near 2.2e5 Pa:
#
# Run:   spinflate run scenarios/pressure_sweep.yaml
#        spinflate run scenarios/pressure_sweep.yaml --set analyses.0.linearization=seed -o pressure_sweep_seed.h5
# Plot:  /usr/bin/python3 tools/plot_campbell.py pressure_sweep.h5 --seed-claims --compare pressure_sweep_seed.h5
#
# SI units (m, kg, s, Pa; rad, rad/s). Structure, inertias, supports and caps as in spin_sweep.yaml.
scenario: pressure_sweep
description: "Seed Fig. 11: frequencies over pressure 0-2.5e5 Pa at 0.5 rad/s, hub free about Z"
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
  ends: {root: hub, tip: sub_satellite}
  caps: true
element:
  quadrature: 3
analyses:
  - type: sweep
    parameter: pressure
    from: 0.0
    to: 2.5e5
    points: 26
    spin: 0.5                        # rad/s; a list, e.g. [0.0, 0.5], gives one line each
    modes: 10
    linearization: correct           # or seed
    solver: krylov
    shift: auto
    critical_tolerance: 1.0e-3
output:
  file: pressure_sweep.h5
