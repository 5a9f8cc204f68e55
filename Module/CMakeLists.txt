# vg_core: the VTK-free numeric core of VolumeGraphics (plain C++17 + GLM).
# Included with add_subdirectory(Module) from a project that has already enabled C and CXX;
# it deliberately neither calls project() nor looks for VTK.

find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)

# Every source and header of the core, so that IDEs and installs see them all.
add_library(vg_core STATIC
  vgBlendMode.h
  vgBlockGrid.h
  vgCompositing.h
  vgImageMetrics.cxx
  vgImageMetrics.h
  vgRGBARayCaster.h
  vgRayBox.h
  vgRayCastSettings.h
  vgRayCaster.h
  vgRayCasterClassify.h
  vgRayCasterComposite.h
  vgRayCasterCore.h
  vgRayCasterExtremum.h
  vgRayCasterIntegrate.h
  vgRayCasterIsosurface.h
  vgRayContext.h
  vgRayGeneration.cxx
  vgRayGeneration.h
  vgRayGeometry.h
  vgReferenceIntegrator.h
  vgShading.h
  vgSplatKernel.cxx
  vgSplatKernel.h
  vgSplatter.cxx
  vgSplatter.h
  vgTileEntry.cxx
  vgTileEntry.h
  vgTransferTable.cxx
  vgTransferTable.h
  vgTypes.h
  vgTrilinear.h
  vgVolumeSampler.h
  vgWorkBounds.h)

set_target_properties(vg_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(vg_core PUBLIC cxx_std_17)
target_include_directories(vg_core PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}"
  "${GLM_INCLUDE_DIR}")

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(vg_core PRIVATE -Wall -Wextra)
endif()
