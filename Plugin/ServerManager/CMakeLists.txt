# The plugin's server-manager helpers, built by Plugin/CMakeLists.txt with vtk_module_build() and
# client-server wrapped by paraview_add_plugin(MODULES ...): ParaView instantiates the XML's
# <InitializationHelper class="..."/> by name, through the wrapping.
set(classes
  vtkVGClassifyInitializationHelper)

vtk_module_add_module(VolumeGraphics::ServerManager
  CLASSES ${classes})

vtk_module_compile_options(VolumeGraphics::ServerManager PRIVATE -Wall -Wextra)
