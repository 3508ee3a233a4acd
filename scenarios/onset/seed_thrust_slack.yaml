# onset/seed_thrust_slack.yaml — an onset over thrust on the seed's structure (scenarios/spinup.yaml:
# hub, 3 m tube inflated to 2000 Pa, 5 kg sub-satellite) with the hub held against the thrust (a
# driven or braked hub, the worst case for the tube's root). The sub-satellite's thruster, along
# +Y, ramps smoothly from 0 to 0.3 N over each ramp duration, from the inflated equilibrium; the
# onset is where the wall first goes slack (its most compressive membrane stress reaches 0: a
# membrane wrinkles; Comer–Levy's pR/2 − M/(πR) at the root ring, M = F · 3.2 m). The same is
# found along a static load path of the thruster as a follower load (written beside the study as
# seed_thrust_slack.static.h5) and printed beside the runs' value extrapolated to a quasi-static
# ramp. docs/validation.md §7, "Onset over thrust".
#
# Run:   spinflate run scenarios/onset/seed_thrust_slack.yaml        (~30 s on 2 cores)
# Plot:  /usr/bin/python3 tools/plot_onset.py seed_thrust_slack.h5
#        /usr/bin/python3 tools/plot_load_path.py seed_thrust_slack.static.h5
#
# SI units (m, kg, s, Pa; N; rad).
scenario: seed_thrust_slack
description: "Seed structure, hub held, inflated to 2000 Pa: thrust ramped on the sub-satellite until the wall goes slack, dynamic vs static"
bodies:
  - name: hub
    shape: hexagonal_prism
    mass: 20.0
    side: 0.35
    height: 1.8
    inertia: [0.27, 0.27, 0.27]      # kg m^2, seed §3.1
    centroid: [0.0, 0.0, 0.0]
    support: fixed                   # held against the thrust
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
  # 16 around; rows graded 20:1 toward the root ring (7.8 mm there, 156 mm at the tip), where the
  # wall goes slack first: the ring's boundary layer (√(Rt) = 7 mm) moves the slack thrust by 7 %
  # on 50 mm rows (docs/validation.md §7, "Onset over thrust")
  mesh: {axial: 60, circumferential: 16, grading: {ratio: 20.0, toward: root}}
  ends: {root: hub, tip: sub_satellite, ring: rigid}
  caps: true
element:
  quadrature: 3
analyses:
  - type: onset
    parameter: thrust                # N: every thruster's force is the ramp
    from: 0.0
    to: 0.3
    ramp_durations: [60.0, 120.0, 240.0]   # s; the first bending mode's period is ~5 s
    criterion: slack
    stop_at: 1.5                     # each run ends at 1.5 x the static slack thrust, at the same ramp rate
    reference: 0.1227                # N: Comer–Levy at the root ring, π p R³ / (2 · 3.2 m)
    thrusters:
      - {body: sub_satellite, point: [3.503109, 0.0, 0.0], direction: [0.0, 1.0, 0.0]}
    pressure: 2000.0                 # Pa, held
    output_interval: 0.5             # s
    formulation: index3
    damping: {mass: 0.2}             # 1/s: calms the bending mode the ramp's start sets off
    rtol: 1.0e-6
    atol_position: 1.0e-7            # m
output:
  file: seed_thrust_slack.h5
