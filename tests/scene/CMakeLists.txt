symmat_add_test(test_scene
  scene_config_test.cc
  point_constraints_test.cc
  static_setup_test.cc
  static_solver_test.cc
  compare_with_reference_test.cc
  evaluate_loads_test.cc
  loads_on_free_dofs_test.cc)
