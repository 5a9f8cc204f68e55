"""VolumeGraphics: classic volume rendering for VTK pipelines.

Every wrapped class of the VolumeGraphics module (vtkVGRayCastMapper,
vtkVGMarschnerLobbSource, ...) is available from this package.
"""
# The OpenGL2 render-window and volume factories: vtkVGRayCastMapper draws through
# vtkRayCastImageDisplayHelper, whose implementation lives there.
from vtkmodules import vtkRenderingOpenGL2  # noqa: F401
from vtkmodules import vtkRenderingVolumeOpenGL2  # noqa: F401

from .VolumeGraphics import *  # noqa: F401,F403
