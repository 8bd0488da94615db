symmat_add_test(test_dynamics
  corotational_test.cc
  implicit_euler_test.cc
  mass_objective_test.cc)
