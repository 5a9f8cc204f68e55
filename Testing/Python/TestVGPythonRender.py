"""Guards `import volumegraphics` in pvpython and rendering through the Python wrapping.

The scene is the C++ slice test's (Marschner-Lobb 41^3, trilinear, orthographic, sample
distance 0.02) built from Python; its RenderToImage output must match the same committed
baseline as the C++ test, so the wrapping cannot silently change arguments or defaults. The
normal Render() path must also draw into a window.

usage: pvpython TestVGPythonRender.py -V baseline.png -T tempdir
"""
import sys

import volumegraphics as vg
from vtkmodules.vtkCommonDataModel import vtkImageData

from vg_test_scene import (Checks, marschner_lobb_property, matches_baseline,
                           render_window_image, to_rgb8, volume_scene)

checks = Checks()
expect = checks.expect

expect(hasattr(vg, "vtkVGRayCastMapper") and hasattr(vg, "vtkVGMarschnerLobbSource"),
       "the package exposes the module's classes")

source = vg.vtkVGMarschnerLobbSource()
source.SetDimensions(41, 41, 41)
source.Update()

prop = marschner_lobb_property()

mapper = vg.vtkVGRayCastMapper()
mapper.SetInputConnection(source.GetOutputPort())
mapper.SetSampleDistance(0.02)
volume, renderer = volume_scene(mapper, prop, True)

out = vtkImageData()
expect(mapper.RenderToImage(renderer, volume, 200, 160, out) == 1, "RenderToImage succeeds")
expect(mapper.GetLastSampleCount() > 0, "samples were taken")

image = to_rgb8(out)
expect(matches_baseline(image, sys.argv[1:]), "matches the C++ slice test's baseline")

# The metrics from Python: the image against itself, and against the reference renderer's
# image of the same scene (the ray caster at 0.4 voxel is within 1/255 RMS of it, see
# VG.ReferenceMapper), and the 8-bit image's rounding (at most 0.5/255).
metrics = vg.vtkVGImageMetrics()
expect(metrics.Compare(out, out) and metrics.GetRMSE() == 0 and metrics.GetSSIM() > 0.999999,
       "vtkVGImageMetrics: an image against itself has no error")
reference = vg.vtkVGReferenceMapper()
reference.SetInputConnection(source.GetOutputPort())
volume.SetMapper(reference)
converged = vtkImageData()
expect(reference.RenderToImage(renderer, volume, 200, 160, converged) == 1
       and reference.GetLastUnconvergedPixelCount() == 0, "the reference renders and converges")
volume.SetMapper(mapper)
expect(metrics.Compare(converged, out) and 0 < metrics.GetRMSE() < 1.0 / 255,
       "ray caster against the reference from Python: RMSE %.3f/255, max %.2f/255, SSIM %.5f"
       % (255 * metrics.GetRMSE(), 255 * metrics.GetMaxAbsError(), metrics.GetSSIM()))
expect(metrics.Compare(out, image) and metrics.GetMaxAbsError() <= 0.5 / 255 + 1e-6,
       "float against 8-bit: max %.3f/255" % (255 * metrics.GetMaxAbsError()))

# The window path draws something (the display helper comes from vtkRenderingVolumeOpenGL2,
# which `import volumegraphics` loads).
shown = render_window_image(renderer, 200, 160).GetPointData().GetScalars().GetRange(0)
expect(shown[1] > 100, "Render() draws the volume into the window (max red %g)" % shown[1])

sys.exit(checks.exit_code())
