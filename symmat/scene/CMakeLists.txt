# Sources of symmat/scene: scene files and the per-scene static setup.
target_sources(symmat PRIVATE
  compare_with_reference.cc
  evaluate_loads.cc
  loads_on_free_dofs.cc
  point_constraints.cc
  scene_config.cc
  static_setup.cc
  static_solver.cc)
