/**
 * @file vgMapperSupport.h
 * @brief What the module's volume mappers (vtkVGRayCastMapper, vtkVGSplatMapper,
 * vtkVGReferenceMapper) share around their cores: input checks, the index → world matrix, the
 * renderer's lights, blend modes and iso values, RenderToImage's output image, and the display of a
 * float premultiplied image in the VTK window. Private to the module.
 */
#ifndef vgMapperSupport_h
#define vgMapperSupport_h

#include "vgBlendMode.h"
#include "vgRayGeometry.h"
#include "vgShading.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

class vtkCamera;
class vtkObject;
class vtkPlaneCollection;
class vtkDataArray;
class vtkFloatArray;
class vtkImageData;
class vtkMatrix4x4;
class vtkRenderer;
class vtkVolume;
class vtkVolumeMapper;
class vtkVolumeProperty;
class vtkVGImageDisplay;

namespace vgmapper
{

/// A vtkMatrix4x4 as a glm matrix (glm is column-major: g[column][row]).
glm::dmat4 ToGlm(const vtkMatrix4x4* m);

/// What a mapper renders: the rules OpenFrame checks its input against, and its name in the
/// messages.
struct InputRules
{
  const char* Renderer = "";   ///< as the messages name it, "the ray caster"
  bool NeedsThickness = false; ///< refuse flat volumes (an axis of one point)
  bool DependentRGBA = false;  ///< 4 dependent components too (IndependentComponents off)
  std::vector<int> BlendModes; ///< the VTK blend modes it renders
};

/// The start of a frame every mapper shares (OpenFrame): the input, its layout, the property
/// and index → world.
struct FrameInput
{
  vtkImageData* Image = nullptr;
  vtkDataArray* Scalars = nullptr;
  vtkVolumeProperty* Property = nullptr;
  std::int64_t Dims[3] = { 0, 0, 0 }; ///< points per axis, in the core's index type
  bool RGBA = false; ///< dependent 4-component voxels (only with InputRules::DependentRGBA)
  glm::dmat4 IndexToWorld{ 1.0 };
  /// The finite range of the component that is classified (3 for RGBA, else 0), set by each
  /// mapper's table step from its RangeCache; {0, 0} when no value is finite (ZeroIfEmpty).
  double Range[2] = { 0, 0 };
  double UnitDistance = 1; ///< the opacity unit distance, world units (set with the tables)
};

/**
 * The one place a frame opens, in the order the checks run: the image (a renderer and a
 * volume, non-empty image data with point scalars of as many tuples as points, its producer
 * updated first); two points per axis when the rules ask for it (NeedsThickness: a flat box
 * renders blank, so it is refused); one component, or four dependent ones where allowed; the
 * mapper's blend mode among the rules'; a vtkVolumeProperty; a non-singular index → world (the
 * vtkVolume's matrix after the image's origin, direction and spacing). Returns an empty string and
 * fills `in`, or the sentence to report with vtkErrorMacro. Each mapper then adds only the
 * checks and setup of its own.
 */
std::string OpenFrame(vtkVolumeMapper* mapper, vtkRenderer* ren, vtkVolume* vol,
  const InputRules& rules, FrameInput& in);

/**
 * The ray-cast box of a frame: world → index (WorldToIndex, its linear part) from
 * `indexToWorld`, the whole volume [0, dims - 1]³ as the box (cropping narrows it after), and
 * the mapper's clipping planes (ClipPlanes).
 */
void PlaceBox(const glm::dmat4& indexToWorld, const std::int64_t dims[3],
  vtkPlaneCollection* planes, vg::RayCastGeometry& geometry);

/**
 * The world length of the shortest index step under indexToWorld (the smallest voxel edge, the
 * vtkVolume's scale, the direction matrix included): the one rule behind the ray caster's default
 * sample distance (half of it) and the reference's first step (InitialStepVoxels times it). Every
 * axis counts: flat volumes are refused before this is asked (OpenFrame).
 */
double SmallestSpacing(const glm::dmat4& indexToWorld);

/// The output of RenderToImage: width x height x 1, float RGBA (all zero) as scalars and the
/// "Depth" array (all 1). The two arrays are returned for filling.
void PrepareOutputImage(
  vtkImageData* out, int width, int height, vtkFloatArray*& pixels, vtkFloatArray*& depth);

/**
 * What every mapper's RenderToImage does around its own renderer: checks `out` and the size
 * (errors reported on `mapper`), prepares the output image, times render(rgba, depth) into
 * `seconds`, and leaves a transparent image (depth 1) when it fails. Returns 1 or 0.
 */
int RenderToImage(vtkObject* mapper, vtkImageData* out, int width, int height,
  const std::function<bool(float* rgba, float* depth)>& render, double& seconds);

/**
 * What every mapper's Render() does around its own renderer: the image covers the renderer's
 * tiled viewport, one pixel per viewport pixel, render(size, origin, rgba) fills it (a zeroed
 * float image; timed into `seconds`), and a successful frame is converted (ToDisplayByte) and
 * drawn with DrawDisplay; a failed one draws nothing rather than a partial volume.
 */
void RenderInViewport(vtkObject* mapper, vtkVGImageDisplay* display, vtkRenderer* ren,
  vtkVolume* vol, std::vector<float>& image, std::vector<unsigned char>& bytes,
  const std::function<bool(const int size[2], const int origin[2], float* rgba)>& render,
  double& seconds);

/**
 * RenderInViewport for a renderer that writes the 8-bit display bytes itself (every pixel, with
 * ToDisplayByte): no float image is kept or converted. render may narrow `drawn` (the viewport
 * pixels x0, y0, x1, y1, preset to the whole viewport) to a rectangle outside which it promises
 * every pixel transparent: only that rectangle is drawn (DrawDisplay), and nothing when it is
 * empty (x0 > x1 or y0 > y1). `drawn` is left as drawn, empty after a failed frame.
 */
void RenderBytesInViewport(vtkObject* mapper, vtkVGImageDisplay* displayPass, vtkRenderer* ren,
  vtkVolume* vol, std::vector<unsigned char>& display,
  const std::function<bool(
    const int size[2], const int origin[2], unsigned char* rgba8, int drawn[4])>& render,
  double& seconds, int drawn[4]);

/// A premultiplied channel in [0, 1] (clamped) as the display's 8 bits, rounded to nearest.
inline unsigned char ToDisplayByte(float v)
{
  const float clamped = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; // NaN → 0
  return static_cast<unsigned char>(clamped * 255.0f + 0.5f);
}

/// The mapper's clipping planes as (n, d), keeping the half-space n·x + d >= 0, i.e.
/// normal·(x - origin) >= 0 as for VTK's mappers. Empty for no collection.
std::vector<glm::dvec4> ClipPlanes(vtkPlaneCollection* planes);

/**
 * Draws premultiplied 8-bit RGBA display bytes of size[0] x size[1] over the renderer's
 * viewport, pixel for pixel (vtkVGImageDisplay), at the depth of the volume's nearest
 * bounding-box corner (so that opaque geometry inside or behind the volume does not hide it).
 * Only the rectangle `drawn` (x0, y0, x1, y1; every pixel outside it transparent, so blending
 * it would change nothing) is uploaded and drawn: its rows are packed to the front of
 * `display` first. An empty rectangle draws nothing.
 */
void DrawDisplay(vtkVGImageDisplay* displayPass, vtkRenderer* ren, vtkVolume* vol,
  const int size[2], std::vector<unsigned char>& display, const int drawn[4]);

/**
 * The renderer's switched-on lights as directional lights in world space, colours times
 * intensity (VTK's CPU mapper also treats every light as directional). Headlights follow the
 * camera, camera lights are moved by the camera's light transform, scene lights stay. With no
 * light on (a renderer that has not rendered yet), a white headlight, as VTK would create.
 */
std::vector<vg::ShadingLight> CollectLights(vtkRenderer* ren, vtkCamera* camera);

/// VTK's blend mode as the core's (unknown modes map to Composite: callers validate first).
vg::BlendMode ToBlendMode(int vtkBlendMode);

/**
 * The finite range of one component of an array, cached until the array (or its MTime)
 * changes. Computed with vtkSMPTools on `threads` threads for contiguous numeric arrays (VTK's
 * own GetFiniteRange runs sequentially in ParaView's build: minutes for a 2³¹-voxel volume),
 * VTK's GetFiniteRange otherwise. Min and max are exact, so the result does not depend on the
 * thread count. Leaves range = {+inf, -inf} (empty) when no value is finite.
 */
struct RangeCache
{
  void Get(vtkDataArray* array, int component, int threads, double range[2]);

private:
  vtkDataArray* Array = nullptr;
  unsigned long Time = 0;
  int Component = -1;
  double Range[2] = { 0, 0 };
};

/// A range with no finite value in it (min > max, as RangeCache leaves it) becomes {0, 0}: every
/// sample is then empty anyway, and a zero range is what the tables and kernels expect of it.
inline void ZeroIfEmpty(double range[2])
{
  if (!(range[0] <= range[1]))
  {
    range[0] = range[1] = 0;
  }
}

/// The property's finite iso-surface values, ascending, without repeats.
std::vector<double> IsoValues(vtkVolumeProperty* property);

/**
 * The property's shading coefficients of component 0 (ambient, diffuse, specular, specular
 * power), the one place every shading mapper reads them: ambient, diffuse and specular clamped
 * to [0, 1], the power to [0, 128] (vtkProperty's ranges; VTK's vtkVolumeProperty takes any
 * value). Returns an empty string, or the error sentence when one is not finite.
 */
std::string ShadingCoefficients(vtkVolumeProperty* property, double coefficients[4]);

/**
 * The frame's shading, one rule for every mapper that shades (the ray caster and the reference):
 * IndexGradientToWorld from the volume's world → index matrix; when `shades` (composite or
 * iso-surface) and the property's Shade is on, Enabled, the coefficients (ShadingCoefficients),
 * the renderer's lights (CollectLights) and TinyGradient, a millionth of a full-range jump
 * (`span`, the scalar range's width) per `smallestSpacing` (SmallestSpacing): a gradient that
 * small has no meaningful direction. SpecularTable is left as it was (the ray caster caches it
 * per specular power; the reference uses pow()). Returns an empty string, or the error
 * sentence of ShadingCoefficients.
 */
std::string FrameShading(vtkVolumeProperty* property, vtkRenderer* ren, vtkCamera* camera,
  bool shades, double span, double smallestSpacing, const glm::dmat3& worldToIndexLinear,
  vg::ShadingSettings& shading);

} // namespace vgmapper

#endif
