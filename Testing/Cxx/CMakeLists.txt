# C++ tests of the VTK module. Each executable is a plain main() that returns non-zero on
# failure; image tests compare with baselines in Testing/Data/Baseline through vtkTesting
# ("-V baseline -T tempdir"), and a missing baseline fails (never NOT_RUN).

function (vg_add_test_executable name)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE
    VolumeGraphics::VolumeGraphics
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem
    VTK::ImagingCore VTK::RenderingCore VTK::RenderingVolume VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
    VTK::TestingRendering VTK::IOImage VTK::InteractionStyle)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
    "${CMAKE_SOURCE_DIR}/Examples/Cxx") # vgExampleUtilities.h, vgVTKMappers.h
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

# Every mapper's window shows the pixels its RenderToImage computes (viewports, sizes, cameras,
# backgrounds, opaque geometry).
vg_add_test_executable(TestVGWindowDisplay)
target_link_libraries(TestVGWindowDisplay PRIVATE VTK::FiltersSources)
vg_add_test(VG.WindowDisplay TestVGWindowDisplay LABELS "rendering;render")

vg_add_test_executable(TestVGRayCastMapperBadInput)
vg_add_test(VG.RayCastBadInput TestVGRayCastMapperBadInput LABELS "rendering;sanitize")

vg_add_test_executable(TestVGRayCastMapperAnalytic)
vg_add_test(VG.RayCastAnalytic TestVGRayCastMapperAnalytic LABELS "rendering;sanitize")

# vtkVGLabelClassifier: every integer type against VTK's indexed lookup, bad input; the AAL atlas.
set(VG_AAL_LABEL_MAP "/usr/share/mricron/templates/aal.nii.gz" CACHE FILEPATH
  "mricron's AAL label atlas (Debian package mricron-data), used by the label-map tests")
vg_add_test_executable(TestVGLabelClassifier)
vg_add_test(VG.LabelClassifier TestVGLabelClassifier LABELS "filters;sanitize")
vg_add_test_executable(TestVGLabelClassifierAAL)
vg_add_test(VG.LabelClassifier.AAL TestVGLabelClassifierAAL LABELS "filters;sanitize"
  ARGS "${VG_AAL_LABEL_MAP}")
# The classified atlas through VTK's fixed-point mapper (IndependentComponents off), baseline.
vg_add_test_executable(TestVGLabelMapFixedPoint)
vg_add_test(VG.LabelMap.FixedPoint TestVGLabelMapFixedPoint
  LABELS "filters;render;crosscheck"
  BASELINE "LabelMapFixedPoint.png"
  ARGS "${VG_AAL_LABEL_MAP}")

# vtkVGClassifier and vtkVGTransferTable, the transfer-function table it shares with the mappers
# (a module-private class: its tests see the core's headers too).
foreach (test IN ITEMS TestVGTransferTable TestVGClassifier TestVGClassifierGradient
    TestVGClassifierBadInput)
  vg_add_test_executable(${test})
  target_include_directories(${test} PRIVATE
    $<TARGET_PROPERTY:vg_core,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(${test} PRIVATE VTK::CommonSystem)
endforeach ()
vg_add_test(VG.TransferTable TestVGTransferTable LABELS "filters;sanitize")
vg_add_test(VG.Classifier TestVGClassifier LABELS "filters;sanitize")
vg_add_test(VG.ClassifierGradient TestVGClassifierGradient LABELS "filters;sanitize")
vg_add_test(VG.ClassifierBadInput TestVGClassifierBadInput LABELS "filters;sanitize")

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

vg_add_test_executable(TestVGRayCastMapperClipping)
target_link_libraries(TestVGRayCastMapperClipping PRIVATE VTK::FiltersSources)
vg_add_test(VG.RayCastClipping TestVGRayCastMapperClipping LABELS "rendering;render")

vg_add_test_executable(TestVGRayCastMapperRGBA)
vg_add_test(VG.RayCastRGBA TestVGRayCastMapperRGBA LABELS "rendering;sanitize")

# The reference renderer (converged ground truth of the benchmark) and the image metrics.
vg_add_test_executable(TestVGReferenceMapper)
vg_add_test(VG.ReferenceMapper TestVGReferenceMapper LABELS "rendering;sanitize")
# vtkVGSplatMapper: analytic checks (single-voxel mass, X-ray of a block against the ray caster
# within the kernel's ripple, voxel-list rebuilds, threads, opaque skipping) see the core's kernel.
vg_add_test_executable(TestVGSplatMapperAnalytic)
target_include_directories(TestVGSplatMapperAnalytic PRIVATE
  $<TARGET_PROPERTY:vg_core,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(TestVGSplatMapperAnalytic PRIVATE vg_core)
vg_add_test(VG.SplatAnalytic TestVGSplatMapperAnalytic LABELS "rendering;sanitize")

# Splatter regression images: every splat mode x projection x blend mode, each with a measured
# bound against vtkVGRayCastMapper on the same scene (see the test's comment).
vg_add_test_executable(TestVGSplatMapperModes)
foreach (mode IN ITEMS ewa axis image)
  foreach (projection IN ITEMS ortho persp)
    foreach (blend IN ITEMS composite additive mip average)
      vg_add_test(VG.Splat.${mode}.${projection}.${blend} TestVGSplatMapperModes
        LABELS "rendering;sanitize"
        BASELINE "Splat_${mode}_${projection}_${blend}.png"
        ARGS ${mode} ${projection} ${blend})
    endforeach ()
  endforeach ()
endforeach ()

vg_add_test_executable(TestVGSplatMapperBadInput)
vg_add_test(VG.SplatBadInput TestVGSplatMapperBadInput LABELS "rendering;sanitize")

# Popping across the major-axis switch: axis-aligned sheets jump, image-aligned sheets do not.
vg_add_test_executable(TestVGSplatMapperPopping)
vg_add_test(VG.SplatPopping TestVGSplatMapperPopping LABELS "rendering;sanitize")

# More than 2^31 voxels (2.2 GB): 64-bit indexing of samples and space-leaping blocks.
vg_add_test_executable(TestVGRayCastMapperLarge)
vg_add_test(VG.RayCastLarge TestVGRayCastMapperLarge LABELS "rendering;large")
set_tests_properties(VG.RayCastLarge PROPERTIES SKIP_RETURN_CODE 77)

# The splatter against vtkFixedPointVolumeRayCastMapper on the same scene (a window for VTK's).
vg_add_test_executable(TestVGSplatCrossCheckFixedPoint)
foreach (mode IN ITEMS ewa axis image)
  foreach (projection IN ITEMS ortho persp)
    vg_add_test(VG.Splat.CrossCheck.FixedPoint.${mode}.${projection} TestVGSplatCrossCheckFixedPoint
      LABELS "rendering;render;crosscheck" ARGS ${mode} ${projection})
  endforeach ()
endforeach ()

# Soak: many frames of random changes in one process (memory flat, no errors, the last image
# equal to a fresh render). ctest runs VG_SOAK_FRAMES frames; `TestVGSoak 10000` is the full run.
set(VG_SOAK_FRAMES 1500 CACHE STRING "Frames the VG.Soak ctest renders")
vg_add_test_executable(TestVGSoak)
vg_add_test(VG.Soak TestVGSoak LABELS "rendering;render;soak" ARGS ${VG_SOAK_FRAMES})
