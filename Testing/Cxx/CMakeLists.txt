# C++ tests of the VTK module. Each executable is a plain main() that returns non-zero on
# failure; image tests compare with baselines in Testing/Data/Baseline through vtkTesting
# ("-V baseline -T tempdir"), and a missing baseline fails (never NOT_RUN).

function (vg_add_test_executable name)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE
    VolumeGraphics::VolumeGraphics
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::ImagingCore
    VTK::RenderingCore VTK::RenderingVolume VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
    VTK::TestingRendering VTK::IOImage VTK::InteractionStyle)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  vtk_module_autoinit(TARGETS ${name} MODULES
    VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
endfunction ()

# vg_add_test(<ctest name> <executable> LABELS <labels> [BASELINE <png>] [ARGS <args>...])
function (vg_add_test test_name exe)
  cmake_parse_arguments(arg "" "BASELINE" "LABELS;ARGS" ${ARGN})
  set(command $<TARGET_FILE:${exe}> ${arg_ARGS})
  if (arg_BASELINE)
    list(APPEND command -V "${VG_BASELINE_DIR}/${arg_BASELINE}" -T "${VG_TEST_TEMP_DIR}")
  endif ()
  add_test(NAME ${test_name} COMMAND ${command})
  set_tests_properties(${test_name} PROPERTIES LABELS "${arg_LABELS}" TIMEOUT 600)
endfunction ()

vg_add_test_executable(TestVGMarschnerLobbSource)
vg_add_test(VG.MarschnerLobbSource TestVGMarschnerLobbSource LABELS "filters;sanitize")

vg_add_test_executable(TestVGRayCastMapperSlice)
foreach (projection IN ITEMS ortho persp)
  foreach (interpolation IN ITEMS nearest linear)
    vg_add_test(VG.RayCastSlice.${projection}.${interpolation} TestVGRayCastMapperSlice
      LABELS "rendering;sanitize"
      BASELINE "RayCastSlice_${projection}_${interpolation}.png"
      ARGS ${projection} ${interpolation})
  endforeach ()
endforeach ()

vg_add_test_executable(TestVGCrossCheckFixedPoint)
foreach (projection IN ITEMS ortho persp)
  vg_add_test(VG.CrossCheck.FixedPoint.${projection} TestVGCrossCheckFixedPoint
    LABELS "rendering;render;crosscheck"
    BASELINE "CrossCheckFixedPoint_${projection}.png"
    ARGS ${projection})
endforeach ()

vg_add_test_executable(TestVGRayCastMapperBadInput)
vg_add_test(VG.RayCastBadInput TestVGRayCastMapperBadInput LABELS "rendering;sanitize")

vg_add_test_executable(TestVGRayCastMapperAnalytic)
vg_add_test(VG.RayCastAnalytic TestVGRayCastMapperAnalytic LABELS "rendering;sanitize")

vg_add_test_executable(TestVGRayCastMapperIsosurface)
vg_add_test(VG.RayCastIsosurface TestVGRayCastMapperIsosurface LABELS "rendering;sanitize")

vg_add_test_executable(TestVGCrossCheckModes)
foreach (mode IN ITEMS mip minip shaded shadedgpu iso average additive)
  foreach (projection IN ITEMS ortho persp)
    # shadedgpu renders the shaded scene again, against the GPU mapper: same baseline.
    string(REPLACE "shadedgpu" "shaded" baseline_mode "${mode}")
    vg_add_test(VG.CrossCheck.${mode}.${projection} TestVGCrossCheckModes
      LABELS "rendering;render;crosscheck"
      BASELINE "RayCast_${baseline_mode}_${projection}.png"
      ARGS ${mode} ${projection})
  endforeach ()
endforeach ()
