"""Guards `volumegraphics.vtkVGSplatMapper()` in pvpython: the wrapped class exists, its
settings round-trip, RenderToImage matches the C++ regression baseline of the same scene (EWA,
orthographic, composite: Marschner-Lobb 33^3 with the tests' property and oblique camera), and
the window path Render() draws the volume into a render window.

usage: pvpython TestVGPythonSplat.py -V baseline.png -T tempdir
"""
import sys

import volumegraphics as vg
from vtkmodules.vtkCommonDataModel import vtkImageData

from vg_test_scene import (Checks, marschner_lobb_property, matches_baseline,
                           render_window_image, to_rgb8, volume_scene)

checks = Checks()
expect = checks.expect

mapper = vg.vtkVGSplatMapper()
mapper.SetKernelRadius(2.5)
mapper.SetFootprintResolution(512)
mapper.SetOpacityThreshold(0.01)
mapper.SetSplatModeToImageAlignedSheets()
expect(mapper.GetKernelRadius() == 2.5 and mapper.GetFootprintResolution() == 512 and
       mapper.GetOpacityThreshold() == 0.01 and
       mapper.GetSplatMode() == vg.vtkVGSplatMapper.IMAGE_ALIGNED_SHEETS, "settings round-trip")

source = vg.vtkVGMarschnerLobbSource()
source.SetDimensions(33, 33, 33)
prop = marschner_lobb_property()

mapper = vg.vtkVGSplatMapper()  # defaults, as the C++ test
mapper.SetInputConnection(source.GetOutputPort())
volume, ren = volume_scene(mapper, prop, True)

out = vtkImageData()
expect(mapper.RenderToImage(ren, volume, 160, 160, out) == 1, "RenderToImage succeeds")
expect(mapper.GetLastSampleCount() > 0 and mapper.GetVoxelListSize() > 0,
       "splats listed and drawn")

expect(matches_baseline(to_rgb8(out), sys.argv[1:]), "RenderToImage matches the C++ baseline")

shown = render_window_image(ren, 120, 120)
pixels = shown.GetPointData().GetScalars()
lit = sum(1 for p in range(pixels.GetNumberOfTuples()) if pixels.GetComponent(p, 0) > 10)
expect(lit > 1000 and mapper.GetLastSampleCount() > 0, "Render() draws into the window (%d pixels)" % lit)

sys.exit(checks.exit_code())
