"""What the pvpython tests share: a pass/fail recorder, the C++ tests' Marschner-Lobb property and
oblique camera (Testing/Cxx/vgTestScenes.h) and a volume scene of them, a render view's check
in both projections, the float RGBA -> 8-bit RGB rounding of
vgtest::ToRGB8, the baseline comparison through vtkTesting, and a window capture."""
import math

from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkCommonExecutionModel import vtkTrivialProducer
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkRenderWindow,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)
from vtkmodules.vtkTestingRendering import vtkTesting


class Checks:
    """Prints each check and remembers the failures."""

    def __init__(self):
        self.failures = []

    def expect(self, ok, what):
        print(("ok: " if ok else "FAILED: ") + what)
        if not ok:
            self.failures.append(what)

    def exit_code(self):
        print("FAILED" if self.failures else "passed")
        return 1 if self.failures else 0


def marschner_lobb_property():
    """Blue -> white -> red ramp, opacity rising over [0.3, 0.9], unit distance 0.1, trilinear."""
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
    return prop


def volume_scene(mapper, prop, parallel):
    """A vtkVolume of mapper and prop in a new renderer, seen by the oblique camera; returns
    (volume, renderer), the scene the C++ tests render with RenderToImage."""
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    oblique_camera(renderer, parallel)
    return volume, renderer


def check_both_projections(view, render, check, technique, parallel_scale=110):
    """check(what) on a ParaView render view with its perspective camera, then with a parallel
    one of parallel_scale, and back to perspective (rendered again with render(view))."""
    check(technique + ", perspective")
    view.CameraParallelProjection = 1
    view.CameraParallelScale = parallel_scale
    render(view)
    check(technique + ", parallel")
    view.CameraParallelProjection = 0
    render(view)


def oblique_camera(renderer, parallel):
    """The [-1,1]^3 box from azimuth 35, elevation 25, clipping range reset."""
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(0, 0, 6)
    camera.SetViewUp(0, 1, 0)
    camera.Azimuth(35)
    camera.Elevation(25)
    camera.OrthogonalizeViewUp()
    camera.SetViewAngle(30)
    camera.SetParallelProjection(parallel)
    camera.SetParallelScale(1.6)
    renderer.ResetCameraClippingRange()


def to_rgb8(rgba_image):
    """Premultiplied float RGBA composited over black, rounded to 8-bit RGB."""
    rgba = rgba_image.GetPointData().GetScalars()
    rgb = vtkUnsignedCharArray()
    rgb.SetNumberOfComponents(3)
    rgb.SetNumberOfTuples(rgba.GetNumberOfTuples())
    for p in range(rgba.GetNumberOfTuples()):
        for c in range(3):
            v = min(max(rgba.GetComponent(p, c), 0.0), 1.0)
            rgb.SetComponent(p, c, math.floor(v * 255.0 + 0.5))
    image = vtkImageData()
    image.SetDimensions(rgba_image.GetDimensions())
    image.GetPointData().SetScalars(rgb)
    return image


def matches_baseline(image, argv):
    """vtkTesting's comparison with the baseline of "-V file" in argv; False without one."""
    testing = vtkTesting()
    for arg in argv:
        testing.AddArgument(arg)
    if not testing.IsValidImageSpecified():
        return False
    producer = vtkTrivialProducer()
    producer.SetOutput(image)
    return testing.RegressionTest(producer, 0.05) == vtkTesting.PASSED


def render_window_image(renderer, width, height):
    """Renders `renderer` in an offscreen window of the given size; the captured image."""
    window = vtkRenderWindow()
    window.SetSize(width, height)
    window.OffScreenRenderingOn()
    window.AddRenderer(renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    return grab.GetOutput()


def view_pixels(view):
    """The render window of a ParaView view as it stands (not rendered again): an (N, 3) float
    array of its 8-bit RGB pixels, bottom row first."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    grab = vtkWindowToImageFilter()
    grab.SetInput(view.GetRenderWindow())
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    grab.Update()
    return vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).astype(float)


def black_render_view(width, height):
    """A ParaView render view of the given size on a black background without the orientation
    axes (the examples' render_view, one definition): the window then holds only what the tests
    draw."""
    import os
    import sys
    examples = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Examples",
                            "Python")
    if examples not in sys.path:
        sys.path.append(examples)
    import vg_pv_example
    return vg_pv_example.render_view(width, height, black=True)
