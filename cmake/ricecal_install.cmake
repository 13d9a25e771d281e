# Install and export: `cmake --install build/release --prefix P` puts the
# engine's library and public headers under P, and an outside project does
#   find_package(ricecal REQUIRED)          # with CMAKE_PREFIX_PATH=P
#   target_link_libraries(app PRIVATE ricecal::core)
# (core/examples/CMakeLists.txt; checked by scripts/check-install.sh).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set_target_properties(ricecal_core PROPERTIES EXPORT_NAME core)
set_target_properties(ricecal_base PROPERTIES EXPORT_NAME base)
set_target_properties(ricecal_options PROPERTIES EXPORT_NAME options)
install(TARGETS ricecal_core ricecal_base ricecal_options EXPORT ricecalTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# public headers: core/ and core/models/ (the laws a caller may read or test), base/
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/core
        FILES_MATCHING PATTERN "*.hpp" PATTERN "detail" EXCLUDE PATTERN "bench" EXCLUDE PATTERN "examples" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/base/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/base FILES_MATCHING PATTERN "*.hpp")
install(EXPORT ricecalTargets NAMESPACE ricecal:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ricecal)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ricecalConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/ricecalConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ricecal)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ricecalConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ricecalConfig.cmake ${PROJECT_BINARY_DIR}/ricecalConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ricecal)
