"""ParaView pipeline: AAL atlas -> VG Label Classify with a categorical colour map (every third
region coloured, the rest left out) -> slice of the RGBA result -> screenshot.

usage: pvbatch pv_label_map.py [PLUGIN] aal.nii.gz OUT.png   (PLUGIN or $VG_PLUGIN)
"""
import colorsys

from paraview.simple import GetColorTransferFunction, OpenDataFile, Show

import vg_pv_example as ex

plugin, volume, screenshot = ex.parse_args(__doc__, 2)
ex.load_plugin(plugin, globals())

atlas = OpenDataFile(volume)
atlas.UpdatePipeline()
first, last = (int(v) for v in atlas.PointData[atlas.PointData.keys()[0]].GetRange())
regions = list(range(max(first, 1), last + 1, 3))
categories = GetColorTransferFunction("AALRegions")
categories.InterpretValuesAsCategories = 1
categories.Annotations = [x for r in regions for x in (str(r), "region %d" % r)]
categories.IndexedColors = [c for i, _ in enumerate(regions)
                            for c in colorsys.hsv_to_rgb((0.61 * i) % 1.0, 0.8, 1.0)]
labelled = VGLabelClassify(Input=atlas, ColorMap=categories)  # noqa: F821

view = ex.render_view(400, 400, black=True)
display = Show(labelled, view)
display.SetRepresentationType("Slice")
display.ColorArrayName = ["POINTS", "RGBA"]
display.MapScalars = 0
view.CameraPosition = [90, 108, 600]
view.CameraFocalPoint = [90, 108, 90]
view.CameraViewUp = [0, 1, 0]
view.ResetCamera()
ex.save_and_check(view, screenshot, background=[0, 0, 0], min_fraction=0.03)
