# Numerical hard cases of the whole pipeline (issue 7): slivers, nu = 0.49, graded meshes, bounds,
# images outside the mesh, samples on planes and axes, 5-fold rotation, few supports, units.
symmat_add_test(test_robustness robustness_test.cc)
