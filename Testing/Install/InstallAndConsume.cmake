# Guards packaging: installs the build tree into a fresh prefix, builds Examples/Cxx/Consumer
# against it with find_package(VolumeGraphics), runs it, imports the installed Python package in
# pvpython and, when the plugin was built (PLUGIN_SUBDIRECTORY given), loads the installed plugin
# from the prefix in pvpython. A missing install rule, a broken package config or a wrong RPATH
# fails.
# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DPVPYTHON=... [-DLIBDIR=lib]
#   [-DPLUGIN_SUBDIRECTORY=paraview-X.Y/plugins] -P InstallAndConsume.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function (run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif ()
  message(STATUS "ok: ${ARGN}")
endfunction ()

run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}/Examples/Cxx/Consumer" -B "${WORK_DIR}/consumer"
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/consumer")
run("${WORK_DIR}/consumer/vgConsumer" "${WORK_DIR}/consumer.png")
if (NOT EXISTS "${WORK_DIR}/consumer.png")
  message(FATAL_ERROR "vgConsumer wrote no image")
endif ()
if (PVPYTHON)
  set(ENV{PYTHONPATH} "${prefix}/lib/python3/site-packages")
  run("${PVPYTHON}" -c
    "import volumegraphics, sys; m = volumegraphics.vtkVGRayCastMapper(); print(m.GetClassName()); sys.exit(0 if volumegraphics.__file__.startswith('${prefix}') else 1)")
endif ()
if (PLUGIN_SUBDIRECTORY)
  if (NOT LIBDIR)
    set(LIBDIR lib)
  endif ()
  set(plugin "${prefix}/${LIBDIR}/${PLUGIN_SUBDIRECTORY}/VolumeGraphics/VolumeGraphics.so")
  if (NOT EXISTS "${plugin}")
    message(FATAL_ERROR "the plugin was not installed at ${plugin}")
  endif ()
  if (PVPYTHON)
    run("${PVPYTHON}" "${SOURCE_DIR}/Testing/Install/TestInstalledPlugin.py" "${plugin}" "${prefix}")
  endif ()
endif ()

# A staged install (DESTDIR, as packagers run it) puts every part, the plugin project's included,
# under DESTDIR/<prefix>.
if (PLUGIN_SUBDIRECTORY)
  set(stage "${WORK_DIR}/stage")
  run("${CMAKE_COMMAND}" -E env "DESTDIR=${stage}"
    "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix /opt/volumegraphics)
  foreach (file IN ITEMS "${LIBDIR}/libVolumeGraphics.so"
      "${LIBDIR}/${PLUGIN_SUBDIRECTORY}/VolumeGraphics/VolumeGraphics.so")
    if (NOT EXISTS "${stage}/opt/volumegraphics/${file}")
      message(FATAL_ERROR "DESTDIR install: ${stage}/opt/volumegraphics/${file} is missing")
    endif ()
  endforeach ()
endif ()
