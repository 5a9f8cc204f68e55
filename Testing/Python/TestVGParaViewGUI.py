"""Run inside the ParaView GUI (paraview --script=THIS --exit) with PV_PLUGIN_PATH naming the
plugin's folder, as `./vg paraview` sets it: the plugin must have loaded by itself, with its
filters, source, reader and the "VG Volume" representation, the plugin manager must list it as
VolumeGraphics, and a VG Volume must render in the GUI's own render view. Writes "passed" or the
failures to the file given in VG_GUI_RESULT."""
import os

from paraview.simple import *
import paraview.servermanager as sm
import volumegraphics  # noqa: F401 (the mappers' Python types, to read their statistics)

failures = []
# What Tools > Manage Plugins lists: the plugin, by its name, loaded from PV_PLUGIN_PATH.
info = sm.vtkSMProxyManager.GetProxyManager().GetPluginManager().GetLocalInformation()
loaded = [info.GetPluginName(i) for i in range(info.GetNumberOfPlugins()) if info.GetPluginLoaded(i)]
if "VolumeGraphics" not in loaded:
    failures.append("the plugin manager lists no loaded plugin VolumeGraphics: %s" % loaded)
pxm = sm.ProxyManager()
for group, name in [("filters", "VGClassify"), ("filters", "VGLabelClassify"),
                    ("sources", "VGMarschnerLobb"), ("sources", "VGNIfTIReader")]:
    if pxm.GetPrototypeProxy(group, name) is None:
        failures.append("%s/%s is not available in the GUI" % (group, name))
if not failures:
    source = VGMarschnerLobb(Dimensions=[24, 24, 24])
    view = GetActiveViewOrCreate("RenderView")
    display = Show(source, view)
    if "VG Volume" not in display.Representation.Available:
        failures.append("'VG Volume' is not among the representations: %s"
                        % display.Representation.Available)
    else:
        display.SetRepresentationType("VG Volume")
        ColorBy(display, ("POINTS", "MarschnerLobb"))
        Render(view)
        rep = display.GetClientSideObject().GetActiveRepresentation()
        mapper = rep.GetActor().GetMapper()
        if not mapper.IsA("vtkVGRayCastMapper") or mapper.GetLastSampleCount() <= 0:
            failures.append("the GUI's VG Volume did not ray cast (%s, %d samples)"
                            % (mapper.GetClassName(), mapper.GetLastSampleCount()))
with open(os.environ["VG_GUI_RESULT"], "w") as out:
    out.write("passed\n" if not failures else "\n".join(failures) + "\n")
