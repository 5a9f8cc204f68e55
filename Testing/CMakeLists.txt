# Tests. Labels: "core" (no VTK), "render" (needs an X display: ./vg test runs ctest under
# xvfb-run), "python" (pvpython), "sanitize" (run by the ASan/UBSan CI job: no window, no Python).
set(VG_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
set(VG_TEST_TEMP_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${VG_TEST_TEMP_DIR}")
set(VG_HEAD_VOLUME "/usr/share/mricron/templates/ch2.nii.gz" CACHE FILEPATH
  "mricron's MRI head template (Debian package mricron-data), used by the ParaView tests and examples")

find_package(GTest QUIET)
if (GTest_FOUND)
  add_subdirectory(Module)
else ()
  message(WARNING "GoogleTest not found: the core unit tests are not built (./vg setup installs it).")
endif ()

add_subdirectory(Cxx)

# The command-line renderer (`./vg render`).
if (TARGET vgRender)
  add_subdirectory(CLI)
endif ()

# Benchmarks: programs that print figures, not tests.
add_subdirectory(Benchmark)

if (VG_ENABLE_PYTHON AND TARGET VolumeGraphics::Python)
  add_subdirectory(Python)
endif ()

# Packaging: install into a temporary prefix and build a downstream application against it.
find_program(VG_PVPYTHON_FOR_INSTALL NAMES pvpython)
set(vg_install_pvpython "")
if (VG_ENABLE_PYTHON AND VG_PVPYTHON_FOR_INSTALL)
  set(vg_install_pvpython "${VG_PVPYTHON_FOR_INSTALL}")
endif ()
set(vg_install_plugin_subdirectory "")
if (VG_ENABLE_PLUGIN)
  set(vg_install_plugin_subdirectory "${VG_PLUGIN_SUBDIRECTORY}")
endif ()
add_test(NAME VG.Install.Consumer
  COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/install-test -DPVPYTHON=${vg_install_pvpython}
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DPLUGIN_SUBDIRECTORY=${vg_install_plugin_subdirectory}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Install/InstallAndConsume.cmake")
set_tests_properties(VG.Install.Consumer PROPERTIES LABELS "install" TIMEOUT 900)

# The core's fuzz targets, replaying their checked-in corpus (Testing/Fuzz/CMakeLists.txt
# builds them with libFuzzer on its own: ./vg fuzz).
add_subdirectory(Fuzz)
