# Builds the VolumeGraphics::VolumeGraphics targets. Included from the generated module folder
# (see the top-level CMakeLists.txt), so paths are spelled from VG_SOURCE_DIR.
set(vg_filters_classes
  vtkVGMarschnerLobbSource)
list(APPEND vg_filters_classes vtkVGLabelClassifier)
list(APPEND vg_filters_classes vtkVGClassifier)
# Module-private classes: compiled in, neither installed nor wrapped (they may expose the core).
set(vg_private_classes
  "${VG_SOURCE_DIR}/Filters/vtkVGTransferTable"
  "${VG_SOURCE_DIR}/Rendering/vtkVGImageDisplay")
set(vg_rendering_classes
  vtkVGRayCastMapper
  vtkVGReferenceMapper
  vtkVGImageMetrics
  vtkVGSplatMapper)

set(vg_classes)
foreach (cls IN LISTS vg_filters_classes)
  list(APPEND vg_classes "${VG_SOURCE_DIR}/Filters/${cls}")
endforeach ()
foreach (cls IN LISTS vg_rendering_classes)
  list(APPEND vg_classes "${VG_SOURCE_DIR}/Rendering/${cls}")
endforeach ()

# The VTK-free core is compiled in (not linked as the vg_core archive) so that the installed
# package exports one library and no private archive; its file list is vg_core's.
get_target_property(vg_core_files vg_core SOURCES)
list(TRANSFORM vg_core_files PREPEND "${VG_SOURCE_DIR}/Module/")

vtk_module_add_module(VolumeGraphics::VolumeGraphics
  CLASSES ${vg_classes}
  PRIVATE_CLASSES ${vg_private_classes}
  SOURCES ${vg_core_files} "${VG_SOURCE_DIR}/Rendering/vgMapperSupport.cxx"
  PRIVATE_HEADERS
    "${VG_SOURCE_DIR}/Filters/vgDispatchArrays.h"
    "${VG_SOURCE_DIR}/Filters/vgSetters.h"
    "${VG_SOURCE_DIR}/Rendering/vgMapperSupport.h")

vtk_module_include(VolumeGraphics::VolumeGraphics
  PUBLIC
    "$<BUILD_INTERFACE:${VG_SOURCE_DIR}/Filters>"
    "$<BUILD_INTERFACE:${VG_SOURCE_DIR}/Rendering>"
  PRIVATE
    "${VG_SOURCE_DIR}/Module"
    "${GLM_INCLUDE_DIR}")
vtk_module_compile_options(VolumeGraphics::VolumeGraphics PRIVATE -Wall -Wextra)
