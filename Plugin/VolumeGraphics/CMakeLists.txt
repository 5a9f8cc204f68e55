# MODULES names the already-built modules (the imported VolumeGraphics::VolumeGraphics and the
# plugin's own two, built by Plugin/CMakeLists.txt): paraview_add_plugin() client-server wraps
# them and links the wrapping and the modules into the plugin. VolumeGraphics.xml declares the
# proxies.
paraview_add_plugin(VolumeGraphics
  REQUIRED_ON_SERVER
  VERSION "${VolumeGraphics_VERSION}"
  MODULES
    VolumeGraphics::VolumeGraphics
    VolumeGraphics::VolumeRepresentation
    VolumeGraphics::ServerManager
  SERVER_MANAGER_XML VolumeGraphics.xml)
