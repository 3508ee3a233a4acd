# coupled_tube.yaml — the rigid–flexible structure of the seed's Fig. 2, §2.2 (Table 3).
#
# Reproduces: the first ten natural frequencies of main satellite + tube + sub-satellite, no
# spin, no pressure. The main satellite (hexagonal prism, 20 kg) turns freely about Z on a
# revolute joint, so one zero-frequency mode (the free rotation) is reported apart. Seed Table 3,
# ANCF-NCF column: 0.183 1.136 1.904 2.646 3.276 7.233 7.546 9.805 14.607 14.847 Hz.
#
# Run:   spinflate run scenarios/coupled_tube.yaml
# Plot:  /usr/bin/python3 tools/plot_modes.py coupled_tube.h5 -o coupled_tube_modes.png
#
# SI units (m, kg, s, Pa; rad). Facts the seed leaves out (docs/theory/model_facts.md §1–3): wall 1.0 mm; satellites
# are uniform solids of the stated shapes and masses; the tube root sits at the centre of a side
# face of the prism (apothem 0.35·√3/2 = 0.303109 m from the spin axis), the tip at the centre of
# a cube face (cube centre 0.2 m beyond); every node of each end ring is pinned to the body.
scenario: coupled_tube
description: "Seed Table 3: hub (hexagonal prism) + 3 m tube (60x6) + cube sub-satellite, hub revolute about Z"
bodies:
  - name: hub
    shape: hexagonal_prism
    mass: 20.0
    side: 0.35            # m, hexagon side; a flat face normal to +X
    height: 1.8           # m, along Z
    centroid: [0.0, 0.0, 0.0]
    support: {type: revolute, axis: [0.0, 0.0, 1.0], point: [0.0, 0.0, 0.0]}
  - name: sub_satellite
    shape: box
    mass: 5.0
    edges: [0.4, 0.4, 0.4]
    centroid: [3.503109, 0.0, 0.0]
tube:
  length: 3.0
  radius: 0.05
  thickness: 1.0e-3
  origin: [0.303109, 0.0, 0.0]   # centre of the hub's +X face
  axis: [1.0, 0.0, 0.0]
  material:
    youngs_modulus: 2.0e8
    poisson_ratio: 0.3
    density: 1600.0
  mesh:
    axial: 60
    circumferential: 6
  ends: {root: hub, tip: sub_satellite}
element:
  quadrature: 3
analyses:
  - type: modal
    modes: 10
    solver: krylov
    shift: auto
output:
  file: coupled_tube.h5
  xdmf: true
  vis_subdivision: 4
