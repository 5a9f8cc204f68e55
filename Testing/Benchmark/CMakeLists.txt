# Benchmarks: built with the tests, run by hand (they print figures and are not ctest tests).
#   build/bin/vgClassifierBenchmark [ch2.nii.gz] [--size N] [--runs R]

add_executable(vgClassifierBenchmark vgClassifierBenchmark.cxx)
target_link_libraries(vgClassifierBenchmark PRIVATE
  VolumeGraphics::VolumeGraphics VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::CommonSystem VTK::RenderingCore VTK::IOImage)
target_include_directories(vgClassifierBenchmark PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Cxx"
  "${CMAKE_SOURCE_DIR}/Examples/Cxx")
target_compile_options(vgClassifierBenchmark PRIVATE -Wall -Wextra)

# vgBench: speed against error for every technique and VTK's mappers (./vg bench [--quick]),
# and this machine's ceiling (vgCeiling.cxx: Google Highway, every attainable x86 target
# compiled and chosen at run time; ./vg bench --ceiling).
find_package(hwy CONFIG REQUIRED)
add_executable(vgBench vgBench.cxx vgBenchMeasure.cxx vgBenchReference.cxx vgBenchReport.cxx
  vgBenchResults.cxx vgBenchRunner.cxx vgBenchScenes.cxx vgCeiling.cxx)
set_source_files_properties(vgCeiling.cxx PROPERTIES COMPILE_DEFINITIONS HWY_COMPILE_ALL_ATTAINABLE)
target_link_libraries(vgBench PRIVATE hwy::hwy)
target_link_libraries(vgBench PRIVATE
  VolumeGraphics::VolumeGraphics VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem
  VTK::IOImage VTK::IOXML VTK::ImagingCore VTK::RenderingCore VTK::RenderingVolume VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2 VTK::TestingRendering VTK::ChartsCore VTK::ViewsContext2D
  VTK::RenderingContextOpenGL2)
target_include_directories(vgBench PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" # vgCeiling.cxx includes itself
  "${CMAKE_SOURCE_DIR}/Examples/Cxx" "${CMAKE_SOURCE_DIR}/Testing/Cxx")
target_compile_options(vgBench PRIVATE -Wall -Wextra)
vtk_module_autoinit(TARGETS vgBench MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
  VTK::RenderingContextOpenGL2)

# The quick mode's smoke test: a tiny scene, then the outputs are checked for form (no timing
# asserts: these machines are shared).
add_test(NAME VG.Bench.Smoke
  COMMAND "${CMAKE_COMMAND}" -DBENCH=$<TARGET_FILE:vgBench>
    -DOUT=${CMAKE_BINARY_DIR}/Testing/bench-smoke
    -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckBenchOutput.cmake")
set_tests_properties(VG.Bench.Smoke PROPERTIES LABELS "render;bench" TIMEOUT 600)
# The same with --paired: the paired re-timing's CSV and Markdown section are checked for form.
add_test(NAME VG.Bench.SmokePaired
  COMMAND "${CMAKE_COMMAND}" -DBENCH=$<TARGET_FILE:vgBench> -DPAIRED=ON
    -DOUT=${CMAKE_BINARY_DIR}/Testing/bench-smoke-paired
    -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckBenchOutput.cmake")
set_tests_properties(VG.Bench.SmokePaired PROPERTIES LABELS "render;bench" TIMEOUT 600)
