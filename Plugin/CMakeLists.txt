# The ParaView plugin VolumeGraphics, a CMake project of its own.
#
# paraview_add_plugin(<name>) creates a library target called <name>, and the module
# VolumeGraphics::VolumeGraphics owns the target VolumeGraphics in the project that builds it, so
# a plugin named VolumeGraphics cannot live in that project. Here the module is an imported target
# from find_package(VolumeGraphics): the top-level CMakeLists.txt builds this folder with
# ExternalProject_Add against its build tree's package (VolumeGraphics_DIR), and the folder builds
# just as well on its own against an installed VolumeGraphics (-DCMAKE_PREFIX_PATH=<prefix>).
#
# paraview_add_plugin(MODULES VolumeGraphics::VolumeGraphics ...) client-server wraps the
# imported module (a static VolumeGraphicsCS library linked into the plugin and initialised when
# it loads; the module's headers and hierarchy file come from its package) and adds the
# server-manager XML. The module is not declared or built a second time.
cmake_minimum_required(VERSION 3.16)
# Not project(VolumeGraphics): that would set VolumeGraphics_VERSION and friends, which
# find_package(VolumeGraphics) sets too. C is enabled because ParaView's package configuration
# probes MPI and HDF5 with the C compiler.
project(VolumeGraphicsParaView LANGUAGES C CXX)

# The same defaults as the top level (build type, C++17, VG_SANITIZE, which the top level passes
# on so that a sanitized build instruments the plugin as it instruments the module).
include("${CMAKE_CURRENT_SOURCE_DIR}/../cmake/vgProjectDefaults.cmake")

option(BUILD_SHARED_LIBS "Build shared libraries (a ParaView plugin must be shared to be loaded)" ON)
include(GNUInstallDirs)
# By default the libraries land in this build's lib/; the top level passes its own lib/, so that
# the plugin sits in build/lib/paraview-X.Y/plugins/VolumeGraphics/ beside libVolumeGraphics,
# where the build tree's VolumeGraphics_PLUGIN (and ./vg paraview) expect it.
foreach (kind IN ITEMS ARCHIVE LIBRARY)
  if (NOT DEFINED CMAKE_${kind}_OUTPUT_DIRECTORY)
    set(CMAKE_${kind}_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
  endif ()
endforeach ()
if (NOT DEFINED CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
endif ()

find_package(ParaView REQUIRED)
# After ParaView: the package then reuses the VTK targets ParaView's package already imported.
find_package(VolumeGraphics REQUIRED)
if (NOT TARGET VolumeGraphics::VolumeGraphics)
  message(FATAL_ERROR "find_package(VolumeGraphics) gave no VolumeGraphics::VolumeGraphics target")
endif ()
# VTK 9.2's client-server wrapping (vtkModuleWrapClientServer.cmake) hands the wrapper the wrapped
# module's INCLUDE_DIRECTORIES, the property a target builds with, which an imported target lacks:
# the wrapper then finds neither VolumeGraphicsModule.h nor VTK's headers and stops at the export
# macro. Give the imported module the include path its users get (its own and, transitively, its
# dependencies').
set_property(TARGET VolumeGraphics::VolumeGraphics PROPERTY INCLUDE_DIRECTORIES
  "$<TARGET_PROPERTY:VolumeGraphics::VolumeGraphics,INTERFACE_INCLUDE_DIRECTORIES>")
message(STATUS "VolumeGraphics plugin: ParaView ${ParaView_VERSION}, VolumeGraphics ${VolumeGraphics_VERSION} from ${VolumeGraphics_DIR}")

# The plugin's own modules, which depend on ParaView (the VolumeGraphics module must not): the
# "VG Volume" representation (Representation/, on ParaView::RemotingViews, built against the
# imported VolumeGraphics::VolumeGraphics) and the server-manager helpers (ServerManager/: VG
# Classify's initialization). The plugin then wraps them with the imported module (MODULES) and
# declares none again. Installed as the representation always was: libraries in lib/, headers in
# include/VolumeGraphics, CMake files beside the VolumeGraphics package's.
vtk_module_scan(
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/ServerManager/vtk.module"
  REQUEST_MODULES VolumeGraphics::VolumeRepresentation VolumeGraphics::ServerManager
  PROVIDES_MODULES vg_plugin_modules
  HIDE_MODULES_FROM_CACHE ON
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${vg_plugin_modules}
  INSTALL_EXPORT VolumeGraphicsRepresentation
  PACKAGE VolumeGraphicsRepresentation
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/VolumeGraphics"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/VolumeGraphics"
  LIBRARY_NAME_SUFFIX ""
  VERSION "${VolumeGraphics_VERSION}"
  SOVERSION "0"
  TEST_DIRECTORY_NAME "NONE")

# paraview_plugin_build() add_subdirectory()s the folder that holds the scanned paraview.plugin,
# so the plugin lives one level down, in VolumeGraphics/.
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/VolumeGraphics/paraview.plugin"
  PROVIDES_PLUGINS vg_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

# Laid out like ParaView's own plugins (lib/paraview-X.Y/plugins/<name>/<name>.so), in the build
# tree and when installed; the plugin's install RPATH ($ORIGIN/../../..) is that lib/, where the
# VolumeGraphics package installs libVolumeGraphics. The top level passes the same subdirectory it
# records in the package configuration.
if (NOT VG_PLUGIN_SUBDIRECTORY)
  set(VG_PLUGIN_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
endif ()
paraview_plugin_build(
  PLUGINS ${vg_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${VG_PLUGIN_SUBDIRECTORY}"
  PLUGINS_FILE_NAME "VolumeGraphics.plugins.xml")
