# The symmat library: one target, symmat::symmat. Each module folder lists its own sources.
add_library(symmat)
add_library(symmat::symmat ALIAS symmat)

target_include_directories(symmat PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include>)
target_compile_options(symmat PRIVATE -Wall -Wextra)
target_link_libraries(symmat
  PUBLIC symmat_third_party::blas_first Eigen3::Eigen Ceres::ceres glog::glog
  PRIVATE symmat_third_party::cholmod symmat_third_party::lapack symmat_third_party::lbfgsb
          OpenMP::OpenMP_CXX
          nlohmann_json::nlohmann_json Spectra::Spectra)

foreach(module mesh io fem symmetry energy solver scene dynamics)
  add_subdirectory(${module})
endforeach()

include(GNUInstallDirs)
install(TARGETS symmat EXPORT symmatTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/symmat
  FILES_MATCHING PATTERN "*.h" PATTERN "internal" EXCLUDE)
install(EXPORT symmatTargets NAMESPACE symmat:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/symmat)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/symmatConfig.cmake.in
  ${PROJECT_BINARY_DIR}/symmatConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/symmat)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/symmatConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/symmatConfig.cmake ${PROJECT_BINARY_DIR}/symmatConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/symmat)
# The imported targets of the system packages, which the static library's link interface names.
install(FILES ${PROJECT_SOURCE_DIR}/third_party/dependencies.cmake RENAME symmatDependencies.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/symmat)
