spinflate_test(test_core
  SOURCES test_quadrature.cpp test_shape_functions.cpp test_shell_invariants.cpp test_shell_derivatives.cpp
          test_patch.cpp test_tube_mesh.cpp test_assembly.cpp test_constraints.cpp test_rotating_frame.cpp
          test_klu_lu.cpp test_sparse_lu.cpp test_external_loads.cpp test_imperfection.cpp test_node_amd_ordering.cpp
  LIBS spinflate_core spinflate_linalg)
spinflate_test(test_membrane_stress
  SOURCES test_membrane_stress.cpp
  LIBS spinflate_core)
