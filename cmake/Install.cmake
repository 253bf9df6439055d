# `cmake --install build --prefix P`: the headers as P/include/paperfold/core/[room/]*.h and io/*.h, the static
# libraries, the paperfold program, the Python module (P/lib/python3/dist-packages), and P/lib/cmake/paperfold/paperfold-config.cmake exporting
# paperfold::core and paperfold::io (find_package(paperfold REQUIRED)).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(paperfold_core PROPERTIES EXPORT_NAME core)
foreach(room IN LISTS PF_CORE_ROOMS)  # paperfold_core_sheet -> paperfold::core_sheet
  string(REPLACE "paperfold_" "" _export ${room})
  set_target_properties(${room} PROPERTIES EXPORT_NAME ${_export})
endforeach()
set_target_properties(paperfold_io PROPERTIES EXPORT_NAME io)
set_target_properties(paperfold_assets PROPERTIES EXPORT_NAME assets)
add_library(paperfold::core ALIAS paperfold_core)
add_library(paperfold::io ALIAS paperfold_io)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/core/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/paperfold/core
        FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/io/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/paperfold/io
        FILES_MATCHING PATTERN "*.h")
# The pf_* targets are the Debian packages' targets with SYSTEM includes; they travel with the export
# and the config file finds the packages again.
install(TARGETS paperfold_core ${PF_CORE_ROOMS} paperfold_io paperfold_assets pf_eigen pf_cgal pf_json pf_stb pf_tinygltf pf_pugixml
        EXPORT paperfold-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS paperfold RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(PAPERFOLD_BUILD_PYTHON)  # Debian's python3 looks in P/lib/python3/dist-packages for P = /usr/local
  install(TARGETS paperfold_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
endif()
install(EXPORT paperfold-targets NAMESPACE paperfold:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/paperfold)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/paperfold-config.cmake.in
  ${PROJECT_BINARY_DIR}/paperfold-config.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/paperfold)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/paperfold-config-version.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/paperfold-config.cmake ${PROJECT_BINARY_DIR}/paperfold-config-version.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/paperfold)
