# Helpers shared by the tests: small meshes built in code, finite differences.
add_library(symmat_test_support STATIC test_meshes.cc)
target_link_libraries(symmat_test_support PUBLIC symmat::symmat)
