"""ParaView's parallel render view (MPI + IceT) shows the VG Volume's pixels unchanged.

Run as `mpirun -np 2 pvbatch TestVGPluginParallel.py PLUGIN_FILE HEAD.nii.gz`. The NIfTI reader is
not parallel-aware, so rank 0 holds the whole head and rank 1 none; a contoured Wavelet, which
ParaView splits by extent over both ranks, stands beside the head as opaque geometry, so IceT has
pieces from both ranks to composite. The check is the serial one of TestVGPluginPipeline: rank 0's
window after compositing against the active mapper's RenderToImage over the black background,
within 1/255 per channel on every pixel the geometry does not cover, for the ray caster in both
projections and the splatter.

FXAA is off. With it on, ParaView's parallel path anti-aliases the composited frame, volumes
included (vtkSynchronizedRenderers::PushImageToScreen), while the serial renderer applies it
before the volumes (vtkOpenGLRenderer: "Volumes don't need AA"); what that does to our volume and
to ParaView's own 'Volume' representation is measured and printed at the end, not asserted.

usage: mpirun -np 2 pvbatch TestVGPluginParallel.py PLUGIN_FILE HEAD.nii.gz
"""
import sys

import numpy
import volumegraphics as vg
from vg_test_scene import Checks, black_render_view, check_both_projections, view_pixels  # noqa: F401 (also makes the mapper classes known to the wrapping)
from paraview import servermanager
from paraview.simple import (ColorBy, Contour, GetColorTransferFunction,
                             GetOpacityTransferFunction, Hide, LoadPlugin, OpenDataFile, Render,
                             Show, Transform, Wavelet)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData

checks = Checks()
expect = checks.expect


plugin, head_file = sys.argv[1:3]
LoadPlugin(plugin, remote=False, ns=globals())
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
expect(ranks == 2, "the script runs on 2 MPI ranks (%d)" % ranks)

reader = OpenDataFile(head_file)
array_name = reader.PointData.keys()[0]
view = black_render_view(181, 143)
view.UseFXAA = 0

display = Show(reader, view)
display.SetRepresentationType("VG Volume")
ColorBy(display, ("POINTS", array_name))
lut = GetColorTransferFunction(array_name)
lut.RGBPoints = [0, 0, 0, 0, 60, 0.9, 0.6, 0.5, 255, 1, 1, 1]
pwf = GetOpacityTransferFunction(array_name)
pwf.Points = [0, 0, 0.5, 0, 40, 0, 0.5, 0, 80, 0.6, 0.5, 0, 255, 0.9, 0.5, 0]
display.ScalarOpacityUnitDistance = 2.0

# Opaque geometry from both ranks: the Wavelet's extent is split between them.
wavelet = Wavelet()
wavelet.WholeExtent = [-10, 10, -10, 10, -10, 10]
surface = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])
moved = Transform(Input=surface)
moved.Transform.Translate = [90, 20, 90]
moved.Transform.Scale = [1.5, 1.5, 1.5]
geometry = Show(moved, view)
ColorBy(geometry, None)
geometry.DiffuseColor = [0.2, 0.8, 0.3]
geometry.AmbientColor = [0.2, 0.8, 0.3]

view.CameraPosition = [-600, 108, 90]
view.CameraFocalPoint = [90, 108, 90]
view.CameraViewUp = [0, 0, 1]
view.CameraViewAngle = 30
Render(view)

rep = display.GetClientSideObject().GetActiveRepresentation()


def grab_window():
    return view_pixels(view)


def computed_pixels():
    """The active mapper's RenderToImage of this renderer and volume, over black, in 8 bits."""
    renderer = view.GetRenderer()
    width, height = renderer.GetSize()
    image = vtkImageData()
    ok = rep.GetActor().GetMapper().RenderToImage(renderer, rep.GetActor(), width, height, image)
    if ok != 1:
        return None
    rgba = vtk_to_numpy(image.GetPointData().GetScalars())
    return numpy.floor(numpy.clip(rgba[:, :3], 0, 1) * 255 + 0.5)


def geometry_mask():
    """Pixels the opaque geometry covers: where the window differs from the same frame with the
    volume hidden (the geometry is green; the volume alone is grey-orange)."""
    Hide(reader, view)
    Render(view)
    alone = grab_window()
    display.Visibility = 1
    Render(view)
    return alone.max(axis=1) > 0


def window_matches(what):
    shown = grab_window()
    expected = computed_pixels()
    covered_by_geometry = geometry_mask()
    if expected is None or expected.shape != shown.shape:
        expect(False, "%s: RenderToImage gives an image of the window's size" % what)
        return
    volume_only = ~covered_by_geometry
    worst = float(numpy.abs(shown - expected)[volume_only].max())
    volume_pixels = int((expected.max(axis=1) > 0)[volume_only].sum())
    geometry_pixels = int(covered_by_geometry.sum())
    expect(worst <= 1 and volume_pixels > 1000 and geometry_pixels > 100,
           "%s: the parallel view shows the mapper's pixels (worst %g/255 over %d volume pixels; "
           "%d geometry pixels composited beside it)" % (what, worst, volume_pixels,
                                                         geometry_pixels))


check_both_projections(view, Render, window_matches, "ray caster")
display.Technique = "Splat"
Render(view)
expect(rep.GetActor().GetMapper().IsA("vtkVGSplatMapper"), "Technique Splat renders with the splatter")
window_matches("splatter, perspective")
display.Technique = "Ray Cast"

# Measured, not asserted: what ParaView's parallel FXAA does to a volume, ours and its own.
Hide(moved, view)


def fxaa_change(show):
    view.UseFXAA = 0
    Render(view)
    off = grab_window()
    view.UseFXAA = 1
    Render(view)
    on = grab_window()
    view.UseFXAA = 0
    changed = numpy.abs(on - off).max(axis=1)
    return int((changed > 1).sum()), float(changed.max()), int((off.max(axis=1) > 0).sum())


n, worst, covered = fxaa_change(display)
print("measured: FXAA in the parallel view changes %d of %d pixels of the VG Volume, by up to %g/255"
      % (n, covered, worst))
display.SetRepresentationType("Volume")
n, worst, covered = fxaa_change(display)
print("measured: FXAA in the parallel view changes %d of %d pixels of ParaView's Volume, by up to "
      "%g/255" % (n, covered, worst))

# Exit only on failure: a sys.exit on rank 0 while the other rank waits in MPI_Finalize's
# barrier ends the job abnormally.
if checks.exit_code():
    sys.exit(1)
