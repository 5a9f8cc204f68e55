# Python tests run in pvpython (ParaView's interpreter, which sees vtkmodules) with the build's
# package folder on PYTHONPATH, exactly as `./vg python` runs scripts.
find_program(VG_PVPYTHON NAMES pvpython)
if (NOT VG_PVPYTHON)
  message(WARNING "pvpython not found: the Python tests are not added.")
  return ()
endif ()
set(VG_PYTHONPATH "${CMAKE_BINARY_DIR}/${VG_PYTHON_DESTINATION}")

function (vg_add_python_test test_name script)
  cmake_parse_arguments(arg "" "BASELINE" "ARGS" ${ARGN})
  set(command "${VG_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/${script}" ${arg_ARGS})
  if (arg_BASELINE)
    list(APPEND command -V "${VG_BASELINE_DIR}/${arg_BASELINE}" -T "${VG_TEST_TEMP_DIR}")
  endif ()
  add_test(NAME ${test_name} COMMAND ${command})
  set_tests_properties(${test_name} PROPERTIES
    LABELS "python;render"
    ENVIRONMENT "PYTHONPATH=${VG_PYTHONPATH}"
    TIMEOUT 600)
endfunction ()

# The ParaView plugin, loaded by path (Plugin/CMakeLists.txt sets VG_PLUGIN_TARGET).
if (VG_ENABLE_PLUGIN AND TARGET "${VG_PLUGIN_TARGET}")
  vg_add_python_test(VG.Python.Plugin TestVGPlugin.py ARGS "$<TARGET_FILE:${VG_PLUGIN_TARGET}>")
  set_property(TEST VG.Python.Plugin APPEND PROPERTY LABELS plugin)
endif ()

vg_add_python_test(VG.Python.Render TestVGPythonRender.py BASELINE "RayCastSlice_ortho_linear.png")
vg_add_python_test(VG.Python.Splat TestVGPythonSplat.py BASELINE "Splat_ewa_ortho_composite.png")
