# Tests of the command-line renderer (Examples/Cxx/vgRender.cxx, `./vg render`): renders of
# the ch2 MRI head against committed baselines, the same volume read from each file format
# rendering identically, and bad input giving one line on stderr and a set exit status.
# vgRender needs no window (RenderToImage), so all of them carry the "sanitize" label.
set(VG_CH2 "/usr/share/mricron/templates/ch2.nii.gz" CACHE FILEPATH
  "mricron's ch2 MRI head (Debian package mricron-data), used by the vg render tests")
set(cli_data "${CMAKE_CURRENT_SOURCE_DIR}/../Data/CLI")
set(cli_work "${VG_TEST_TEMP_DIR}/cli")
file(MAKE_DIRECTORY "${cli_work}")

foreach (exe IN ITEMS TestVGRenderCompare TestVGRenderWriteFormats)
  add_executable(${exe} ${exe}.cxx)
  target_link_libraries(${exe} PRIVATE
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOImage VTK::IOXML
    VTK::TestingRendering)
  target_include_directories(${exe} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Cxx")
  target_compile_options(${exe} PRIVATE -Wall -Wextra)
endforeach ()

# vg_add_cli_test(<name> ARGS <vgRender args>... [EXPECT_EXIT n EXPECT_ERROR regex]
#                 [BASELINE png | SAME_AS png] [FIXTURES_SETUP f] [FIXTURES_REQUIRED f...]
#                 [TEST_NAME ctest-name] [RENDER program] [ENVIRONMENT var=value...])
# A render test adds "-o ${cli_work}/<name>.png --size 256x256" to ARGS. RENDER (default
# vgRender) may be another program that prints vgRender's "done" line, such as pvpython.
function (vg_add_cli_test name)
  cmake_parse_arguments(arg ""
    "EXPECT_EXIT;EXPECT_ERROR;BASELINE;SAME_AS;FIXTURES_SETUP;TEST_NAME;RENDER"
    "ARGS;FIXTURES_REQUIRED;ENVIRONMENT" ${ARGN})
  if (NOT arg_RENDER)
    set(arg_RENDER $<TARGET_FILE:vgRender>)
  endif ()
  if (NOT arg_TEST_NAME)
    set(arg_TEST_NAME VG.CLI.${name})
  endif ()
  set(defs "-DRENDER=${arg_RENDER}")
  set(args ${arg_ARGS})
  if (arg_EXPECT_EXIT)
    list(APPEND defs -DEXPECT_EXIT=${arg_EXPECT_EXIT} "-DEXPECT_ERROR=${arg_EXPECT_ERROR}")
  else ()
    set(output "${cli_work}/${name}.png")
    list(APPEND args -o "${output}" --size 256x256)
    list(APPEND defs "-DOUTPUT=${output}" -DCOMPARE=$<TARGET_FILE:TestVGRenderCompare>)
    if (arg_BASELINE)
      list(APPEND defs
        "-DCOMPARE_ARGS=-V|${VG_BASELINE_DIR}/${arg_BASELINE}|-T|${VG_TEST_TEMP_DIR}")
    elseif (arg_SAME_AS)
      list(APPEND defs "-DCOMPARE_ARGS=--same-as|${cli_work}/${arg_SAME_AS}")
    else ()
      message(FATAL_ERROR "${name}: a render test needs BASELINE or SAME_AS")
    endif ()
  endif ()
  string(REPLACE ";" "|" joined "${args}")
  set(test ${arg_TEST_NAME})
  add_test(NAME ${test}
    COMMAND "${CMAKE_COMMAND}" ${defs} "-DARGS=${joined}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunRender.cmake")
  set_tests_properties(${test} PROPERTIES LABELS "cli;sanitize" TIMEOUT 300)
  foreach (property IN ITEMS FIXTURES_SETUP FIXTURES_REQUIRED ENVIRONMENT)
    if (arg_${property})
      set_tests_properties(${test} PROPERTIES ${property} "${arg_${property}}")
    endif ()
  endforeach ()
endfunction ()

# --- Renders of ch2 against baselines (CT presets rescaled onto the MRI's range: ch2 is no CT).
vg_add_cli_test(mri ARGS "${VG_CH2}" --preset mri BASELINE CLI_mri.png FIXTURES_SETUP cli_mri)
vg_add_cli_test(ct-bone ARGS "${VG_CH2}" --preset ct-bone --tf-range data --shade --azimuth 30
  BASELINE CLI_ct-bone.png)
vg_add_cli_test(ct-skin ARGS "${VG_CH2}" --preset ct-skin --tf-range data --shade --azimuth -30
  --elevation 15 BASELINE CLI_ct-skin.png)
vg_add_cli_test(mip ARGS "${VG_CH2}" --mode mip --azimuth 90 BASELINE CLI_mip.png)
# The exact search: a baseline of its own, and the same image at a coarse sample distance.
vg_add_cli_test(mip-exact ARGS "${VG_CH2}" --mode mip --azimuth 90 --exact-extremum
  BASELINE CLI_mip_exact.png FIXTURES_SETUP cli_mip_exact)
vg_add_cli_test(mip-exact-coarse ARGS "${VG_CH2}" --mode mip --azimuth 90 --exact-extremum
  --sample-distance 7 SAME_AS mip-exact.png FIXTURES_REQUIRED cli_mip_exact)
# --refine renders through the CLI: the sampled search at 2 mm refined by 3 levels (it looks like
# the exact image above). VTK's image comparison does not tell it from the unrefined image at
# this size (error 0 against this baseline, measured); VG.RayCastAnalytic checks what the
# refinement does.
vg_add_cli_test(mip-refine ARGS "${VG_CH2}" --mode mip --azimuth 90 --sample-distance 2
  --refine 3 BASELINE CLI_mip_refine.png)
vg_add_cli_test(splat ARGS "${VG_CH2}" --technique splat --preset mri BASELINE CLI_splat.png)
vg_add_cli_test(iso ARGS "${VG_CH2}" --mode iso --iso 100 --azimuth 30 --elevation 20
  BASELINE CLI_iso.png)
vg_add_cli_test(average ARGS "${VG_CH2}" --mode average BASELINE CLI_average.png)
vg_add_cli_test(camera ARGS "${VG_CH2}" --shade --azimuth -40 --parallel --zoom 1.3
  --background 0.2,0.3,0.4 --sample-distance 0.75 --threads 2 BASELINE CLI_camera.png)
# The image does not depend on the number of threads.
vg_add_cli_test(threads ARGS "${VG_CH2}" --preset mri --threads 1 SAME_AS mri.png
  FIXTURES_REQUIRED cli_mri)

# --- ParaView preset JSON: a ramp given in ch2's values and used as they are, the same ramp
# normalised to [0,1] and rescaled onto the data range (the default for files) must agree
# exactly (its positions are multiples of 1/4, so the rescaling is exact); a diverging map
# without opacity nodes gets the default 0 -> 1 opacity ramp.
vg_add_cli_test(tf-values ARGS "${VG_CH2}" --tf "${cli_data}/presets.json"
  --preset ramp-ch2-values --tf-range preset BASELINE CLI_tf-values.png FIXTURES_SETUP cli_tf)
vg_add_cli_test(tf-rescaled ARGS "${VG_CH2}" --tf "${cli_data}/presets.json"
  --preset ramp-normalised SAME_AS tf-values.png FIXTURES_REQUIRED cli_tf)
vg_add_cli_test(tf-diverging ARGS "${VG_CH2}" --tf "${cli_data}/presets.json"
  --preset diverging-default-opacity BASELINE CLI_tf-diverging.png)

# --- Round trip: ch2 re-written by VTK's writers (and a hand-written NRRD) renders exactly as
# the NIfTI file does.
add_test(NAME VG.CLI.write-formats
  COMMAND TestVGRenderWriteFormats "${VG_CH2}" "${cli_work}")
set_tests_properties(VG.CLI.write-formats PROPERTIES
  LABELS "cli;sanitize" FIXTURES_SETUP cli_volumes)
foreach (format IN ITEMS vti mha nrrd)
  vg_add_cli_test(roundtrip-${format} ARGS "${cli_work}/volume.${format}" --preset mri
    SAME_AS mri.png FIXTURES_REQUIRED "cli_mri;cli_volumes")
endforeach ()

# --- Bad input: one line on stderr, exit 1 (data) or 2 (command line), never a crash.
set(out -o "${cli_work}/never-written.png")
vg_add_cli_test(bad-missing-file ARGS "${cli_work}/no-such-volume.nii" ${out}
  EXPECT_EXIT 1 EXPECT_ERROR "no such file")
vg_add_cli_test(bad-garbage-nifti ARGS "${cli_data}/garbage.nii" ${out}
  EXPECT_EXIT 1 EXPECT_ERROR "is not a readable NIfTI file")
vg_add_cli_test(bad-empty-nifti ARGS "${cli_work}/empty.nii" ${out}
  EXPECT_EXIT 1 EXPECT_ERROR "is not a readable NIfTI file" FIXTURES_REQUIRED cli_volumes)
vg_add_cli_test(bad-truncated-nrrd ARGS "${cli_work}/truncated.nrrd" ${out}
  EXPECT_EXIT 1 EXPECT_ERROR "truncated.nrrd': the header claims 181 x 217 x 191 voxels .*more than the file"
  FIXTURES_REQUIRED cli_volumes)
vg_add_cli_test(bad-slice ARGS "${cli_work}/slice.vti" ${out}
  EXPECT_EXIT 1 EXPECT_ERROR "at least 2 samples along each axis" FIXTURES_REQUIRED cli_volumes)
vg_add_cli_test(bad-components ARGS "${cli_work}/rgb.vti" ${out}
  EXPECT_EXIT 1 EXPECT_ERROR "has 3 components per voxel" FIXTURES_REQUIRED cli_volumes)
vg_add_cli_test(bad-all-nan ARGS "${cli_work}/nan.vti" ${out}
  EXPECT_EXIT 1 EXPECT_ERROR "has no finite scalar values" FIXTURES_REQUIRED cli_volumes)
vg_add_cli_test(bad-format ARGS "${cli_data}/presets.json" ${out}
  EXPECT_EXIT 1 EXPECT_ERROR "unknown volume format")
vg_add_cli_test(bad-json-syntax ARGS "${VG_CH2}" ${out} --tf "${cli_data}/malformed.json"
  EXPECT_EXIT 1 EXPECT_ERROR "malformed.json: not valid JSON: .*Line 5")
vg_add_cli_test(bad-json-shape ARGS "${VG_CH2}" ${out} --tf "${cli_data}/wrong-shape.json"
  EXPECT_EXIT 1 EXPECT_ERROR "RGBPoints must hold 4 numbers per node")
vg_add_cli_test(bad-json-opacity ARGS "${VG_CH2}" ${out} --tf "${cli_data}/out-of-range.json"
  EXPECT_EXIT 1 EXPECT_ERROR "Points\\[5\\] = 1.5 is outside \\[0, 1\\]")
vg_add_cli_test(bad-json-indexed ARGS "${VG_CH2}" ${out} --tf "${cli_data}/indexed.json"
  EXPECT_EXIT 1 EXPECT_ERROR "indexed colour maps are not supported")
vg_add_cli_test(bad-json-missing ARGS "${VG_CH2}" ${out} --tf "${cli_work}/no-such.json"
  EXPECT_EXIT 1 EXPECT_ERROR "cannot read transfer function file")
vg_add_cli_test(bad-preset-in-file ARGS "${VG_CH2}" ${out} --tf "${cli_data}/presets.json"
  --preset nope EXPECT_EXIT 1 EXPECT_ERROR "no preset named 'nope' \\(there are: ramp-normalised")
vg_add_cli_test(bad-preset ARGS "${VG_CH2}" ${out} --preset nope
  EXPECT_EXIT 2 EXPECT_ERROR "no preset named 'nope' \\(there are: mri, ct-bone, ct-skin\\)")
vg_add_cli_test(bad-option ARGS "${VG_CH2}" ${out} --bogus
  EXPECT_EXIT 2 EXPECT_ERROR "unknown option '--bogus'")
vg_add_cli_test(bad-size ARGS "${VG_CH2}" ${out} --size 256
  EXPECT_EXIT 2 EXPECT_ERROR "--size needs WIDTHxHEIGHT")
vg_add_cli_test(bad-size-zero ARGS "${VG_CH2}" ${out} --size 0x256
  EXPECT_EXIT 2 EXPECT_ERROR "--size needs WIDTHxHEIGHT")
vg_add_cli_test(bad-mode ARGS "${VG_CH2}" ${out} --mode slice
  EXPECT_EXIT 2 EXPECT_ERROR "--mode must be one of composite\\|mip")
vg_add_cli_test(bad-exact-mode ARGS "${VG_CH2}" ${out} --exact-extremum
  EXPECT_EXIT 2 EXPECT_ERROR "--exact-extremum applies to --mode mip or minip")
vg_add_cli_test(bad-refine-mode ARGS "${VG_CH2}" ${out} --refine 2
  EXPECT_EXIT 2 EXPECT_ERROR "--refine applies to --mode mip or minip")
vg_add_cli_test(bad-refine-value ARGS "${VG_CH2}" ${out} --mode mip --refine 17
  EXPECT_EXIT 2 EXPECT_ERROR "--refine needs an integer in 0..16, not '17'")
vg_add_cli_test(bad-iso-missing ARGS "${VG_CH2}" ${out} --mode iso
  EXPECT_EXIT 2 EXPECT_ERROR "--mode iso needs --iso VALUE")
vg_add_cli_test(bad-zoom ARGS "${VG_CH2}" ${out} --zoom -1
  EXPECT_EXIT 2 EXPECT_ERROR "--zoom needs a number > 0")
vg_add_cli_test(bad-background ARGS "${VG_CH2}" ${out} --background 1,2
  EXPECT_EXIT 2 EXPECT_ERROR "--background needs R,G,B")
vg_add_cli_test(bad-value-missing ARGS "${VG_CH2}" ${out} --azimuth
  EXPECT_EXIT 2 EXPECT_ERROR "--azimuth needs a value")
vg_add_cli_test(bad-no-volume ARGS ${out}
  EXPECT_EXIT 2 EXPECT_ERROR "no volume given")
vg_add_cli_test(bad-output-type ARGS "${VG_CH2}" -o "${cli_work}/out.txt"
  EXPECT_EXIT 2 EXPECT_ERROR "-o must name a .png file")
vg_add_cli_test(bad-output-dir ARGS "${VG_CH2}" -o "${cli_work}/no-such-dir/out.png" --size 8x8
  EXPECT_EXIT 1 EXPECT_ERROR "cannot write .*no-such-dir/out.png': No such file or directory")

# --- The plain VTK Python example (Examples/Python/vtk_render_head.py) builds the tf-values
# scene by hand in pvpython; its PNG must equal vgRender's pixel for pixel.
find_program(VG_PVPYTHON_FOR_CLI NAMES pvpython)
if (VG_ENABLE_PYTHON AND TARGET VolumeGraphics::Python AND VG_PVPYTHON_FOR_CLI)
  vg_add_cli_test(python-head TEST_NAME VG.Python.RenderHead RENDER "${VG_PVPYTHON_FOR_CLI}"
    ARGS "${CMAKE_SOURCE_DIR}/Examples/Python/vtk_render_head.py" "${VG_CH2}"
    SAME_AS tf-values.png FIXTURES_REQUIRED cli_tf
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${VG_PYTHON_DESTINATION}")
  set_tests_properties(VG.Python.RenderHead PROPERTIES LABELS "python")
endif ()

# --- Hostile input (issue 23). Headers that claim more voxels than their file holds or the
# machine has, or a negative size, are refused before anything is allocated (they used to abort
# with std::bad_alloc); a sample distance far below a voxel is raised to the bound on samples per
# ray with a warning, instead of a render that never ends.
vg_add_cli_test(bad-huge-nifti ARGS "${cli_data}/huge.nii" ${out}
  EXPECT_EXIT 1 EXPECT_ERROR "huge.nii': the header claims 32767 x 32767 x 32767 voxels")
vg_add_cli_test(bad-huge-metaimage ARGS "${cli_data}/huge.mha" ${out}
  EXPECT_EXIT 1 EXPECT_ERROR "the header claims 100000 x 100000 x 100000 voxels")
vg_add_cli_test(bad-huge-nrrd ARGS "${cli_data}/huge.nrrd" ${out}
  EXPECT_EXIT 1 EXPECT_ERROR "the header claims 100000 x 100000 x 100000 voxels")
vg_add_cli_test(bad-negative-metaimage ARGS "${cli_data}/negative.mha" ${out}
  EXPECT_EXIT 1 EXPECT_ERROR "negative.mha': .*every dimension must be positive")
vg_add_cli_test(bad-short-metaimage ARGS "${cli_data}/short.mha" ${out}
  EXPECT_EXIT 1 EXPECT_ERROR "64 x 64 x 64 voxels of 4 bytes .*more than the file \\(160 bytes\\)")
add_test(NAME VG.CLI.tiny-sample-distance
  COMMAND "${CMAKE_COMMAND}" "-DRENDER=$<TARGET_FILE:vgRender>"
    "-DOUTPUT=${cli_work}/tiny-sample-distance.png" "-DEXPECT_WARNING=SampleDistance 1e-09"
    "-DARGS=${cli_data}/ramp8.mha|--sample-distance|1e-9|--size|16x16|-o|${cli_work}/tiny-sample-distance.png"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunRender.cmake")
set_tests_properties(VG.CLI.tiny-sample-distance PROPERTIES LABELS "cli;sanitize" TIMEOUT 300)
