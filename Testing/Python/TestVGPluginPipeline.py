"""The VolumeGraphics plugin in a ParaView pipeline, run by pvbatch: NIfTI reader -> VG Classify
(checked byte for byte against vtkVGClassifier run directly on the same data with the same
ParaView colour map and opacity function), reader -> VG Label Classify with a categorical colour
map, and reader -> Show as 'VG Volume', compared with a committed baseline. Guards against the
plugin's proxies not reaching the VTK objects: a property that did not arrive (transfer
functions, blend mode, sample distance, early termination, opacity model, compositing order) or
a representation that renders with ParaView's own mapper fails here. Also checks that ParaView's
render view shows the mapper's pixels unchanged: the view's window against RenderToImage of the
same renderer and volume, within 1/255, for both mappers and both projections.

usage: pvbatch TestVGPluginPipeline.py PLUGIN_FILE HEAD.nii.gz LABELS.nii.gz -V baseline.png -T tempdir
"""
import os
import sys

import volumegraphics as vg
from vg_test_scene import Checks, black_render_view, check_both_projections, view_pixels
from paraview import servermanager
from paraview.simple import (ColorBy, GetColorTransferFunction,
                             GetOpacityTransferFunction, LoadPlugin, OpenDataFile, Render,
                             SaveScreenshot, Show)
from vtkmodules.vtkCommonExecutionModel import vtkTrivialProducer
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkRenderingCore import vtkVolumeProperty
from vtkmodules.vtkTestingRendering import vtkTesting

checks = Checks()
expect = checks.expect


plugin, head_file, label_file = sys.argv[1:4]
testing = vtkTesting()
for arg in sys.argv[4:]:
    testing.AddArgument(arg)
temp_dir = testing.GetTempDirectory()

LoadPlugin(plugin, remote=False, ns=globals())
pxm = servermanager.ProxyManager()
for group, name, label in (("filters", "VGClassify", "VG Classify"),
                           ("filters", "VGLabelClassify", "VG Label Classify"),
                           ("sources", "VGNIfTIReader", "NIfTI Reader (VG)")):
    proto = pxm.GetPrototypeProxy(group, name)
    expect(proto is not None and proto.GetXMLLabel() == label, "%s/%s is '%s'" % (group, name, label))
    if proto is None:
        continue
    undocumented = []
    it = proto.NewPropertyIterator()
    it.Begin()
    while not it.IsAtEnd():
        doc = it.GetProperty().GetDocumentation()
        if not it.GetProperty().GetIsInternal() and (doc is None or not doc.GetDescription().strip()):
            undocumented.append(it.GetKey())
        it.Next()
    expect(not undocumented and proto.GetDocumentation().GetShortHelp(),
           "%s and its properties are documented (missing: %s)" % (name, undocumented))

# --- reader -> VG Classify ------------------------------------------------------------------
reader = OpenDataFile(head_file)
expect(reader is not None and reader.GetXMLName() == "VGNIfTIReader",
       "OpenDataFile picks the plugin's NIfTI reader for .nii.gz")
reader.UpdatePipeline()
array_name = reader.PointData.keys()[0]

lut = GetColorTransferFunction(array_name)
lut.RGBPoints = [0, 0.0, 0.0, 0.0, 60, 0.9, 0.45, 0.3, 120, 1.0, 0.9, 0.8, 255, 1.0, 1.0, 1.0]
lut.ColorSpace = "RGB"
pwf = GetOpacityTransferFunction(array_name)
pwf.Points = [0, 0.0, 0.5, 0.0, 40, 0.0, 0.5, 0.0, 90, 0.3, 0.5, 0.0, 255, 0.8, 0.5, 0.0]

classify = VGClassify(Input=reader, ColorMap=lut, OpacityFunction=pwf)  # noqa: F821
expect(list(classify.Scalars) == ["POINTS", array_name], "Scalars defaults to the reader's array")
classify.UpdatePipeline()
rgba_info = classify.PointData["RGBA"]
expect(rgba_info is not None and rgba_info.GetNumberOfComponents() == 4,
       "VG Classify writes a 4-component RGBA point array")

out = servermanager.Fetch(classify)
head = servermanager.Fetch(reader)
direct = vg.vtkVGClassifier()
direct.SetInputData(head)
prop = vtkVolumeProperty()
prop.SetColor(lut.GetClientSideObject())
prop.SetScalarOpacity(pwf.GetClientSideObject())
direct.SetVolumeProperty(prop)
direct.Update()
got = out.GetPointData().GetArray("RGBA")
want = direct.GetOutput().GetPointData().GetArray("RGBA")
same = (got is not None and got.GetDataType() == want.GetDataType() == 3 and
        got.GetNumberOfTuples() == want.GetNumberOfTuples() == head.GetNumberOfPoints())
