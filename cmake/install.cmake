include(CMakePackageConfigHelpers)

install(TARGETS mrtt mrtt_core mrtt_format mrtt_report EXPORT mrttTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/mrtt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT mrttTargets NAMESPACE mrtt:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mrtt)

configure_package_config_file(cmake/mrttConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mrttConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mrtt)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mrttConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mrttConfig.cmake ${PROJECT_BINARY_DIR}/mrttConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mrtt)
