# Tests of symmat/mesh: validation and boundary extraction.
symmat_add_test(test_mesh
  boundary_surface_test.cc
  validate_mesh_test.cc)
