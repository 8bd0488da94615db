symmat_add_test(test_energy
  adjoint_gather_test.cc
  asymmetry_energy_test.cc
  asymmetry_residual_test.cc
  regularizer_test.cc
  static_objective_test.cc
  training_forces_test.cc)
