/**
 * @file vgMapperSupport.h
 * @brief What the module's mappers share between VTK's objects and the core, private to the
 * module: matrices, the renderer's lights, blend modes, iso values and RenderToImage's output.
 */
#ifndef vgMapperSupport_h
#define vgMapperSupport_h

#include "vgRayCaster.h" // vg::BlendMode, vg::ShadingLight

#include <glm/glm.hpp>

#include <vector>

#include <string>

class vtkCamera;
class vtkDataArray;
class vtkVolume;
class vtkVolumeMapper;
class vtkFloatArray;
class vtkImageData;
class vtkMatrix4x4;
class vtkRenderer;
class vtkVolumeProperty;

namespace vgSupport
{
/**
 * The checks every mapper makes before a frame: a renderer and a volume, an input that is a
 * non-empty vtkImageData with point scalars selected by the mapper's scalar mode, one tuple per
 * point. Returns the error to report (empty when the input is usable) and sets image, scalars.
 */
std::string CheckInput(vtkVolumeMapper* mapper, vtkRenderer* ren, vtkVolume* vol,
  vtkImageData*& image, vtkDataArray*& scalars);

/// A vtkMatrix4x4 as a glm matrix (glm is column-major).
glm::dmat4 ToGlm(const vtkMatrix4x4* m);

/**
 * The renderer's switched-on lights as directional lights in world space, colours times
 * intensity (VTK's CPU mapper also treats every light as directional). Headlights follow the
 * camera, camera lights are moved by the camera's light transform, scene lights stay. With no
 * light on (a renderer that has not rendered yet), a white headlight, as VTK would create.
 */
std::vector<vg::ShadingLight> CollectLights(vtkRenderer* ren, vtkCamera* camera);

/// VTK's blend mode as the core's (unknown modes map to Composite: callers validate first).
vg::BlendMode ToBlendMode(int vtkBlendMode);

/// The property's finite iso-surface values, ascending, without repeats.
std::vector<double> IsoValues(vtkVolumeProperty* property);

/**
 * Makes `out` RenderToImage's result: width x height x 1 with a transparent 4-component float
 * "RGBA" scalar array and a "Depth" array filled with 1 (nothing hit), returned in rgba, depth.
 */
void PrepareImage(vtkImageData* out, int width, int height, vtkFloatArray*& rgba,
  vtkFloatArray*& depth);
} // namespace vgSupport

#endif
