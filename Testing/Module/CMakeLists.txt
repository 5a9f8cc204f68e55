# Exact unit tests of the vg_core library (no VTK, no window). One executable and one ctest per
# file, named VGCore.<Name>.

find_package(GTest REQUIRED)

set(vg_core_tests
  TestBlockGrid
  TestCompositing
  TestImageMetrics
  TestRayBox
  TestRayCasterSkipping
  TestRayGeneration
  TestSplatKernel
  TestTileEntry
  TestTransferTable
  TestVolumeSampler)

foreach(test_name IN LISTS vg_core_tests)
  set(target "VGCore${test_name}")
  add_executable(${target} ${test_name}.cxx)
  target_link_libraries(${target} PRIVATE vg_core GTest::gtest_main)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  endif()
  string(REGEX REPLACE "^Test" "" short_name "${test_name}")
  add_test(NAME VGCore.${short_name} COMMAND ${target})
  set_tests_properties(VGCore.${short_name} PROPERTIES LABELS "core;sanitize")
endforeach()
