# Sources of symmat/dynamics.
target_sources(symmat PRIVATE
  acceleration_report.cc
  corotational.cc
  eigenfrequencies.cc
  implicit_euler.cc
  markers.cc
  mass_material_io.cc
  mass_objective.cc
  mass_parameterization.cc
  optimize_mass.cc
  rest_acceleration.cc
  scenario.cc)
