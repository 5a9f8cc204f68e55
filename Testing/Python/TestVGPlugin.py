"""The VolumeGraphics ParaView plugin: load it by path, check ParaView knows it as VolumeGraphics,
build the VGMarschnerLobb source through the server manager, check its output and that an
unknown property is refused.

usage: pvpython TestVGPlugin.py PLUGIN_FILE
"""
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, UpdatePipeline

if len(sys.argv) != 2:
    sys.exit(__doc__)
plugin = sys.argv[1]

# remote=False: load into this process (pvpython's built-in server), as a builtin session does.
LoadPlugin(plugin, remote=False, ns=globals())
assert "VGMarschnerLobb" in globals(), "LoadPlugin did not define VGMarschnerLobb"

# The name ParaView's plugin manager shows (Tools > Manage Plugins lists this information).
info = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager().GetLocalInformation()
loaded = [info.GetPluginName(i) for i in range(info.GetNumberOfPlugins()) if info.GetPluginLoaded(i)]
assert "VolumeGraphics" in loaded, "no loaded plugin called VolumeGraphics: %s" % loaded

prototype = servermanager.ProxyManager().GetPrototypeProxy("sources", "VGMarschnerLobb")
assert prototype is not None, "no sources/VGMarschnerLobb proxy definition"
assert prototype.GetXMLLabel() == "VG Marschner-Lobb", prototype.GetXMLLabel()
for name in ("Dimensions", "Alpha", "Frequency"):
    prop = prototype.GetProperty(name)
    assert prop is not None, "missing property " + name
    doc = prop.GetDocumentation()
    assert doc is not None and doc.GetDescription().strip(), "undocumented property " + name
assert prototype.GetDocumentation().GetShortHelp(), "undocumented proxy"

dims = [21, 21, 21]
src = VGMarschnerLobb(Dimensions=dims)  # noqa: F821 (defined by LoadPlugin)
assert list(src.Dimensions) == dims, list(src.Dimensions)
assert abs(src.Alpha - 0.25) < 1e-12 and abs(src.Frequency - 6.0) < 1e-12, (src.Alpha, src.Frequency)
UpdatePipeline(proxy=src)

info = src.GetDataInformation()
npts = info.GetNumberOfPoints()
assert npts == 21 ** 3, "expected %d points, got %d" % (21 ** 3, npts)
array = src.PointData["MarschnerLobb"]
assert array is not None, "no MarschnerLobb point array"
lo, hi = array.GetRange()
assert 0.0 <= lo < hi <= 1.0, "range (%g, %g) outside [0,1]" % (lo, hi)

# The data itself, fetched to the client: same size, same bounds.
data = servermanager.Fetch(src)
assert data.GetNumberOfPoints() == 21 ** 3, data.GetNumberOfPoints()
bounds = data.GetBounds()
assert all(abs(b - e) < 1e-12 for b, e in zip(bounds, (-1, 1, -1, 1, -1, 1))), bounds

# A property the proxy does not have must be refused, as keyword and as attribute.
for attempt in (lambda: VGMarschnerLobb(Dimension=dims),  # noqa: F821
                lambda: setattr(src, "Frequencyy", 3.0)):
    try:
        attempt()
    except AttributeError:
        pass
    else:
        raise AssertionError("a wrong property name was accepted")

print("TestVGPlugin: %d points, MarschnerLobb range [%g, %g]" % (npts, lo, hi))