if same:
    from vtkmodules.util.numpy_support import vtk_to_numpy
    g, w = vtk_to_numpy(got), vtk_to_numpy(want)
    same = bool((g == w).all())
    scalars = vtk_to_numpy(head.GetPointData().GetScalars())
    # Plausibility against the functions themselves: transparent below 40, opaque-ish tissue
    # only where the opacity function says so (0.8 * 255 at most).
    expect(int(g[scalars < 40, 3].max()) == 0 and int(g[:, 3].max()) <= 204 and
           int(g[scalars > 200, 3].min()) >= int(0.3 * 255),
           "alpha follows the opacity function (0 below 40, at most 0.8, high in bright tissue)")
expect(same, "VG Classify's unsigned char RGBA equals vtkVGClassifier's on the same data, byte for byte")

# The filter's own colour map and opacity function: ParaView's defaults span [0, 1], which
# would give every voxel above 1 the same colour and opacity; they must span the array's range,
# whether or not the input has executed before the filter is created (pvpython does not run it).
# The functions a user gives are used as given (checked byte for byte above).
from vtkmodules.util.numpy_support import vtk_to_numpy
lo, hi = head.GetScalarRange()
head_scalars = vtk_to_numpy(head.GetPointData().GetScalars())
for when, source in (("executed input", reader), ("input not yet executed", OpenDataFile(head_file))):
    own = VGClassify(Input=source)  # noqa: F821
    cx, ox = own.ColorMap.RGBPoints[0::4], own.OpacityFunction.Points[0::4]
    expect(list(own.Scalars) == ["POINTS", array_name] and
           abs(cx[0] - lo) < 1e-9 and abs(cx[-1] - hi) < 1e-9 and
           abs(ox[0] - lo) < 1e-9 and abs(ox[-1] - hi) < 1e-9,
           "%s: the filter's own colour map (%g .. %g) and opacity function (%g .. %g) span the "
           "array's range (%g .. %g)" % (when, cx[0], cx[-1], ox[0], ox[-1], lo, hi))
    own.UpdatePipeline()
    own_rgba = vtk_to_numpy(servermanager.Fetch(own).GetPointData().GetArray("RGBA")).astype(float)
    dark = own_rgba[(head_scalars > 0.15 * hi) & (head_scalars < 0.25 * hi)].mean(axis=0)
    bright = own_rgba[head_scalars > 0.9 * hi].mean(axis=0)
    expect(abs(dark - bright)[:3].max() > 40 and bright[3] - dark[3] > 100,
           "%s: dark and bright tissue get different colours and opacities by default "
           "(mean RGBA %s against %s)" % (when, dark.round(), bright.round()))
own.OutputScalarType = "Float"
own.UpdatePipeline()
expect(own.PointData["RGBA"].GetDataType() == 10, "OutputScalarType Float gives float RGBA")

# --- reader -> VG Label Classify -------------------------------------------------------------
labels = OpenDataFile(label_file)
labels.UpdatePipeline()
label_name = labels.PointData.keys()[0]
categories = GetColorTransferFunction("VGTestLabels")
categories.InterpretValuesAsCategories = 1
categories.Annotations = ["1", "left precentral", "2", "right precentral"]
categories.IndexedColors = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
label_classify = VGLabelClassify(Input=labels, ColorMap=categories)  # noqa: F821
label_classify.UpdatePipeline()
lab = servermanager.Fetch(labels)
lab_out = servermanager.Fetch(label_classify).GetPointData().GetArray("RGBA")
if lab_out is None:
    expect(False, "VG Label Classify writes RGBA")
else:
    from vtkmodules.util.numpy_support import vtk_to_numpy
    lv = vtk_to_numpy(lab.GetPointData().GetScalars())
    lo = vtk_to_numpy(lab_out)
    left, right, other = lv == 1, lv == 2, (lv != 1) & (lv != 2)
    expect(left.any() and right.any() and
           (lo[left] == [255, 0, 0, 255]).all() and (lo[right] == [0, 0, 255, 255]).all() and
           (lo[other] == 0).all(),
           "VG Label Classify: annotated labels get their indexed colours, all others (0,0,0,0)")

# --- reader -> Show as VG Volume -------------------------------------------------------------
view = black_render_view(240, 240)
display = Show(reader, view)
display.SetRepresentationType("VG Volume")
ColorBy(display, ("POINTS", array_name))
display.LookupTable = lut
display.ScalarOpacityFunction = pwf
display.ScalarOpacityUnitDistance = 2.0
view.CameraPosition = [-600, 108, 90]
view.CameraFocalPoint = [90, 108, 90]
view.CameraViewUp = [0, 0, 1]
view.CameraParallelProjection = 0
view.CameraViewAngle = 30
Render(view)

rep = display.GetClientSideObject().GetActiveRepresentation()
mapper = rep.GetActor().GetMapper()
expect(mapper is not None and mapper.IsA("vtkVGRayCastMapper"),
       "VG Volume renders with vtkVGRayCastMapper (%s)" % (mapper.GetClassName() if mapper else None))
