# The "VG Volume" representation's module, built by Plugin/CMakeLists.txt with
# vtk_module_build() and client-server wrapped by paraview_add_plugin(MODULES ...).
set(classes
  vtkVGVolumeRepresentation)

vtk_module_add_module(VolumeGraphics::VolumeRepresentation
  CLASSES ${classes})

# The splat technique lights up once the splatter (Rendering/vtkVGSplatMapper) is part of the
# VolumeGraphics module; until then Technique "Splat" falls back to the ray caster with a warning.
if (EXISTS "${VG_SOURCE_DIR}/Rendering/vtkVGSplatMapper.h")
  vtk_module_definitions(VolumeGraphics::VolumeRepresentation PRIVATE VG_HAVE_SPLAT_MAPPER=1)
endif ()
vtk_module_compile_options(VolumeGraphics::VolumeRepresentation PRIVATE -Wall -Wextra)
