# Programs built with the project. vgDemo is the main job of `./vg demo`.
add_executable(vgDemo Cxx/vgDemo.cxx)
target_link_libraries(vgDemo PRIVATE
  VolumeGraphics::VolumeGraphics
  VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::IOImage VTK::ImagingCore VTK::RenderingCore
  VTK::RenderingVolume VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
target_compile_options(vgDemo PRIVATE -Wall -Wextra)
vtk_module_autoinit(TARGETS vgDemo MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

# vgSpeed: the ray caster against VTK's CPU and GPU mappers, same scenes, one run (./vg speed).
add_executable(vgSpeed Cxx/vgSpeed.cxx)
target_link_libraries(vgSpeed PRIVATE
  VolumeGraphics::VolumeGraphics
  VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::IOImage VTK::ImagingCore
  VTK::RenderingCore VTK::RenderingVolume VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
target_compile_options(vgSpeed PRIVATE -Wall -Wextra)
vtk_module_autoinit(TARGETS vgSpeed MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

# Examples/Python/ (ParaView pipeline scripts) are run as tests by Testing/Python/CMakeLists.txt.
# vgRender: the command-line renderer behind `./vg render` (RenderToImage: no window needed).
# VTK's bundled jsoncpp reads ParaView's colour-map preset JSON.
find_package(VTK REQUIRED COMPONENTS jsoncpp IOXML IOImage)
find_package(Threads REQUIRED)
add_executable(vgRender Cxx/vgRender.cxx Cxx/vgRenderOptions.cxx Cxx/vgRenderPresets.cxx
  Cxx/vgRenderVolume.cxx)
target_link_libraries(vgRender PRIVATE
  VolumeGraphics::VolumeGraphics
  VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::IOImage VTK::IOXML VTK::jsoncpp
  VTK::RenderingCore VTK::RenderingVolume Threads::Threads)
target_compile_options(vgRender PRIVATE -Wall -Wextra)
