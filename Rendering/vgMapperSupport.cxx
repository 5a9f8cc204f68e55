#include "vgMapperSupport.h"
#include "vgDispatchArrays.h"
#include "vtkVGImageDisplay.h"

#include "vtkArrayDispatch.h"
#include "vtkSMPTools.h"

#include "vtkAlgorithm.h"
#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSetGet.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <type_traits>

namespace vgmapper
{

glm::dmat4 ToGlm(const vtkMatrix4x4* m)
{
  glm::dmat4 g;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      g[c][r] = m->GetElement(r, c);
    }
  }
  return g;
}

double SmallestSpacing(const glm::dmat4& indexToWorld)
{
  return std::min({ glm::length(glm::dvec3(indexToWorld[0])),
    glm::length(glm::dvec3(indexToWorld[1])), glm::length(glm::dvec3(indexToWorld[2])) });
}

namespace
{
/**
 * The checks every mapper makes before a frame: a renderer and a volume, and the mapper's input
 * (its producer updated first, so RenderToImage works before any pipeline update) as non-empty
 * image data with point scalars of as many tuples as points. Returns an empty string and sets
 * image and scalars, or the sentence to report with vtkErrorMacro.
 */
std::string CheckImageInput(vtkVolumeMapper* mapper, vtkRenderer* ren, vtkVolume* vol,
  vtkImageData*& image, vtkDataArray*& scalars)
{
  image = nullptr;
  scalars = nullptr;
  if (!ren || !vol)
  {
    return "RenderToImage/Render needs a renderer and a volume.";
  }
  if (vtkAlgorithm* producer = mapper->GetInputAlgorithm())
  {
    producer->Update(); // RenderToImage may run before any pipeline update
  }
  std::ostringstream error;
  vtkDataSet* inputData = mapper->GetInput();
  if (!inputData)
  {
    return "No input: connect a vtkImageData with SetInputConnection/SetInputData.";
  }
  image = vtkImageData::SafeDownCast(inputData);
  if (!image)
  {
    error << "The input is a " << inputData->GetClassName() << "; only vtkImageData is supported.";
    return error.str();
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1 || image->GetNumberOfPoints() < 1)
  {
    error << "The input image is empty (dimensions " << dims[0] << " x " << dims[1] << " x "
          << dims[2] << ").";
    return error.str();
  }
  int cellFlag = 0;
  scalars = vtkAbstractMapper::GetScalars(image, mapper->GetScalarMode(),
    mapper->GetArrayAccessMode(), mapper->GetArrayId(), mapper->GetArrayName(), cellFlag);
  if (!scalars)
  {
    return "The input has no scalars to render.";
  }
  if (cellFlag)
  {
    return "Cell scalars are not supported; use point scalars.";
  }
  if (scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    error << "The scalars have " << scalars->GetNumberOfTuples() << " tuples for "
          << image->GetNumberOfPoints() << " points.";
    return error.str();
  }
  return std::string();
}

/**
 * The ray caster's and the reference's extra rule: a volume needs two points along every axis.
 * With one (a single slice, a line of voxels, a point) its box is flat, every ray crosses it in
 * zero length and the integral is zero everywhere: an image that would be blank for a reason
 * the user cannot see, so it is refused instead. Returns an empty string, or the error sentence.
 * (The splatter draws such volumes: each voxel's kernel has its own extent.)
 */
std::string CheckThickness(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] >= 2 && dims[1] >= 2 && dims[2] >= 2)
  {
    return std::string();
  }
  std::ostringstream error;
  error << "The volume is flat (dimensions " << dims[0] << " x " << dims[1] << " x " << dims[2]
        << "): with one point along an axis its box has no thickness, every ray crosses it in "
           "zero length and nothing would be drawn. Give it at least 2 points per axis, or show "
           "a slice with vtkImageSlice (vtkVGSplatMapper draws such volumes, one kernel per "
           "voxel).";
  return error.str();
}

/**
 * Index → world: the vtkVolume's matrix after the image's origin, direction and spacing. Returns
 * an empty string, or the error sentence when the transform is singular.
 */
std::string IndexToWorld(vtkVolume* volume, vtkImageData* image, glm::dmat4& indexToWorld)
{
  vtkNew<vtkMatrix4x4> m;
  vtkMatrix4x4::Multiply4x4(volume->GetMatrix(), image->GetIndexToPhysicalMatrix(), m);
  indexToWorld = ToGlm(m);
  const double det = glm::determinant(glm::dmat3(indexToWorld));
  if (!(std::abs(det) > 0) || !std::isfinite(det))
  {
    return "The volume's index-to-world transform is singular (zero spacing or a degenerate "
           "direction matrix or volume transform).";
  }
  return std::string();
}

} // namespace

