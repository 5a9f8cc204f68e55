# The "VG Volume" representation's module, built by Plugin/CMakeLists.txt with
# vtk_module_build() against the imported VolumeGraphics::VolumeGraphics and client-server
# wrapped by paraview_add_plugin(MODULES ...).
set(classes
  vtkVGVolumeRepresentation)

vtk_module_add_module(VolumeGraphics::VolumeRepresentation
  CLASSES ${classes})

vtk_module_compile_options(VolumeGraphics::VolumeRepresentation PRIVATE -Wall -Wextra)
