# benchmarks/scordelis_lo_roof.yaml — the Scordelis–Lo roof, one of the standard linear shell
# benchmarks (MacNeal & Harder, "A proposed standard set of problems to test finite element
# accuracy", Finite Elem. Anal. Des. 1, 1985, test 4; Scordelis & Lo 1964). A cylindrical panel of
# radius 25 and length 50 spanning 80° (40° either side of its crown), wall 0.25, E = 4.32e8,
# ν = 0, carried by rigid diaphragms at its two curved ends (their in-plane displacement held,
# axial free) and free along its straight edges, under its own weight, 90 per unit area.
# Reference: the vertical displacement of the middle of a free edge, 0.3024 (MacNeal & Harder's
# normalizing value). The problem is dominated by membrane action with inextensional bending near
# the free edges: a test of membrane locking in curved elements.
#
# Units are the benchmark's consistent set, read as SI. The weight is ρ t g = 360 × 0.25 × 1 = 90
# per unit area. The whole panel is meshed (an open section, tube.mesh.arc); the mid-length ring's
# axial motion is held (zero by symmetry), which removes the axial translation the diaphragms
# leave free. The answer is the linear one (`linear: true`): the deflection is 1.2 wall
# thicknesses, so the nonlinear path would differ from it by a few per cent.
#
# Run:   spinflate run scenarios/benchmarks/scordelis_lo_roof.yaml
#        prints and writes (/static/probe_displacement) the displacement of the free edge's midpoint
# Mesh convergence: --set tube.mesh.axial=… --set tube.mesh.circumferential=… with the supports'
# and the probe's ring at axial/2 (docs/validation.md "Shell benchmarks").
scenario: scordelis_lo_roof
description: "Scordelis-Lo roof under its own weight, 90 per area; reference 0.3024 at the middle of a free edge"
tube:
  length: 50.0
  radius: 25.0
  thickness: 0.25
  axis: [1.0, 0.0, 0.0]
  material: {youngs_modulus: 4.32e8, poisson_ratio: 0.0, density: 360.0}
  mesh: {axial: 16, circumferential: 16, arc: 1.3962634015954636}   # 80°, crown on +Z
  supports:
    - {ring: 0, hold: diaphragm}
    - {ring: 16, hold: diaphragm}
    - {ring: 8, hold: axial}          # mid-length: zero by symmetry
analyses:
  - type: static
    gravity: [0.0, 0.0, -1.0]
    probes:
      - {ring: 8, angle: 0.6981317007977318}   # the free edge at +40°, mid-length
    linear: true
    to: 1.0
    initial_step: 1.0
output:
  file: scordelis_lo_roof.h5
  xdmf: false