namespace
{
const char* BlendModeName(int mode)
{
  switch (mode)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND:
      return "COMPOSITE";
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return "MAXIMUM_INTENSITY";
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      return "MINIMUM_INTENSITY";
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return "AVERAGE_INTENSITY";
    case vtkVolumeMapper::ADDITIVE_BLEND:
      return "ADDITIVE";
    case vtkVolumeMapper::ISOSURFACE_BLEND:
      return "ISOSURFACE";
    default:
      return "?";
  }
}
} // namespace

std::string OpenFrame(vtkVolumeMapper* mapper, vtkRenderer* ren, vtkVolume* vol,
  const InputRules& rules, FrameInput& in)
{
  in = FrameInput{};
  std::string error = CheckImageInput(mapper, ren, vol, in.Image, in.Scalars);
  if (error.empty() && rules.NeedsThickness)
  {
    error = CheckThickness(in.Image);
  }
  if (!error.empty())
  {
    return error;
  }
  const int* dims = in.Image->GetDimensions();
  std::copy(dims, dims + 3, in.Dims);
  std::ostringstream message;
  const int components = in.Scalars->GetNumberOfComponents();
  in.RGBA = rules.DependentRGBA && components == 4 && vol->GetProperty() &&
    !vol->GetProperty()->GetIndependentComponents();
  if (components != 1 && !in.RGBA)
  {
    message << "Scalars with " << components << " components are not supported by "
            << rules.Renderer << " (it renders 1-component scalars"
            << (rules.DependentRGBA
                   ? ", or 4-component ones with the property's IndependentComponents off"
                   : "")
            << ").";
    return message.str();
  }
  const int mode = mapper->GetBlendMode();
  if (std::find(rules.BlendModes.begin(), rules.BlendModes.end(), mode) == rules.BlendModes.end())
  {
    message << "Blend mode " << mode << " is not supported by " << rules.Renderer << " (";
    for (std::size_t m = 0; m < rules.BlendModes.size(); ++m)
    {
      message << (m == 0 ? "" : (m + 1 == rules.BlendModes.size() ? " and " : ", "))
              << BlendModeName(rules.BlendModes[m]);
    }
    message << (rules.BlendModes.size() == 1 ? " is)." : " are).");
    return message.str();
  }
  in.Property = vol->GetProperty();
  if (!in.Property)
  {
    return "The volume has no vtkVolumeProperty.";
  }
  return IndexToWorld(vol, in.Image, in.IndexToWorld);
}

void PlaceBox(const glm::dmat4& indexToWorld, const std::int64_t dims[3],
  vtkPlaneCollection* planes, vg::RayCastGeometry& geometry)
{
  geometry.WorldToIndex = glm::inverse(indexToWorld);
  geometry.WorldToIndexLinear = glm::dmat3(geometry.WorldToIndex);
  for (int a = 0; a < 3; ++a)
  {
    geometry.BoxMax[a] = dims[a] - 1;
  }
  // vtkPlane: the half-space normal·(x - origin) >= 0 is kept, as for VTK's mappers.
  geometry.ClipPlanes = ClipPlanes(planes);
}

void PrepareOutputImage(
  vtkImageData* out, int width, int height, vtkFloatArray*& pixels, vtkFloatArray*& depth)
{
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  rgba->FillValue(0.0f);
  vtkNew<vtkFloatArray> z;
  z->SetName("Depth");
  z->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  z->FillValue(1.0f);
  out->Initialize();
  out->SetDimensions(width, height, 1);
  out->GetPointData()->SetScalars(rgba);
  out->GetPointData()->AddArray(z);
  pixels = rgba;
  depth = z;
}

int RenderToImage(vtkObject* mapper, vtkImageData* out, int width, int height,
  const std::function<bool(float* rgba, float* depth)>& render, double& seconds)
{
  if (!out)
  {
    vtkErrorWithObjectMacro(mapper, "RenderToImage needs an output vtkImageData.");
    return 0;
  }
  if (width < 1 || height < 1)
  {
    vtkErrorWithObjectMacro(
      mapper, "RenderToImage needs a positive size, not " << width << " x " << height << ".");
    return 0;
  }
  vtkFloatArray* pixels = nullptr;
  vtkFloatArray* depth = nullptr;
  PrepareOutputImage(out, width, height, pixels, depth);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  const bool ok = render(pixels->GetPointer(0), depth->GetPointer(0));
  timer->StopTimer();
  seconds = timer->GetElapsedTime();
  if (!ok)
  {
    pixels->FillValue(0.0f); // a failed frame is transparent, never partial
    depth->FillValue(1.0f);
    return 0;
  }
  return 1;
}

