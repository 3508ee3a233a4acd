# free_tube.yaml — the free-free inflatable tube of the seed paper, §2.1 (Tables 1–2).
#
# Reproduces: natural frequencies of the unsupported tube (no pressure, no spin). Expect six
# rigid-body modes reported apart, then two bending pairs near 4.91 and 13.34 Hz (seed: 4.909 and
# 13.337 Hz) and the n = 2 ovalization pair, which converges slowly with the circumferential mesh
# (about 23 Hz at 6 around, 18.3 Hz at 32 around; thin-ring theory 18.28 Hz).
#
# Run:   spinflate run scenarios/free_tube.yaml
# Plot:  /usr/bin/python3 tools/plot_modes.py free_tube.h5 -o free_tube_modes.png
# Finer: spinflate run scenarios/free_tube.yaml --set tube.mesh.circumferential=16
#
# Units are SI throughout (m, kg, s, Pa); angles in rad. The wall thickness is not given in the
# seed; 1.0 mm puts the ovalization mode near the seed's 19 Hz (docs/theory/model_facts.md §1).
scenario: free_tube
description: "Free-free tube, seed Tables 1-2: L = 3 m, R = 0.05 m, E = 0.2 GPa, 60x6 reduced ANCF shells"
tube:
  length: .nan            # m
  radius: 0.05           # m, mid-surface
  thickness: 1.0e-3      # m (docs/theory/model_facts.md §1)
  origin: [0.0, 0.0, 0.0]
  axis: [1.0, 0.0, 0.0]
  material:
    youngs_modulus: 2.0e8   # Pa
    poisson_ratio: 0.3
    density: 1600.0         # kg/m^3
  mesh:
    axial: 60
    circumferential: 6
element:
  quadrature: 3          # Gauss points per direction (3..8); see docs/performance.md
analyses:
  - type: modal
    modes: 10
    solver: krylov       # krylov (shift-invert Lanczos) | dense (small models, cross-check)
    shift: auto
output:
  file: free_tube.h5
  xdmf: true
  vis_subdivision: 4
