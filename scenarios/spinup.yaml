# spinup.yaml — the seed's §3.1 spin-up (Fig. 10): the tube inflated to 2000 Pa (initial static
# equilibrium), then a thruster on the sub-satellite, pushing along its body-fixed +Y, spins the
# structure up about Z (the hub turns freely on its revolute joint) until the wrinkle indicator
# fires or the run ends past 25 rad/s. The onset is reported beside the modal sweep's critical
# speed (scenarios/spin_sweep.yaml).
#
# Run:   spinflate run scenarios/spinup.yaml          (about 3 min on 2 cores; --resume after a kill)
# Plot:  /usr/bin/python3 tools/plot_transient.py spinup.h5 --snapshots 100 200 300
#
# SI units (m, kg, s, Pa; N; rad, rad/s). Structure as in spin_sweep.yaml (docs/theory/model_facts.md §1–3). The
# seed does not give its thrust; 2 N at the sub-satellite (3.5 m from the axis, about 79 kg·m² about
# Z) gives about 0.09 rad/s² at first, less as the tube stretches: 25 rad/s after about 340 s.
scenario: spinup
description: "Seed Fig. 10: thruster spin-up of the inflated structure to wrinkling or 25 rad/s"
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
  # rigid end rings: the ring tangents turn with the bodies, so wall and caps enclose the gas
  # exactly and the follower pressure is conservative. With the seed's pinned rings (ring: pinned)
  # the volume leaks at the rings, the pressure can do work on closed cycles, and in the time
  # domain it pumps energy into the end rings (a spurious ovalization after a few seconds of
  # spin-up; docs/validation.md §6).
  ends: {root: hub, tip: sub_satellite, ring: rigid}
  caps: true
element:
  quadrature: 3
analyses:
  - type: transient
    duration: 400.0                 # s, at most: the run ends once the spin passes stop_spin
    stop_spin: 25.0                 # rad/s
    output_interval: 1.0            # s
    formulation: index3             # index 3 keeps v out of the error test (docs/performance.md)
    frame: co_rotating              # the equations in a frame that follows the hub, re-based when
                                    # the hub drifts by frame_tolerance: exact, and the integrator
                                    # no longer tracks the rotation itself (inertial frame: steps
                                    # of ~5 ms at 1.5 rad/s; here ~0.3 s)
    frame_tolerance: 0.02           # rad/s
    initial: equilibrium            # statics at the t = 0 loads: inflated to 2000 Pa, at rest
    pressure: 2000.0                # Pa, held
    thrusters:
      - body: sub_satellite
        point: [3.503109, 0.0, 0.0]   # m, its centre (reference placement)
        direction: [0.0, 1.0, 0.0]    # body-fixed, along the spin direction
        force: {from: 0.0, to: 2.0, start: 0.0, duration: 10.0, shape: smooth}   # N
    rtol: 1.0e-5
    atol_position: 1.0e-6           # m
    max_order: 2
    wrinkle_threshold: 0.01         # n >= 2 ring amplitude / radius
    modal_snapshots: {every: 10, modes: 6}   # eigenvalues about the computed state every 10 s
    cross_check: {points: 26, to: 25.0}      # modal sweeps 0..25 rad/s, both linearizations
output:
  file: spinup.h5
