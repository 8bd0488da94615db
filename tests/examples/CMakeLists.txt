# The example programs, run as smoke tests when they are built (SYMMAT_BUILD_EXAMPLES): each must
# finish with exit code 0 on a committed scene.
if(TARGET custom_symmetry_group)
  add_test(NAME Examples.CustomSymmetryGroupOptimizesTheCuboid
           COMMAND custom_symmetry_group --mesh=${SYMMAT_SCENES_DIR}/cuboid_1k.msh --max_iterations=20)
  set_tests_properties(Examples.CustomSymmetryGroupOptimizesTheCuboid PROPERTIES TIMEOUT 120)
endif()
