"""Guards `import volumegraphics` in pvpython and rendering through the Python wrapping.

The scene is the C++ slice test's (Marschner-Lobb 41^3, trilinear, orthographic, sample
distance 0.02) built from Python; its RenderToImage output must match the same committed
baseline as the C++ test, so the wrapping cannot silently change arguments or defaults. The
normal Render() path must also draw into a window.

usage: pvpython TestVGPythonRender.py -V baseline.png -T tempdir
"""
import sys

import volumegraphics as vg
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkCommonExecutionModel import vtkTrivialProducer
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer,
                                         vtkRenderWindow, vtkVolume, vtkVolumeProperty,
                                         vtkWindowToImageFilter)
from vtkmodules.vtkTestingRendering import vtkTesting

failures = []


def expect(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


expect(hasattr(vg, "vtkVGRayCastMapper") and hasattr(vg, "vtkVGMarschnerLobbSource"),
       "the package exposes the module's classes")

source = vg.vtkVGMarschnerLobbSource()
source.SetDimensions(41, 41, 41)
source.Update()

color = vtkColorTransferFunction()
color.AddRGBPoint(0.0, 0.1, 0.2, 1.0)
color.AddRGBPoint(0.5, 1.0, 1.0, 1.0)
color.AddRGBPoint(1.0, 1.0, 0.2, 0.1)
opacity = vtkPiecewiseFunction()
for x, y in ((0.0, 0.0), (0.3, 0.0), (0.9, 0.35), (1.0, 0.35)):
    opacity.AddPoint(x, y)
prop = vtkVolumeProperty()
prop.SetColor(color)
prop.SetScalarOpacity(opacity)
prop.SetScalarOpacityUnitDistance(0.1)
prop.SetInterpolationTypeToLinear()

mapper = vg.vtkVGRayCastMapper()
mapper.SetInputConnection(source.GetOutputPort())
mapper.SetSampleDistance(0.02)
volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)
renderer = vtkRenderer()
renderer.AddVolume(volume)
camera = renderer.GetActiveCamera()
camera.SetFocalPoint(0, 0, 0)
camera.SetPosition(0, 0, 6)
camera.SetViewUp(0, 1, 0)
camera.Azimuth(35)
camera.Elevation(25)
camera.OrthogonalizeViewUp()
camera.SetViewAngle(30)
camera.SetParallelProjection(True)
camera.SetParallelScale(1.6)
renderer.ResetCameraClippingRange()

out = vtkImageData()
expect(mapper.RenderToImage(renderer, volume, 200, 160, out) == 1, "RenderToImage succeeds")
expect(mapper.GetLastSampleCount() > 0, "samples were taken")

# Premultiplied float RGBA over black -> 8-bit RGB, rounded as the C++ tests do.
rgba = out.GetPointData().GetScalars()
rgb = vtkUnsignedCharArray()
rgb.SetNumberOfComponents(3)
rgb.SetNumberOfTuples(rgba.GetNumberOfTuples())
for p in range(rgba.GetNumberOfTuples()):
    t = rgba.GetTuple4(p)
    rgb.SetTuple3(p, *(int(min(max(c, 0.0), 1.0) * 255.0 + 0.5) for c in t[:3]))
image = vtkImageData()
image.SetDimensions(200, 160, 1)
image.GetPointData().SetScalars(rgb)

testing = vtkTesting()
for arg in sys.argv[1:]:
    testing.AddArgument(arg)
if not testing.IsValidImageSpecified():
    expect(False, "a baseline is given with -V")
else:
    producer = vtkTrivialProducer()
    producer.SetOutput(image)
    expect(testing.RegressionTest(producer, 0.05) == vtkTesting.PASSED,
           "matches the C++ slice test's baseline")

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
window = vtkRenderWindow()
window.SetSize(200, 160)
window.OffScreenRenderingOn()
window.AddRenderer(renderer)
window.Render()
grab = vtkWindowToImageFilter()
grab.SetInput(window)
grab.ReadFrontBufferOff()
grab.Update()
shown = grab.GetOutput().GetPointData().GetScalars().GetRange(0)
expect(shown[1] > 100, "Render() draws the volume into the window (max red %g)" % shown[1])

print("FAILED" if failures else "passed")
sys.exit(1 if failures else 0)
