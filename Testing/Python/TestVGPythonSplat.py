"""Guards `volumegraphics.vtkVGSplatMapper()` in pvpython: the wrapped class exists, its
settings round-trip, RenderToImage matches the C++ regression baseline of the same scene (EWA,
orthographic, composite: Marschner-Lobb 33^3 with the tests' property and oblique camera), and
the window path Render() draws the volume into a render window.

usage: pvpython TestVGPythonSplat.py -V baseline.png -T tempdir
"""
import math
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
color = vtkColorTransferFunction()
color.AddRGBPoint(0.0, 0.1, 0.2, 1.0)
color.AddRGBPoint(0.5, 1.0, 1.0, 1.0)
color.AddRGBPoint(1.0, 1.0, 0.2, 0.1)
opacity = vtkPiecewiseFunction()
for x, a in ((0.0, 0.0), (0.3, 0.0), (0.9, 0.35), (1.0, 0.35)):
    opacity.AddPoint(x, a)
prop = vtkVolumeProperty()
prop.SetColor(color)
prop.SetScalarOpacity(opacity)
prop.SetScalarOpacityUnitDistance(0.1)
prop.SetInterpolationTypeToLinear()

mapper = vg.vtkVGSplatMapper()  # defaults, as the C++ test
mapper.SetInputConnection(source.GetOutputPort())
volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)
ren = vtkRenderer()
ren.AddVolume(volume)
camera = ren.GetActiveCamera()
camera.SetFocalPoint(0, 0, 0)
camera.SetPosition(0, 0, 6)
camera.SetViewUp(0, 1, 0)
camera.Azimuth(35)
camera.Elevation(25)
camera.OrthogonalizeViewUp()
camera.SetViewAngle(30)
camera.SetParallelProjection(True)
camera.SetParallelScale(1.6)
ren.ResetCameraClippingRange()

out = vtkImageData()
expect(mapper.RenderToImage(ren, volume, 160, 160, out) == 1, "RenderToImage succeeds")
expect(mapper.GetLastSampleCount() > 0 and mapper.GetVoxelListSize() > 0,
       "splats listed and drawn")

rgba = out.GetPointData().GetScalars()
rgb = vtkUnsignedCharArray()
rgb.SetNumberOfComponents(3)
rgb.SetNumberOfTuples(rgba.GetNumberOfTuples())
for p in range(rgba.GetNumberOfTuples()):
    for c in range(3):
        v = min(max(rgba.GetComponent(p, c), 0.0), 1.0)
        rgb.SetComponent(p, c, math.floor(v * 255.0 + 0.5))
image = vtkImageData()
image.SetDimensions(160, 160, 1)
image.GetPointData().SetScalars(rgb)
testing = vtkTesting()
for arg in sys.argv[1:]:
    testing.AddArgument(arg)
producer = vtkTrivialProducer()
producer.SetOutput(image)
expect(testing.IsValidImageSpecified() and
       testing.RegressionTest(producer, 0.05) == vtkTesting.PASSED,
       "RenderToImage matches the C++ baseline")

window = vtkRenderWindow()
window.SetOffScreenRendering(True)
window.SetSize(120, 120)
window.AddRenderer(ren)
window.Render()
grab = vtkWindowToImageFilter()
grab.SetInput(window)
grab.Update()
pixels = grab.GetOutput().GetPointData().GetScalars()
lit = sum(1 for p in range(pixels.GetNumberOfTuples()) if pixels.GetComponent(p, 0) > 10)
expect(lit > 1000 and mapper.GetLastSampleCount() > 0, "Render() draws into the window (%d pixels)" % lit)

sys.exit(1 if failures else 0)
