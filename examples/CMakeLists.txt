# gflags-driven example binaries; they land in build/bin/.
add_library(symmat_cli STATIC cli/scene_flags.cc cli/report.cc cli/mass_step.cc)
target_link_libraries(symmat_cli PUBLIC symmat::symmat gflags nlohmann_json::nlohmann_json)
target_include_directories(symmat_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(symmat_cli PRIVATE
  SYMMAT_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/scenes/cuboid_5k.json")

foreach(example symmat_eval symmat_optimize symmat_simulate)
  add_executable(${example} ${example}.cc)
  target_link_libraries(${example} PRIVATE symmat_cli)
endforeach()

# A user-defined symmetry group through the C++ API.
add_executable(custom_symmetry_group custom_symmetry_group.cc)
target_link_libraries(custom_symmetry_group PRIVATE symmat::symmat gflags)
target_compile_definitions(custom_symmetry_group PRIVATE SYMMAT_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
