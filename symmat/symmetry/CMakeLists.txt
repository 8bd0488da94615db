# Sources of symmat/symmetry: groups, the fundamental domain, point location, the operator S,
# symmetric loads and asymmetry metrics.
target_sources(symmat PRIVATE
  asymmetry_metrics.cc
  asymmetry_operator.cc
  builtin_groups.cc
  fundamental_domain.cc
  load_resultant.cc
  mesh_size_contrast.cc
  parse_symmetry.cc
  point_locator.cc
  symmetric_loads.cc
  symmetry_group.cc)
