"""Volume rendering of an MRI head with plain VTK and VolumeGraphics' CPU ray caster.

The pipeline is ordinary VTK (vtkmodules): a NIfTI reader, a colour and an opacity transfer
function in a vtkVolumeProperty, a vtkVolume and a vtkRenderer with its camera. The only
VolumeGraphics piece is the mapper, vtkVGRayCastMapper, whose RenderToImage() renders what the
camera sees into a float RGBA image without OpenGL or a window; the script writes it as a PNG.

The transfer function is the "ramp-ch2-values" preset of Testing/Data/CLI/presets.json and the
camera is `vg render`'s default view, so the PNG equals
    ./vg render ch2.nii.gz -o out.png --tf Testing/Data/CLI/presets.json \
        --preset ramp-ch2-values --tf-range preset
pixel for pixel (the test VG.Python.RenderHead checks that).

usage: ./vg python Examples/Python/vtk_render_head.py [VOLUME.nii.gz] [-o OUT.png] [--size WxH]
"""
import argparse
import math
import sys
import time

import numpy as np
import volumegraphics
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkIOImage import vtkNIFTIImageReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkVolume,
                                         vtkVolumeProperty)

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("volume", nargs="?", default="/usr/share/mricron/templates/ch2.nii.gz")
parser.add_argument("-o", "--output", default="head.png")
parser.add_argument("--size", default="512x512", help="WIDTHxHEIGHT")
args = parser.parse_args()
width, height = (int(v) for v in args.size.split("x"))

reader = vtkNIFTIImageReader()
reader.SetFileName(args.volume)
reader.Update()
head = reader.GetOutput()
if head.GetNumberOfPoints() == 0:
    sys.exit("cannot read %s" % args.volume)

# Colour and opacity over ch2's values (0..254): dark and transparent background, blue soft
# tissue, warm bright tissue. Opacity is per voxel (unit distance = the 1 mm spacing).
color = vtkColorTransferFunction()
opacity = vtkPiecewiseFunction()
for value, r, g, b, alpha in ((0.0, 0.0, 0.0, 0.0, 0.0), (63.5, 0.2, 0.4, 0.8, 0.0),
                              (127.0, 0.9, 0.8, 0.6, 0.25), (190.5, 1.0, 0.6, 0.3, 0.5),
                              (254.0, 1.0, 1.0, 1.0, 0.75)):
    color.AddRGBPoint(value, r, g, b)
    opacity.AddPoint(value, alpha)
prop = vtkVolumeProperty()
prop.SetColor(color)
prop.SetScalarOpacity(opacity)
prop.SetScalarOpacityUnitDistance(min(head.GetSpacing()))
prop.SetInterpolationTypeToLinear()

mapper = volumegraphics.vtkVGRayCastMapper()
mapper.SetInputData(head)
volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)
renderer = vtkRenderer()
renderer.AddVolume(volume)

# Look at the centre along -y with +z up (the face of a RAS-oriented head), far enough for the
# bounding sphere to fill the 30 degree view, as vtkRenderer.ResetCamera would place it.
bounds = volume.GetBounds()
centre = [0.5 * (bounds[2 * i] + bounds[2 * i + 1]) for i in range(3)]
radius = 0.5 * math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)))
distance = radius / math.sin(math.radians(15.0))
camera = renderer.GetActiveCamera()
camera.SetFocalPoint(centre)
camera.SetPosition(centre[0], centre[1] + distance, centre[2])
camera.SetViewUp(0, 0, 1)
camera.SetViewAngle(30.0)
camera.SetParallelScale(radius)
camera.Azimuth(0.0)
camera.Elevation(0.0)
camera.OrthogonalizeViewUp()
camera.Zoom(1.0)
renderer.ResetCameraClippingRange(bounds)

rgba = vtkImageData()
start = time.perf_counter()
if not mapper.RenderToImage(renderer, volume, width, height, rgba):
    sys.exit("rendering failed")
print("done      %.3f s (ray casting %.3f s), %d samples"
      % (time.perf_counter() - start, mapper.GetLastRenderTimeInSeconds(),
         mapper.GetLastSampleCount()))

# Premultiplied RGBA over a black background is its RGB; rounded to 8 bits.
pixels = vtk_to_numpy(rgba.GetPointData().GetScalars()).astype(np.float64)
rgb = (np.clip(pixels[:, :3], 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
image = vtkImageData()
image.SetDimensions(width, height, 1)
image.GetPointData().SetScalars(numpy_to_vtk(rgb, deep=True))
writer = vtkPNGWriter()
writer.SetFileName(args.output)
writer.SetInputData(image)
writer.Write()
print("wrote     %s" % args.output)
