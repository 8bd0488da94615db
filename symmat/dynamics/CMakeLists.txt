# Sources of symmat/dynamics.
target_sources(symmat PRIVATE)
