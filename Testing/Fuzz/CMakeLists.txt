# The fuzz targets of the VTK-free core (Module/), in two builds:
# - standalone, with libFuzzer: cmake -S Testing/Fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
#   (./vg fuzz does this). VG_FUZZ defaults to ON there: the targets link
#   -fsanitize=fuzzer,address,undefined and run campaigns. No VTK is needed.
# - inside the main project (Testing/CMakeLists.txt adds this folder): the same targets linked
#   with vgFuzzMain.cxx, which replays the checked-in corpus once, as the ctests
#   VGFuzz.<Target>.Corpus (labels "fuzz", "core", "sanitize").
cmake_minimum_required(VERSION 3.16)
if (CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(VolumeGraphicsFuzz LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if (NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
  endif ()
  option(VG_FUZZ "Link the targets with libFuzzer and the sanitizers (clang)" ON)
  add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../../Module" "${CMAKE_BINARY_DIR}/Module")
  enable_testing()
else ()
  option(VG_FUZZ "Link the targets with libFuzzer and the sanitizers (clang)" OFF)
endif ()

set(vg_fuzz_targets FuzzRayCaster FuzzSplatter FuzzTransferTable FuzzImageMetrics)
set(vg_fuzz_corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
set(VG_FUZZ_CTEST_RUNS 5000 CACHE STRING "Inputs each libFuzzer ctest runs (VGFuzz.*.Runs)")

if (VG_FUZZ)
  if (NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VG_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif ()
  set(vg_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  # The core library itself is instrumented too: coverage guides the fuzzer into the kernels.
  target_compile_options(vg_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
endif ()

foreach (name IN LISTS vg_fuzz_targets)
  if (VG_FUZZ)
    add_executable(${name} ${name}.cxx)
    target_compile_options(${name} PRIVATE ${vg_fuzz_flags})
    target_link_options(${name} PRIVATE ${vg_fuzz_flags})
  else ()
    add_executable(${name} ${name}.cxx vgFuzzMain.cxx)
  endif ()
  target_link_libraries(${name} PRIVATE vg_core)
  if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${name} PRIVATE -Wall -Wextra)
  endif ()
  string(REGEX REPLACE "^Fuzz" "" short_name "${name}")
  if (VG_FUZZ)
    # A bounded campaign from the checked-in corpus (fixed seed, fixed number of runs). New
    # inputs go to the first folder, in the build tree; the checked-in one is only read.
    set(work_corpus "${CMAKE_BINARY_DIR}/ctest-corpus/${name}")
    file(MAKE_DIRECTORY "${work_corpus}")
    add_test(NAME VGFuzz.${short_name}.Runs
      COMMAND ${name} -seed=1 -runs=${VG_FUZZ_CTEST_RUNS} -timeout=20 -rss_limit_mb=2048
        "${work_corpus}" "${vg_fuzz_corpus}/${name}")
    set_tests_properties(VGFuzz.${short_name}.Runs PROPERTIES LABELS "fuzz" TIMEOUT 600)
  else ()
    add_test(NAME VGFuzz.${short_name}.Corpus COMMAND ${name} "${vg_fuzz_corpus}/${name}")
    set_tests_properties(VGFuzz.${short_name}.Corpus PROPERTIES LABELS "fuzz;core;sanitize")
  endif ()
endforeach ()