void RenderInViewport(vtkObject* mapper, vtkVGImageDisplay* display, vtkRenderer* ren,
  vtkVolume* vol, std::vector<float>& image, std::vector<unsigned char>& bytes,
  const std::function<bool(const int size[2], const int origin[2], float* rgba)>& render,
  double& seconds)
{
  int drawn[4];
  RenderBytesInViewport(
    mapper, display, ren, vol, bytes,
    [&](const int size[2], const int origin[2], unsigned char* rgba8, int* /*drawn: whole*/)
    {
      const std::size_t values = 4 * static_cast<std::size_t>(size[0]) * size[1];
      image.assign(values, 0.0f);
      if (!render(size, origin, image.data()))
      {
        return false;
      }
      for (std::size_t v = 0; v < values; ++v)
      {
        rgba8[v] = ToDisplayByte(image[v]);
      }
      return true;
    },
    seconds, drawn);
}

void RenderBytesInViewport(vtkObject* mapper, vtkVGImageDisplay* displayPass, vtkRenderer* ren,
  vtkVolume* vol, std::vector<unsigned char>& display,
  const std::function<bool(
    const int size[2], const int origin[2], unsigned char* rgba8, int drawn[4])>& render,
  double& seconds, int drawn[4])
{
  drawn[0] = drawn[1] = 0;
  drawn[2] = drawn[3] = -1; // nothing drawn unless a frame succeeds
  if (!displayPass)
  {
    vtkErrorWithObjectMacro(mapper, "No display pass: nothing is drawn.");
    return;
  }
  if (!ren || !ren->GetRenderWindow())
  {
    vtkErrorWithObjectMacro(
      mapper, "Render needs a renderer in a render window (RenderToImage renders without one).");
    return;
  }
  int size[2], origin[2];
  ren->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  if (size[0] < 1 || size[1] < 1)
  {
    return;
  }
  display.resize(4 * static_cast<std::size_t>(size[0]) * size[1]);
  int rectangle[4] = { 0, 0, size[0] - 1, size[1] - 1 };
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  const bool ok = render(size, origin, display.data(), rectangle);
  timer->StopTimer();
  seconds = timer->GetElapsedTime();
  if (ok)
  {
    // Within the viewport, whatever the renderer reported.
    drawn[0] = std::max(rectangle[0], 0);
    drawn[1] = std::max(rectangle[1], 0);
    drawn[2] = std::min(rectangle[2], size[0] - 1);
    drawn[3] = std::min(rectangle[3], size[1] - 1);
    DrawDisplay(displayPass, ren, vol, size, display, drawn);
  }
}

std::vector<glm::dvec4> ClipPlanes(vtkPlaneCollection* planes)
{
  std::vector<glm::dvec4> result;
  if (!planes)
  {
    return result;
  }
  vtkCollectionSimpleIterator it;
  planes->InitTraversal(it);
  while (vtkPlane* plane = planes->GetNextPlane(it))
  {
    const double* n = plane->GetNormal();
    const double* o = plane->GetOrigin();
    result.emplace_back(n[0], n[1], n[2], -(n[0] * o[0] + n[1] * o[1] + n[2] * o[2]));
  }
  return result;
}

