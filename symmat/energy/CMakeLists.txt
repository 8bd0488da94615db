# Sources of symmat/energy: training forces, the asymmetry energy with its adjoint gradient, the
# regularizer, and their Ceres forms.
target_sources(symmat PRIVATE
  adjoint_gather.cc
  growth_hinge.cc
  asymmetry_energy.cc
  asymmetry_residual.cc
  regularizer.cc
  static_objective.cc
  training_forces.cc)
