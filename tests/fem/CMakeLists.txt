symmat_add_test(test_fem
  blas_threads_test.cc
  cantilever_test.cc
  dof_map_test.cc
  element_stiffness_test.cc
  fixed_regions_test.cc
  nodal_weights_test.cc
  sparse_cholesky_test.cc
  stiffness_assembler_test.cc
  supernodal_factorization_test.cc
  supernode_tree_split_test.cc
  tet_geometry_test.cc
  two_part_cholesky_test.cc)
# sparse_cholesky_test.cc checks that the caller's OpenMP settings survive a CHOLMOD call;
# supernodal_factorization_test.cc compares with CHOLMOD's own factorization.
target_link_libraries(test_fem PRIVATE OpenMP::OpenMP_CXX symmat_third_party::cholmod)
