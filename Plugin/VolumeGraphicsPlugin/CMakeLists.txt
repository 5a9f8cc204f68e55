# MODULES names the already-built module: paraview_add_plugin() client-server wraps it and links
# the wrapping and the module into the plugin. VolumeGraphics.xml declares the proxies.
paraview_add_plugin(VolumeGraphicsPlugin
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES VolumeGraphics::VolumeGraphics
  SERVER_MANAGER_XML VolumeGraphics.xml)
