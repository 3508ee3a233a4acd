# A scene without a tube: the torque-free symmetric top, the rigid-body benchmark with a closed
# form (tests/cli/test_cli_transient.cpp, CliTransient.AFreeTopAlreadySpinningPrecessesAbout...).
# A box of 0.2 x 0.2 x 0.6 m, 2 kg, its long axis tilted 0.3 rad from Z, starts at rest in a frame
# that turns about Z at 2 rad/s: in space it spins at 2 rad/s about an axis that is not
# principal, and nothing acts on it. Its axis keeps a constant angle to the angular momentum H
# and precesses about it at |H| / I1 = 0.70381 rad/s (I1 = m (0.2^2 + 0.6^2) / 12, the transverse
# moment); the run gives it to 1e-7.
#
#   spinflate run scenarios/benchmarks/free_top.yaml
#
# /transient/q holds the body's 12 natural coordinates [r_i, r_j, u, v] in the rotating frame
# (v is the body's z axis); /transient/frame_angle_rad turns them into space. SI units, radians.
scenario: free_top
description: torque-free symmetric top, tilted 0.3 rad, spinning at 2 rad/s about Z (no tube)
bodies:
  - name: top
    shape: box
    mass: 2.0
    edges: [0.2, 0.2, 0.6]
    centroid: [0, 0, 0]
    axes: {x: [1, 0, 0], z: [0, -0.29552020666133955, 0.9553364891256060]}
analyses:
  - type: transient
    duration: 10.0
    output_interval: 0.02
    frame: rotating
    spin: 2.0
    rtol: 1.0e-8
    atol_position: 1.0e-9
output: {file: free_top.h5}
