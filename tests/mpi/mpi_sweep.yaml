# A small grid for the MPI task-farm test: 3 pressure lines x 3 spin points on a 10x6 mesh.
scenario: mpi_sweep
bodies:
  - {name: hub, shape: hexagonal_prism, mass: 20.0, side: 0.35, height: 1.8, inertia: [0.27, 0.27, 0.27],
     centroid: [0, 0, 0], support: {type: revolute, axis: [0, 0, 1], point: [0, 0, 0]}}
  - {name: sub, shape: box, mass: 5.0, edges: [0.4, 0.4, 0.4], inertia: [6.9, 6.9, 11.8], centroid: [3.503109, 0, 0]}
tube:
  length: 3.0
  radius: 0.05
  thickness: 1.0e-3
  origin: [0.303109, 0, 0]
  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0}
  mesh: {axial: 10, circumferential: 6}
  ends: {root: hub, tip: sub}
analyses:
  - {type: sweep, parameter: spin, from: 0.0, to: 4.0, points: 3, pressure: [0.0, 1000.0, 2000.0], modes: 4}
output: {file: mpi_sweep.h5}
