# The ParaView plugin. Added by the top-level CMakeLists.txt when the ParaView SDK is found and
# VG_ENABLE_PLUGIN is on.
#
# The plugin wraps the VolumeGraphics::VolumeGraphics module that the top level has already built
# with vtk_module_build(): paraview_add_plugin(MODULES <built module>) runs
# vtk_module_wrap_client_server() on it (a static VolumeGraphicsCS library, linked into the
# plugin and initialised when the plugin loads) and adds the server-manager XML. The module is not
# declared or built a second time (no MODULE_FILES).
#
# paraview_plugin_build() add_subdirectory()s the folder that holds the scanned paraview.plugin,
# so the plugin lives one level down. It is called VolumeGraphicsPlugin because the module's own
# target is already named VolumeGraphics (module VolumeGraphics::VolumeGraphics) and
# paraview_add_plugin() names its library target after the plugin.
# The "VG Volume" representation is a module of its own (it depends on ParaView::RemotingViews,
# which the VolumeGraphics module must not), built here like the top level builds the main module
# and linked against the already-built VolumeGraphics::VolumeGraphics target: the VTK build
# cannot load one module twice, so the plugin wraps both built modules (MODULES) and declares
# neither again.
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  REQUEST_MODULES VolumeGraphics::VolumeRepresentation
  PROVIDES_MODULES vg_representation_modules
  HIDE_MODULES_FROM_CACHE ON
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${vg_representation_modules}
  INSTALL_EXPORT VolumeGraphicsRepresentation
  PACKAGE VolumeGraphicsRepresentation
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/VolumeGraphics"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/VolumeGraphics"
  LIBRARY_NAME_SUFFIX ""
  VERSION "${PROJECT_VERSION}"
  SOVERSION "0"
  TEST_DIRECTORY_NAME "NONE")

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/VolumeGraphicsPlugin/paraview.plugin"
  PROVIDES_PLUGINS vg_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

# Laid out like ParaView's own plugins (lib/paraview-X.Y/plugins/<name>/<name>.so), in the build
# tree and when installed.
set(VG_PLUGIN_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
paraview_plugin_build(
  PLUGINS ${vg_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${VG_PLUGIN_SUBDIRECTORY}"
  PLUGINS_FILE_NAME "VolumeGraphics.plugins.xml")

# For the tests and the driver: the plugin's target (its file: $<TARGET_FILE:${VG_PLUGIN_TARGET}>)
# and the folder that holds it (a PV_PLUGIN_PATH entry).
set(VG_PLUGIN_SUBDIRECTORY "${VG_PLUGIN_SUBDIRECTORY}" PARENT_SCOPE)
set(VG_PLUGIN_TARGET VolumeGraphicsPlugin PARENT_SCOPE)
set(VG_PLUGIN_DIR "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${VG_PLUGIN_SUBDIRECTORY}/VolumeGraphicsPlugin"
  PARENT_SCOPE)
