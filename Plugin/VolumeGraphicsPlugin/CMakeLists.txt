# MODULES names the already-built modules (Plugin/CMakeLists.txt builds the representation's):
# paraview_add_plugin() client-server wraps them and links the wrapping and the modules into the
# plugin. VolumeGraphics.xml declares the proxies.
paraview_add_plugin(VolumeGraphicsPlugin
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES VolumeGraphics::VolumeGraphics VolumeGraphics::VolumeRepresentation
  SERVER_MANAGER_XML VolumeGraphics.xml)
