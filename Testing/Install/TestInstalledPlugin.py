"""The installed ParaView plugin, loaded by pvpython from the install prefix: it is called
VolumeGraphics, its proxies work, and the libVolumeGraphics it runs with is the prefix's (its
RPATH finds the installed library, not the build tree's).

usage: pvpython TestInstalledPlugin.py PREFIX/lib/paraview-X.Y/plugins/VolumeGraphics/VolumeGraphics.so PREFIX
"""
import os
import sys

from paraview.modules.vtkRemotingCore import vtkPVPluginTracker
from paraview.simple import LoadPlugin, UpdatePipeline

if len(sys.argv) != 3:
    sys.exit(__doc__)
plugin, prefix = sys.argv[1], os.path.realpath(sys.argv[2])

LoadPlugin(plugin, remote=False, ns=globals())
tracker = vtkPVPluginTracker.GetInstance()
loaded = [tracker.GetPluginName(i) for i in range(tracker.GetNumberOfPlugins())
          if tracker.GetPluginLoaded(i)]
assert "VolumeGraphics" in loaded, "no loaded plugin called VolumeGraphics: %s" % loaded

source = VGMarschnerLobb(Dimensions=[9, 9, 9])  # noqa: F821 (defined by LoadPlugin)
UpdatePipeline(proxy=source)
assert source.GetDataInformation().GetNumberOfPoints() == 9 ** 3

# What the dynamic loader picked: every VolumeGraphics library mapped into this process.
with open("/proc/self/maps") as maps:
    mapped = {os.path.realpath(line.split()[-1]) for line in maps
              if "libVolumeGraphics" in line or "/VolumeGraphics.so" in line}
outside = sorted(path for path in mapped if not path.startswith(prefix + os.sep))
assert mapped and not outside, "loaded from outside %s: %s" % (prefix, outside)
print("installed plugin VolumeGraphics loaded; libraries: %s" % sorted(mapped))
