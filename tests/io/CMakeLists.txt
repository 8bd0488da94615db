# Tests of symmat/io: round trips in every format, malformed inputs, atomic output.
symmat_add_test(test_io
  atomic_file_test.cc
  read_gmsh_test.cc
  read_medit_test.cc
  read_mesh_test.cc
  read_tetgen_test.cc
  text_scanner_test.cc
  vtu_test.cc)
