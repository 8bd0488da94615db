# Installs symmat into a scratch prefix and builds a small program against it with
# find_package(symmat): the exported targets and the dependency glue must be complete.
add_test(NAME install.FindPackageConsumerBuildsAndRuns
  COMMAND ${CMAKE_COMMAND}
    -DSYMMAT_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DSCRATCH_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(install.FindPackageConsumerBuildsAndRuns PROPERTIES TIMEOUT 300)
