# cmake --install: the programs, the library API and the CMake package
# (find_package(sdfc CONFIG) → sdfc::compiler, sdfc::sdfc, sdfc_add_scene()).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SDFC_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/sdfc")
set_target_properties(sdfc_compiler PROPERTIES EXPORT_NAME compiler)
set_target_properties(sdfc PROPERTIES EXPORT_NAME sdfc)
# The library's stages, as the static libraries it links.
set_target_properties(sdfc_ir PROPERTIES EXPORT_NAME ir)
set_target_properties(sdfc_shader_files PROPERTIES EXPORT_NAME shader_files)

install(TARGETS sdfc sdfc_compiler sdfc_ir sdfc_shader_files
        EXPORT sdfcTargets
        RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(TARGETS sdfr RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
if(TARGET sdfview)
  install(TARGETS sdfview RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()
install(FILES "${PROJECT_SOURCE_DIR}/include/sdfc/sdfc.h" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/sdfc")
install(FILES "${PROJECT_SOURCE_DIR}/schemas/reflection.schema.json" "${PROJECT_SOURCE_DIR}/schemas/diagnostics.schema.json"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/sdfc/schemas")
install(FILES "${PROJECT_SOURCE_DIR}/editors/sdf.tmLanguage.json" DESTINATION "${CMAKE_INSTALL_DATADIR}/sdfc/editors")

install(EXPORT sdfcTargets NAMESPACE sdfc:: DESTINATION "${SDFC_CMAKE_DIR}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/sdfcConfig.cmake.in" "${PROJECT_BINARY_DIR}/sdfcConfig.cmake"
                              INSTALL_DESTINATION "${SDFC_CMAKE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/sdfcConfigVersion.cmake" COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/sdfcConfig.cmake" "${PROJECT_BINARY_DIR}/sdfcConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/SdfcAddScene.cmake"
        DESTINATION "${SDFC_CMAKE_DIR}")

# The same names inside this build, so sdfc_add_scene() is tested here too.
add_executable(sdfc::sdfc ALIAS sdfc)
add_library(sdfc::compiler ALIAS sdfc_compiler)
include("${PROJECT_SOURCE_DIR}/cmake/SdfcAddScene.cmake")
