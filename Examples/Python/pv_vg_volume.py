"""ParaView pipeline: MRI head -> Show as 'VG Volume' (our ray caster) with a colour preset,
maximum intensity projection -> screenshot.

usage: pvbatch pv_vg_volume.py [PLUGIN] ch2.nii.gz OUT.png   (PLUGIN or $VG_PLUGIN)
"""
from paraview.simple import ColorBy, GetOpacityTransferFunction, OpenDataFile, Show

import vg_pv_example as ex

plugin, volume, screenshot = ex.parse_args(__doc__, 2)
ex.load_plugin(plugin, globals())

head = OpenDataFile(volume)
head.UpdatePipeline()
name = head.PointData.keys()[0]

view = ex.render_view(400, 400)
display = Show(head, view)
display.SetRepresentationType("VG Volume")
ColorBy(display, ("POINTS", name))
display.LookupTable.ApplyPreset("X Ray", True)
display.LookupTable.RescaleTransferFunction(0.0, 255.0)
opacity = GetOpacityTransferFunction(name)
opacity.Points = [0, 0.0, 0.5, 0.0, 255, 1.0, 0.5, 0.0]
display.ScalarOpacityFunction = opacity
display.VGBlendMode = "Maximum Intensity"
display.SampleDistance = 1.0  # world units (mm): half the default's cost
view.CameraPosition = [90, 108, 700]
view.CameraFocalPoint = [90, 108, 90]
view.CameraViewUp = [0, 1, 0]
ex.save_and_check(view, screenshot, background=[82, 87, 110], min_fraction=0.2)
