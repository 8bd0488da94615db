# Sources of symmat/solver: bounded minimizers and the static optimization driver.
target_sources(symmat PRIVATE
  bounded_lbfgs.cc
  optimize_stiffness.cc)
