"""ParaView pipeline: MRI head -> VG Classify -> slice of the RGBA result -> screenshot.

usage: pvbatch pv_classify_head.py [PLUGIN] ch2.nii.gz OUT.png   (PLUGIN or $VG_PLUGIN)
"""
from paraview.simple import GetColorTransferFunction, GetOpacityTransferFunction, OpenDataFile, Show

import vg_pv_example as ex

plugin, volume, screenshot = ex.parse_args(__doc__, 2)
ex.load_plugin(plugin, globals())

head = OpenDataFile(volume)  # the plugin's NIfTI reader
head.UpdatePipeline()
name = head.PointData.keys()[0]
color = GetColorTransferFunction(name)
color.ApplyPreset("Inferno (matplotlib)", True)
color.RescaleTransferFunction(0.0, 255.0)
opacity = GetOpacityTransferFunction(name)
opacity.Points = [0, 0.0, 0.5, 0.0, 40, 0.0, 0.5, 0.0, 255, 1.0, 0.5, 0.0]
classified = VGClassify(Input=head, ColorMap=color, OpacityFunction=opacity)  # noqa: F821

view = ex.render_view(400, 400)
display = Show(classified, view)
display.SetRepresentationType("Slice")
display.ColorArrayName = ["POINTS", "RGBA"]
display.MapScalars = 0  # the RGBA bytes are the colours
display.SliceMode = "YZ Plane"
view.CameraPosition = [-500, 108, 90]
view.CameraFocalPoint = [90, 108, 90]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
ex.save_and_check(view, screenshot, background=[82, 87, 110], min_fraction=0.1)
