# Sources of symmat/mesh.
target_sources(symmat PRIVATE
  boundary_surface.cc
  validate_mesh.cc)
