# onset/seed_thrust_map.yaml — a stability map over pressure × thrust of the seed's structure with
# its hub held (scenarios/onset/seed_thrust_slack.yaml at three pressures): at each pressure an
# onset study ramps the sub-satellite's thrust until the wall goes slack, beside the static load
# path's slack thrust. Comer & Levy's membrane wrinkling moment πpR³/2 makes the boundary a line
# through the origin, F = πpR³/(2 · 3.2 m) (the references); the runs and the static paths lie
# within 1 % of it (docs/validation.md §7, "Onset over thrust").
#
# Run:   spinflate run scenarios/onset/seed_thrust_map.yaml          (~1.5 min on 2 cores)
# Plot:  /usr/bin/python3 tools/plot_stability_map.py seed_thrust_map.h5
#
# SI units (m, kg, s, Pa; N; rad).
scenario: seed_thrust_map
description: "Seed structure, hub held: the thrust at which the wall goes slack over inflation pressure 1000 ... 4000 Pa"
bodies:
  - {name: hub, shape: hexagonal_prism, mass: 20.0, side: 0.35, height: 1.8, inertia: [0.27, 0.27, 0.27],
     centroid: [0.0, 0.0, 0.0], support: fixed}
  - {name: sub_satellite, shape: box, mass: 5.0, edges: [0.4, 0.4, 0.4], inertia: [6.9, 6.9, 11.8],
     centroid: [3.503109, 0.0, 0.0]}
tube:
  length: 3.0
  radius: 0.05
  thickness: 1.0e-3
  origin: [0.303109, 0.0, 0.0]
  axis: [1.0, 0.0, 0.0]
  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0}
  # 16 around; rows graded 20:1 toward the root ring (7.8 mm there, 156 mm at the tip), where the
  # wall goes slack first: the ring's boundary layer (√(Rt) = 7 mm) moves the slack thrust by 7 %
  # on 50 mm rows (docs/validation.md §7, "Onset over thrust")
  mesh: {axial: 60, circumferential: 16, grading: {ratio: 20.0, toward: root}}
  ends: {root: hub, tip: sub_satellite, ring: rigid}
  caps: true
element:
  quadrature: 3
analyses:
  - type: stability_map
    parameter: thrust                # N, ramped at each point
    from: 0.0
    to: 0.6
    held: [1000.0, 2000.0, 4000.0]   # Pa, the pressure of each point
    references: [0.061359, 0.122718, 0.245437]   # N: π p R³ / (2 · 3.2 m)
    ramp_durations: [120.0, 240.0]   # s, for the full ramp 0 ... 0.6 N: 5 and 2.5 mN/s
    stop_at: 1.5                     # each run ends at 1.5 x its point's static slack thrust
    criterion: slack
    thrusters:
      - {body: sub_satellite, point: [3.503109, 0.0, 0.0], direction: [0.0, 1.0, 0.0]}
    output_interval: 0.5             # s
    formulation: index3
    damping: {mass: 0.2}             # 1/s
    rtol: 1.0e-6
    atol_position: 1.0e-7            # m
output:
  file: seed_thrust_map.h5