void DrawDisplay(vtkVGImageDisplay* displayPass, vtkRenderer* ren, vtkVolume* vol,
  const int size[2], std::vector<unsigned char>& display, const int drawn[4])
{
  const int width = drawn[2] - drawn[0] + 1, height = drawn[3] - drawn[1] + 1;
  if (width <= 0 || height <= 0 || display.size() < 4 * static_cast<std::size_t>(size[0]) * size[1])
  {
    return; // every pixel transparent: blending them would change nothing
  }
  if (width < size[0] || height < size[1])
  {
    // The rectangle's rows, packed to the front. Row j moves to an address at or before its
    // own and after every earlier row's, so the moves never overwrite a row still to move.
    for (int j = 0; j < height; ++j)
    {
      std::memmove(display.data() + 4 * static_cast<std::size_t>(j) * width,
        display.data() + 4 * (static_cast<std::size_t>(drawn[1] + j) * size[0] + drawn[0]),
        4 * static_cast<std::size_t>(width));
    }
  }
  // Draw the image at the depth of the volume's nearest bounding-box corner: the mappers stop
  // at opaque geometry themselves, so the image must pass the depth test wherever that geometry
  // lies inside or behind the volume (the volume's centre, vtkRayCastImageDisplayHelper's
  // default, would hide the part in front of geometry that cuts through it).
  double bounds[6];
  vol->GetBounds(bounds);
  vtkMatrix4x4* viewProjection = ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    ren->GetTiledAspectRatio(), -1, 1);
  double nearest = 1.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const double p[4] = { bounds[corner & 1], bounds[2 + ((corner >> 1) & 1)],
      bounds[4 + ((corner >> 2) & 1)], 1.0 };
    double q[4];
    viewProjection->MultiplyPoint(p, q);
    const double depth = q[3] > 0 ? 0.5 * (q[2] / q[3] + 1.0) : 0.0;
    nearest = std::min(nearest, depth);
  }
  const float requestedDepth = static_cast<float>(std::min(std::max(nearest, 1e-6), 1.0));
  displayPass->Draw(ren, drawn[0], drawn[1], width, height, display.data(), requestedDepth);
}

std::vector<vg::ShadingLight> CollectLights(vtkRenderer* ren, vtkCamera* camera)
{
  std::vector<vg::ShadingLight> lights;
  const glm::dvec3 cameraPosition(
    camera->GetPosition()[0], camera->GetPosition()[1], camera->GetPosition()[2]);
  const glm::dvec3 cameraFocal(
    camera->GetFocalPoint()[0], camera->GetFocalPoint()[1], camera->GetFocalPoint()[2]);
  auto add = [&](const glm::dvec3& toLight, vtkLight* light)
  {
    const double length = glm::length(toLight);
    if (!(length > 0))
    {
      return;
    }
    vg::ShadingLight l;
    l.ToLight = toLight / length;
    // Diffuse and specular colours times intensity; the ambient light is the property's white
    // ka (see vg::ShadingSettings), so the light's ambient colour is not used.
    const double intensity = light ? light->GetIntensity() : 1.0;
    double diffuse[3] = { 1, 1, 1 }, specular[3] = { 1, 1, 1 };
    if (light)
    {
      light->GetDiffuseColor(diffuse);
      light->GetSpecularColor(specular);
    }
    l.Diffuse = intensity * glm::dvec3(diffuse[0], diffuse[1], diffuse[2]);
    l.Specular = intensity * glm::dvec3(specular[0], specular[1], specular[2]);
    lights.push_back(l);
  };
  vtkLightCollection* collection = ren->GetLights();
  vtkCollectionSimpleIterator it;
  collection->InitTraversal(it);
  while (vtkLight* light = collection->GetNextLight(it))
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    const double* p = light->GetPosition();
    const double* f = light->GetFocalPoint();
    glm::dvec3 position(p[0], p[1], p[2]), focal(f[0], f[1], f[2]);
    if (light->LightTypeIsHeadlight())
    {
      position = cameraPosition;
      focal = cameraFocal;
    }
    else if (light->LightTypeIsCameraLight())
    {
      const glm::dmat4 m = ToGlm(camera->GetCameraLightTransformMatrix());
      position = glm::dvec3(m * glm::dvec4(position, 1.0));
      focal = glm::dvec3(m * glm::dvec4(focal, 1.0));
    }
    add(position - focal, light);
  }
  if (lights.empty())
  {
    add(cameraPosition - cameraFocal, nullptr);
  }
  return lights;
}

vg::BlendMode ToBlendMode(int vtkBlendMode)
{
  switch (vtkBlendMode)
  {
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return vg::BlendMode::MaximumIntensity;
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      return vg::BlendMode::MinimumIntensity;
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return vg::BlendMode::AverageIntensity;
    case vtkVolumeMapper::ADDITIVE_BLEND:
      return vg::BlendMode::Additive;
    case vtkVolumeMapper::ISOSURFACE_BLEND:
      return vg::BlendMode::Isosurface;
    default:
      return vg::BlendMode::Composite;
  }
}

std::vector<double> IsoValues(vtkVolumeProperty* property)
{
  std::vector<double> iso;
  vtkContourValues* values = property->GetIsoSurfaceValues();
  for (int v = 0; v < values->GetNumberOfContours(); ++v)
  {
    if (std::isfinite(values->GetValue(v)))
    {
      iso.push_back(values->GetValue(v));
    }
  }
  std::sort(iso.begin(), iso.end());
  iso.erase(std::unique(iso.begin(), iso.end()), iso.end());
  return iso;
}

