# Helpers shared by the tests: small meshes built in code, stiffness matrices of them.
add_library(symmat_test_support STATIC test_meshes.cc test_stiffness.cc)
target_link_libraries(symmat_test_support PUBLIC symmat::symmat)
