# Starts the ParaView GUI the way `./vg paraview` does (PV_PLUGIN_PATH = the plugin's folder),
# runs TestVGParaViewGUI.py in it and exits; passes when the script wrote "passed".
file(REMOVE "${RESULT}")
set(ENV{PV_PLUGIN_PATH} "${PLUGIN_DIR}")
set(ENV{VG_GUI_RESULT} "${RESULT}")
execute_process(COMMAND "${PARAVIEW}" "--script=${SCRIPT}" --exit
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if (NOT EXISTS "${RESULT}")
  message(FATAL_ERROR "the GUI script wrote no result (exit ${rc}):\n${out}\n${err}")
endif ()
file(READ "${RESULT}" result)
message("${result}")
if (NOT result MATCHES "^passed")
  message(FATAL_ERROR "ParaView GUI check failed:\n${result}")
endif ()