expect(mapper.GetLastSampleCount() > 0, "the ray caster took samples")
property_used = rep.GetActor().GetProperty()
expect(property_used.GetRGBTransferFunction(0) is lut.GetClientSideObject() and
       property_used.GetScalarOpacity(0) is pwf.GetClientSideObject(),
       "the representation's colour map and opacity function are ParaView's")



def window_matches_render_to_image(what):
    """The view's window, as rendered, against the active mapper's RenderToImage of the same
    renderer and volume composited over the black background and rounded to 8 bits."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import numpy
    shown = view_pixels(view)
    renderer = view.GetRenderer()
    width, height = renderer.GetSize()
    computed = vtkImageData()
    active = rep.GetActor().GetMapper()
    ok = active.RenderToImage(renderer, rep.GetActor(), width, height, computed) == 1
    rgba = vtk_to_numpy(computed.GetPointData().GetScalars())
    expected = numpy.floor(numpy.clip(rgba[:, :3], 0, 1) * 255 + 0.5)
    same_size = ok and shown.shape == expected.shape
    worst = float(numpy.abs(shown - expected).max()) if same_size else float("inf")
    covered = int((expected.max(axis=1) > 0).sum()) if same_size else 0
    expect(same_size and worst <= 1 and covered > 1000,
           "%s: the render view shows the mapper's pixels (worst %g/255 over %d covered pixels)"
           % (what, worst, covered))


check_both_projections(view, Render, window_matches_render_to_image, "ray caster")

shot = os.path.join(temp_dir, "VGPluginVolume.png")
SaveScreenshot(shot, view, ImageResolution=[240, 240])
png = vtkPNGReader()
png.SetFileName(shot)
png.Update()
if not testing.IsValidImageSpecified():
    expect(False, "a baseline is given with -V")
else:
    producer = vtkTrivialProducer()
    producer.SetOutput(png.GetOutput())
    expect(testing.RegressionTest(producer, 0.05) == vtkTesting.PASSED,
           "the VG Volume screenshot matches the baseline")

# Each ray-cast property reaches the mapper, and a property that changes the picture does.
before = mapper.GetLastSampleCount()
expect(display.ExactExtremum[0] == 1 if hasattr(display.ExactExtremum, "__getitem__")
       else display.ExactExtremum == 1, "ExactExtremum is on by default, as in the mapper")
display.ExactExtremum = 0  # the sampled search: the sample distance matters
display.VGBlendMode = "Maximum Intensity"
display.SampleDistance = 1.5
display.EarlyRayTerminationOpacity = 0.9
display.OpacityModel = "Taylor"
display.CompositeOrder = "Back To Front"
Render(view)
expect(mapper.GetBlendMode() == 1, "VGBlendMode reaches the mapper")
expect(abs(mapper.GetSampleDistance() - 1.5) < 1e-12, "SampleDistance reaches the mapper")
expect(abs(mapper.GetEarlyRayTerminationOpacity() - 0.9) < 1e-12,
       "EarlyRayTerminationOpacity reaches the mapper")
expect(mapper.GetOpacityModel() == 1, "OpacityModel reaches the mapper")
expect(mapper.GetCompositeOrder() == 1, "CompositeOrder reaches the mapper")
expect(mapper.GetLastSampleCount() != before,
       "a new sample distance changes the number of samples (%d -> %d)"
       % (before, mapper.GetLastSampleCount()))
sampledCount = mapper.GetLastSampleCount()
display.ExactExtremum = 1
Render(view)
expect(mapper.GetExactExtremum() and mapper.GetLastSampleCount() != sampledCount,
       "ExactExtremum reaches the mapper (MIP counts cells, not samples: %d -> %d)"
       % (sampledCount, mapper.GetLastSampleCount()))
display.ExactExtremum = 0
display.ExtremumRefinement = 2
Render(view)
expect(mapper.GetExtremumRefinement() == 2 and mapper.GetLastSampleCount() > sampledCount,
       "ExtremumRefinement reaches the mapper (2 more samples per level per ray: %d -> %d)"
       % (sampledCount, mapper.GetLastSampleCount()))
display.ExtremumRefinement = 0

# Technique: Splat renders with the splatter, with the splat properties.
display.Technique = "Splat"
display.SplatMode = "Axis Aligned Sheets"
display.KernelRadius = 2.5
Render(view)
active = rep.GetActor().GetMapper()
expect(active.IsA("vtkVGSplatMapper"), "Technique Splat renders with %s" % active.GetClassName())
expect(active.GetSplatMode() == 0 and abs(active.GetKernelRadius() - 2.5) < 1e-12,
       "SplatMode and KernelRadius reach the splatter")
expect(active.GetLastSampleCount() > 0, "the splatter drew splats (%d)" % active.GetLastSampleCount())
window_matches_render_to_image("splatter, perspective")
display.Technique = "Ray Cast"
Render(view)
expect(rep.GetActor().GetMapper() is mapper and mapper.GetBlendMode() == 1,
       "back to Ray Cast: the same ray caster, settings kept")

sys.exit(checks.exit_code())
