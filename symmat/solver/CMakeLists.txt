# Sources of symmat/solver: bounded minimizers and the static optimization driver.
target_sources(symmat PRIVATE
  bounded_lbfgs.cc
  compress_training_forces.cc
  left_out_directions.cc
  optimize_stiffness.cc
  stiffness_safeguard.cc
  training_set.cc)