std::string ShadingCoefficients(vtkVolumeProperty* property, double coefficients[4])
{
  const char* const names[4] = { "Ambient", "Diffuse", "Specular", "SpecularPower" };
  const double values[4] = { property->GetAmbient(0), property->GetDiffuse(0),
    property->GetSpecular(0), property->GetSpecularPower(0) };
  // vtkProperty's ranges: coefficients in [0, 1], the specular power in [0, 128].
  const double largest[4] = { 1.0, 1.0, 1.0, 128.0 };
  for (int c = 0; c < 4; ++c)
  {
    if (!std::isfinite(values[c]))
    {
      std::ostringstream error;
      error << "The vtkVolumeProperty's " << names[c] << " (" << values[c]
            << ") is not finite; shading needs finite coefficients.";
      return error.str();
    }
    coefficients[c] = std::min(std::max(values[c], 0.0), largest[c]);
  }
  return std::string();
}

std::string FrameShading(vtkVolumeProperty* property, vtkRenderer* ren, vtkCamera* camera,
  bool shades, double span, double smallestSpacing, const glm::dmat3& worldToIndexLinear,
  vg::ShadingSettings& shading)
{
  shading.IndexGradientToWorld = glm::transpose(worldToIndexLinear);
  shading.Enabled = shades && property->GetShade(0);
  if (!shading.Enabled)
  {
    return std::string();
  }
  double coefficients[4];
  const std::string error = ShadingCoefficients(property, coefficients);
  if (!error.empty())
  {
    return error;
  }
  shading.Ambient = coefficients[0];
  shading.Diffuse = coefficients[1];
  shading.Specular = coefficients[2];
  shading.SpecularPower = coefficients[3];
  shading.TinyGradient = 1e-6 * span / smallestSpacing;
  shading.Lights = CollectLights(ren, camera);
  return std::string();
}

namespace
{
/// Finite min and max of one component: fixed chunks of tuples, one result slot per chunk (so
/// the work needs no thread-local state), reduced at the end.
struct FiniteRangeWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, int component, int threads, double range[2])
  {
    using T = typename ArrayT::ValueType;
    const T* data = array->GetPointer(0);
    const vtkIdType stride = array->GetNumberOfComponents();
    const vtkIdType tuples = array->GetNumberOfTuples();
    const vtkIdType chunk = 1 << 20;
    const vtkIdType chunks = (tuples + chunk - 1) / chunk;
    std::vector<double> lo(chunks, std::numeric_limits<double>::infinity());
    std::vector<double> hi(chunks, -std::numeric_limits<double>::infinity());
    auto body = [&](vtkIdType c0, vtkIdType c1)
    {
      for (vtkIdType c = c0; c < c1; ++c)
      {
        T mn = std::numeric_limits<T>::max(), mx = std::numeric_limits<T>::lowest();
        bool any = false;
        const vtkIdType end = std::min(tuples, (c + 1) * chunk);
        for (vtkIdType t = c * chunk; t < end; ++t)
        {
          const T v = data[t * stride + component];
          if (std::is_floating_point<T>::value && !std::isfinite(static_cast<double>(v)))
          {
            continue; // NaN and ±Inf are not part of the finite range
          }
          mn = v < mn ? v : mn;
          mx = v > mx ? v : mx;
          any = true;
        }
        if (any)
        {
          lo[c] = static_cast<double>(mn);
          hi[c] = static_cast<double>(mx);
        }
      }
    };
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads, "STDThread", false },
      [&]() { vtkSMPTools::For(0, chunks, 1, body); });
    range[0] = std::numeric_limits<double>::infinity();
    range[1] = -std::numeric_limits<double>::infinity();
    for (vtkIdType c = 0; c < chunks; ++c)
    {
      range[0] = std::min(range[0], lo[c]);
      range[1] = std::max(range[1], hi[c]);
    }
  }
};
} // namespace

void RangeCache::Get(vtkDataArray* array, int component, int threads, double range[2])
{
  if (array != this->Array || array->GetMTime() != this->Time || component != this->Component)
  {
    FiniteRangeWorker worker;
    if (!vtkArrayDispatch::DispatchByArray<vg::AOSNumericArrays>::Execute(
          array, worker, component, threads, this->Range))
    {
      array->GetFiniteRange(this->Range, component);
    }
    this->Array = array;
    this->Time = array->GetMTime();
    this->Component = component;
  }
  range[0] = this->Range[0];
  range[1] = this->Range[1];
}

} // namespace vgmapper
