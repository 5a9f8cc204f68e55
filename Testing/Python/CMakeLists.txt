# Python tests run in pvpython (ParaView's interpreter, which sees vtkmodules) with the build's
# package folder on PYTHONPATH, exactly as `./vg python` runs scripts.
find_program(VG_PVPYTHON NAMES pvpython)
find_program(VG_PVBATCH NAMES pvbatch)
if (NOT VG_PVPYTHON)
  message(WARNING "pvpython not found: the Python tests are not added.")
  return ()
endif ()
set(VG_PYTHONPATH "${CMAKE_BINARY_DIR}/${VG_PYTHON_DESTINATION}")

# vg_add_python_test(<name> <script> [BATCH] [BASELINE <png>] [ARGS ...]): BATCH runs the script
# in pvbatch (ParaView's batch interpreter, offscreen) instead of pvpython.
function (vg_add_python_test test_name script)
  cmake_parse_arguments(arg "BATCH" "BASELINE" "ARGS" ${ARGN})
  set(interpreter "${VG_PVPYTHON}")
  if (arg_BATCH)
    set(interpreter "${VG_PVBATCH}" --force-offscreen-rendering)
  endif ()
  set(command ${interpreter} "${CMAKE_CURRENT_SOURCE_DIR}/${script}" ${arg_ARGS})
  if (arg_BASELINE)
    list(APPEND command -V "${VG_BASELINE_DIR}/${arg_BASELINE}" -T "${VG_TEST_TEMP_DIR}")
  endif ()
  add_test(NAME ${test_name} COMMAND ${command})
  set_tests_properties(${test_name} PROPERTIES
    LABELS "python;render"
    ENVIRONMENT "PYTHONPATH=${VG_PYTHONPATH}"
    TIMEOUT 600)
endfunction ()

# The ParaView plugin, loaded by path. It is built by an external project (Plugin/), whose
# targets this project cannot name in generator expressions: the top level sets the file it
# builds, VG_PLUGIN_FILE, and its folder, VG_PLUGIN_DIR.
if (VG_ENABLE_PLUGIN AND VG_PLUGIN_FILE)
  vg_add_python_test(VG.Python.Plugin TestVGPlugin.py ARGS "${VG_PLUGIN_FILE}")
  set_property(TEST VG.Python.Plugin APPEND PROPERTY LABELS plugin)
  # The pipeline test: NIfTI reader -> VG Classify / VG Label Classify, and -> VG Volume.
  if (VG_PVBATCH)
    vg_add_python_test(VG.Python.PluginPipeline TestVGPluginPipeline.py BATCH
      BASELINE "VGPluginVolume.png"
      ARGS "${VG_PLUGIN_FILE}" "${VG_HEAD_VOLUME}" "${VG_AAL_LABEL_MAP}")
    set_property(TEST VG.Python.PluginPipeline APPEND PROPERTY LABELS plugin)
    # The pvbatch tests used to abort now and then under ctest -j2 ("bad X server connection"
    # at window creation). The cause was the X server resetting when its last client left and
    # dropping the connections being set up meanwhile; `./vg test` starts Xvfb with -noreset.
    # Run the suite under an X server that does not reset.

    # ParaView's parallel engine: 2 MPI ranks, IceT compositing (rank 0 holds the head, both
    # ranks hold pieces of opaque geometry). Open MPI's mpirun (Debian's), as root too.
    find_program(VG_MPIRUN NAMES mpirun)
    if (VG_MPIRUN)
      add_test(NAME VG.Python.PluginParallel
        COMMAND "${VG_MPIRUN}" -np 2 --oversubscribe "${VG_PVBATCH}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestVGPluginParallel.py" "${VG_PLUGIN_FILE}"
          "${VG_HEAD_VOLUME}")
      set_tests_properties(VG.Python.PluginParallel PROPERTIES
        LABELS "python;render;plugin;mpi"
        ENVIRONMENT "PYTHONPATH=${VG_PYTHONPATH};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
        TIMEOUT 600)
    else ()
      message(WARNING "mpirun not found: VG.Python.PluginParallel is not added.")
    endif ()

    # Examples/Python/: ParaView-style pipeline scripts (reader -> filter -> representation ->
    # screenshot), each run by pvbatch; the script checks its screenshot shows data. The plugin
    # comes from $VG_PLUGIN (the scripts also take it as their first argument).
    foreach (example IN ITEMS "pv_classify_head;${VG_HEAD_VOLUME}" "pv_vg_volume;${VG_HEAD_VOLUME}"
        "pv_label_map;${VG_AAL_LABEL_MAP}")
      list(GET example 0 script)
      list(GET example 1 data)
      add_test(NAME VG.Example.${script}
        COMMAND "${VG_PVBATCH}" --force-offscreen-rendering
          "${CMAKE_SOURCE_DIR}/Examples/Python/${script}.py" "${data}"
          "${VG_TEST_TEMP_DIR}/${script}.png")
      set_tests_properties(VG.Example.${script} PROPERTIES
        LABELS "python;render;plugin;example"
        ENVIRONMENT "VG_PLUGIN=${VG_PLUGIN_FILE}"
        TIMEOUT 600)
    endforeach ()
  else ()
    message(WARNING "pvbatch not found: VG.Python.PluginPipeline is not added.")
  endif ()
endif ()

vg_add_python_test(VG.Python.Render TestVGPythonRender.py BASELINE "RayCastSlice_ortho_linear.png")
vg_add_python_test(VG.Python.Splat TestVGPythonSplat.py BASELINE "Splat_ewa_ortho_composite.png")

# The ParaView GUI finds and loads the plugin from PV_PLUGIN_PATH (what `./vg paraview` sets).
find_program(VG_PARAVIEW_GUI NAMES paraview)
if (VG_ENABLE_PLUGIN AND VG_PLUGIN_FILE AND VG_PARAVIEW_GUI)
  add_test(NAME VG.ParaView.GUI
    COMMAND "${CMAKE_COMMAND}" -DPARAVIEW=${VG_PARAVIEW_GUI} -DPLUGIN_DIR=${VG_PLUGIN_DIR}
      -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/TestVGParaViewGUI.py
      -DRESULT=${CMAKE_BINARY_DIR}/Testing/Temporary/paraview-gui-result.txt
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunParaViewGUI.cmake")
  set_tests_properties(VG.ParaView.GUI PROPERTIES LABELS "python;render;plugin" TIMEOUT 400
    ENVIRONMENT "PYTHONPATH=${VG_PYTHONPATH}")
endif ()

# The random-case driver over the wrapped classes and `vg render` (Testing/Fuzz): a fixed seed
# range, each batch of cases in a child process (./vg fuzz runs longer campaigns).
if (TARGET vgRender)
  add_test(NAME VG.FuzzDriver
    COMMAND "${VG_PVPYTHON}" "${CMAKE_SOURCE_DIR}/Testing/Fuzz/vg_fuzz_driver.py" --seed 0
      --cases 800 --timeout 120 --vgrender $<TARGET_FILE:vgRender>)
  set_tests_properties(VG.FuzzDriver PROPERTIES
    LABELS "fuzz;python"
    ENVIRONMENT "PYTHONPATH=${VG_PYTHONPATH};VG_PVPYTHON=${VG_PVPYTHON}"
    TIMEOUT 600)
endif ()
