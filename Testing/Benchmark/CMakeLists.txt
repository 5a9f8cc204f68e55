# Benchmarks: built with the tests, run by hand (they print figures and are not ctest tests).
#   build/bin/vgClassifierBenchmark [ch2.nii.gz] [--size N] [--runs R]

add_executable(vgClassifierBenchmark vgClassifierBenchmark.cxx)
target_link_libraries(vgClassifierBenchmark PRIVATE
  VolumeGraphics::VolumeGraphics VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::RenderingCore VTK::IOImage)
target_compile_options(vgClassifierBenchmark PRIVATE -Wall -Wextra)
