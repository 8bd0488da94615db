symmat_add_test(test_solver
  bounded_lbfgs_test.cc
  compress_training_forces_test.cc
  optimize_stiffness_test.cc
  stiffness_safeguard_test.cc
  training_set_test.cc)
