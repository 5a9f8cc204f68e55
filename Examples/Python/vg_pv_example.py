"""What the ParaView example scripts share: loading the plugin and checking a screenshot.

The plugin file comes from the first command-line argument or the VG_PLUGIN environment variable
(the path of the plugin VolumeGraphics.so, e.g. build/lib/paraview-5.11/plugins/VolumeGraphics/).
"""
import os
import sys

from paraview.simple import CreateRenderView, LoadPlugin


def parse_args(usage, count):
    """PLUGIN (or $VG_PLUGIN) followed by `count` more arguments."""
    args = sys.argv[1:]
    if len(args) == count and os.environ.get("VG_PLUGIN"):
        args = [os.environ["VG_PLUGIN"]] + args
    if len(args) != count + 1:
        sys.exit(usage)
    return args


def load_plugin(path, namespace):
    LoadPlugin(path, remote=False, ns=namespace)


def render_view(width, height, black=False):
    """A ParaView render view of the given size without the orientation axes, so that the window
    holds only what the script draws; with `black`, on a black background (the colour palette's
    override off where ParaView has it)."""
    view = CreateRenderView()
    view.ViewSize = [width, height]
    view.OrientationAxesVisibility = 0
    if black:
        view.Background = [0, 0, 0]
        try:
            view.UseColorPaletteForBackground = 0
        except AttributeError:
            pass
    return view


def save_and_check(view, path, background, min_fraction, size=(400, 400)):
    """Renders `view`, saves it to `path` at `size` and checks it (check_screenshot)."""
    from paraview.simple import Render, SaveScreenshot
    Render(view)
    SaveScreenshot(path, view, ImageResolution=list(size))
    return check_screenshot(path, background, min_fraction)


def check_screenshot(path, background, min_fraction):
    """Exit non-zero unless `path` is a PNG in which at least `min_fraction` of the pixels differ
    from the `background` RGB (0-255) by more than 8 levels; returns that fraction."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    if not os.path.isfile(path):
        sys.exit("no screenshot written at " + path)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
    differs = (abs(pixels - background) > 8).any(axis=1)
    fraction = float(differs.mean())
    print("%s: %.1f%% of the pixels show data" % (path, 100 * fraction))
    if fraction < min_fraction:
        sys.exit("the screenshot is (nearly) blank: %.3f < %.3f" % (fraction, min_fraction))
    return fraction
