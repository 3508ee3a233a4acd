// Scenario text of the seed's rigid–flexible structure (hub, 3 m tube, cube), for tests and
// benchmarks that vary the hub support and the mesh.
#pragma once

#include <string>

namespace spinflate::testing {

inline std::string structure_yaml(const std::string& hub_support, int axial, int circ) {
  return "scenario: structure\n"
         "bodies:\n"
         "  - {name: hub, shape: hexagonal_prism, mass: 20.0, side: 0.35, height: 1.8, centroid: [0, 0, 0],\n"
         "     support: " + hub_support + "}\n"
         "  - {name: sub, shape: box, mass: 5.0, edges: [0.4, 0.4, 0.4], centroid: [3.503109, 0, 0]}\n"
         "tube:\n"
         "  length: 3.0\n  radius: 0.05\n  thickness: 1.0e-3\n  origin: [0.303109, 0, 0]\n"
         "  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0}\n"
         "  mesh: {axial: " + std::to_string(axial) + ", circumferential: " + std::to_string(circ) + "}\n"
         "  ends: {root: hub, tip: sub}\n"
         "analyses: [{type: modal}]\n";
}

}  // namespace spinflate::testing
