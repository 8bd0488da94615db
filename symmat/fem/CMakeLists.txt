# Sources of symmat/fem: element geometry and stiffness, dof numbering, assembly, nodal weights,
# Dirichlet regions and the CHOLMOD wrapper.
target_sources(symmat PRIVATE
  blas_threads.cc
  cholmod_support.cc
  dof_map.cc
  element_stiffness.cc
  fixed_regions.cc
  nodal_weights.cc
  sparse_cholesky.cc
  stiffness_assembler.cc
  supernodal_factorization.cc
  supernode_tree_split.cc
  tet_geometry.cc
  two_part_cholesky.cc)
