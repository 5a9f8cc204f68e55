# A downstream application: finds the installed VolumeGraphics package and links its module.
# Configure with -DCMAKE_PREFIX_PATH=<VolumeGraphics install prefix>.
cmake_minimum_required(VERSION 3.16)
project(VolumeGraphicsConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(VolumeGraphics REQUIRED)
# The consumer's own VTK needs (the package already found VTK's core components).
find_package(VTK REQUIRED COMPONENTS IOImage RenderingOpenGL2 RenderingVolumeOpenGL2
  HINTS "${VTK_DIR}")

add_executable(vgConsumer vgConsumer.cxx)
target_link_libraries(vgConsumer PRIVATE VolumeGraphics::VolumeGraphics VTK::IOImage
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS vgConsumer MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
