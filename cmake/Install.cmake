# The installed package: `cmake --install build --prefix P`, then in a game
#   find_package(Plume 0.2 REQUIRED)                      Plume::engine
#   find_package(Plume 0.2 REQUIRED COMPONENTS render)    and Plume::render
# Installed: the public headers (include/plume/, the only headers a user may include), the
# static libraries, the plume program when it is built, and lib/cmake/Plume/. The accuracy
# study is Plume's own tool and stays out.
include(CMakePackageConfigHelpers)
set(plume_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/Plume)

install(DIRECTORY include/plume TYPE INCLUDE)
# One export set per component, so that a game asking for the engine alone loads no
# render target and needs neither libpng nor OSMesa found.
install(TARGETS plume_engine EXPORT PlumeEngineTargets ARCHIVE)
install(EXPORT PlumeEngineTargets NAMESPACE Plume:: DESTINATION ${plume_cmake_dir})
if(plume_with_render)
  install(TARGETS plume_render EXPORT PlumeRenderTargets ARCHIVE)
  install(EXPORT PlumeRenderTargets NAMESPACE Plume:: DESTINATION ${plume_cmake_dir})
  install(FILES cmake/FindOSMesa.cmake DESTINATION ${plume_cmake_dir})
endif()
if(plume_with_cli)
  install(TARGETS plume RUNTIME)
endif()

configure_package_config_file(cmake/PlumeConfig.cmake.in ${PROJECT_BINARY_DIR}/PlumeConfig.cmake
  INSTALL_DESTINATION ${plume_cmake_dir})
# Before 1.0 a minor version may break the API, so 0.2 is accepted for 0.2.x only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/PlumeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/PlumeConfig.cmake ${PROJECT_BINARY_DIR}/PlumeConfigVersion.cmake
  DESTINATION ${plume_cmake_dir})
