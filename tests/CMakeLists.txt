# GoogleTest suite. symmat_add_test(NAME SOURCES...) builds one test binary and registers each
# of its tests with ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

set(SYMMAT_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/tests/data)
set(SYMMAT_SCENES_DIR ${PROJECT_SOURCE_DIR}/scenes)

function(symmat_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE symmat::symmat symmat_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SYMMAT_TEST_DATA_DIR="${SYMMAT_TEST_DATA_DIR}" SYMMAT_SCENES_DIR="${SYMMAT_SCENES_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(support)
foreach(module mesh io fem symmetry energy solver scene dynamics examples robustness cli install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
