# A small stability map for the MPI task-farm test: 2 pressures, one short spin ramp each, on a
# 8x6 mesh (the physics is scenarios/onset/spinning_tube_map.yaml's; only the farm is tested).
scenario: mpi_map
bodies:
  - {name: root, shape: box, mass: 10.0, edges: [0.2, 0.2, 0.2], centroid: [0.0, 0.0, -0.1], support: fixed}
  - {name: tip, shape: box, mass: 10.0, edges: [0.2, 0.2, 0.2], centroid: [0.0, 0.0, 5.1], support: fixed}
tube:
  length: 5.0
  radius: 0.05
  thickness: 1.0e-3
  axis: [0.0, 0.0, 1.0]
  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0}
  mesh: {axial: 8, circumferential: 6}
  ends: {root: root, tip: tip}
  caps: false
  imperfection: {amplitude: 1.0e-3, harmonic: 1, axial_half_waves: 1}
analyses:
  - {type: stability_map, parameter: spin, held: [0.0, 20000.0], to: 12.0, ramp_durations: [4.0],
     stop_at: 1.1, modal_points: 3, output_interval: 0.5, damping: {mass: 0.2}, threads: 1}
output: {file: mpi_map.h5, xdmf: false}
