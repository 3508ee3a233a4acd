# spin_sweep.yaml — the seed's §3.1 spin study (Fig. 7): the structure of Fig. 2 inflated to
# 2000 Pa, spun from 0 to 25 rad/s about Z; natural frequencies in the frame that spins with it.
#
# The seed's claims (Fig. 7): 1st in-plane and 1st out-of-plane bending switch near 3 rad/s;
# out-of-plane bending and torsion-breathing meet near 6.9 rad/s; the 1st in-plane bending
# frequency rises, then falls to zero at 20.2 rad/s. docs/theory/model_facts.md §4: with the correct linearization
# (the default) no frequency reaches zero up to 25 rad/s; `linearization: seed` (Eq. 28 as written,
# no constraint-Hessian term) is one --set away:
#
# Run:   spinflate run scenarios/spin_sweep.yaml
#        spinflate run scenarios/spin_sweep.yaml --set analyses.0.linearization=seed -o spin_sweep_seed.h5
#   (`analyses.0` is the first analysis: --set indexes lists by number)
# Plot:  /usr/bin/python3 tools/plot_campbell.py spin_sweep.h5 --seed-claims --compare spin_sweep_seed.h5
#        /usr/bin/python3 tools/plot_campbell.py spin_sweep.h5 --shapes-at 10
#
# SI units (m, kg, s, Pa; rad, rad/s). Facts the seed leaves out (docs/theory/model_facts.md §1–3): wall 1.0 mm;
# satellite inertias are the §3.1 values (not uniform solids); the main satellite turns freely
# about Z on a revolute joint (a driven hub: `support: {type: fixed}`, fixed in the spinning frame);
# every node of each end ring is pinned to the body; the pressure also acts on the body faces
# inside the end rings (tube.caps: true), so tube and caps enclose the gas.
scenario: spin_sweep
description: "Seed Fig. 7: Campbell diagram over spin 0-25 rad/s at 2000 Pa, hub free about Z"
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
    parameter: spin
    from: 0.0
    to: 25.0
    points: 26
    pressure: 2000.0                 # Pa; a list, e.g. [0.0, 2000.0], gives one line each
    modes: 10
    linearization: correct           # or seed
    solver: krylov
    shift: auto
    critical_tolerance: 1.0e-3
output:
  file: spin_sweep.h5
