#include "vtkVGReferenceMapper.h"
#include "vgDispatchArrays.h"
#include "vgMapperSupport.h"
#include "vgSetters.h"
#include "vtkVGImageDisplay.h"
#include "vtkVGTransferTable.h"

#include "vgRayGeneration.h"
#include "vgRayGeometry.h"
#include "vgReferenceIntegrator.h"
#include "vgWorkBounds.h"

#include "vtkArrayDispatch.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkVGReferenceMapper);

// Non-finite values are refused, finite ones clamped (docs/input-policy.md).
vgSetFiniteClampMacro(vtkVGReferenceMapper, InitialStepVoxels, 1e-6, 1.0 / 16.0);
vgSetFiniteClampMacro(vtkVGReferenceMapper, Tolerance, 1e-12, 1.0);

namespace
{
// 2^20 intervals: for VTK's piecewise-linear functions the table is exact except within
// 1e-6 of the range around each node (see vg::ReferenceTransfer).
constexpr std::size_t TransferIntervals = 1u << 20;

/// The property's colour (RGB or gray) and scalar opacity over [lo, hi], from VTK's own
/// evaluation of the functions at every table point.
void TabulateTransfer(vtkVolumeProperty* property, double lo, double hi, vg::ReferenceTransfer& t)
{
  const std::size_t n = hi > lo ? TransferIntervals + 1 : 1;
  t.Min = lo;
  t.Max = hi;
  t.Values.assign(4 * n, 0.0);
  std::vector<double> colour(3 * n), opacity(n);
  vtkPiecewiseFunction* alpha = property->GetScalarOpacity(0);
  alpha->GetTable(lo, hi, static_cast<int>(n), opacity.data());
  if (property->GetColorChannels(0) == 1)
  {
    std::vector<double> gray(n);
    property->GetGrayTransferFunction(0)->GetTable(lo, hi, static_cast<int>(n), gray.data());
    for (std::size_t e = 0; e < n; ++e)
    {
      colour[3 * e] = colour[3 * e + 1] = colour[3 * e + 2] = gray[e];
    }
  }
  else
  {
    property->GetRGBTransferFunction(0)->GetTable(lo, hi, static_cast<int>(n), colour.data());
  }
  for (std::size_t e = 0; e < n; ++e)
  {
    for (int c = 0; c < 3; ++c)
    {
      t.Values[4 * e + c] = std::min(std::max(colour[3 * e + c], 0.0), 1.0);
    }
    t.Values[4 * e + 3] = std::min(std::max(opacity[e], 0.0), 1.0);
  }
}

struct Frame
{
  vg::RayGenerator Rays = vg::RayGenerator::FromCamera(vg::CameraParameters{}, 1, 1);
  vg::RayCastGeometry Geometry;
  vg::ReferenceSettings Settings;
  vg::ReferenceTransfer Transfer;
  vg::ReferenceTransfer GradientOpacity;
  std::int64_t Dims[3] = { 0, 0, 0 };
};

struct ReferenceWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, const Frame& frame, float* rgba, float* depth, int threads,
    std::atomic<vtkIdType>& samples, std::atomic<vtkIdType>& unconverged,
    std::atomic<int>& maxRefinements)
  {
    using T = typename ArrayT::ValueType;
    const vg::ReferenceIntegrator<T> integrator(
      array->GetPointer(0), frame.Dims, frame.Transfer, frame.Settings);
    const int width = frame.Rays.GetWidth();
    auto rows = [&](vtkIdType j0, vtkIdType j1)
    {
      vtkIdType rowSamples = 0, rowUnconverged = 0;
      int rowMax = 0;
      for (vtkIdType j = j0; j < j1; ++j)
      {
        for (int i = 0; i < width; ++i)
        {
          vg::Interval clip;
          const vg::Ray worldRay = frame.Rays.PixelRay(i, static_cast<int>(j), &clip);
          vg::Ray indexRay;
          const vg::Interval inside = vg::RayInterval(frame.Geometry, worldRay, clip, indexRay);
          const vg::ReferenceResult r = integrator.Cast(indexRay, inside, worldRay.Direction);
          const std::size_t index = static_cast<std::size_t>(j) * width + i;
          for (int c = 0; c < 4; ++c)
          {
            rgba[4 * index + c] = static_cast<float>(r.RGBA[c]);
          }
          if (depth)
          {
            depth[index] = std::isnan(r.HitT) ? 1.0f
                                              : static_cast<float>(frame.Rays.DepthOfPoint(
                                                  worldRay.Origin + r.HitT * worldRay.Direction));
          }
          rowSamples += r.Samples;
          rowUnconverged += r.Converged ? 0 : 1;
          rowMax = std::max(rowMax, r.Refinements);
        }
      }
      samples += rowSamples;
      unconverged += rowUnconverged;
      int seen = maxRefinements.load();
      while (rowMax > seen && !maxRefinements.compare_exchange_weak(seen, rowMax))
      {
      }
    };
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads, "STDThread", false },
      [&]() { vtkSMPTools::For(0, frame.Rays.GetHeight(), 1, rows); });
  }
};
} // namespace

//------------------------------------------------------------------------------
vtkVGReferenceMapper::vtkVGReferenceMapper()
  : DisplayPass(vtkVGImageDisplay::New())
{
}

vtkVGReferenceMapper::~vtkVGReferenceMapper()
{
  this->DisplayPass->Delete();
}

//------------------------------------------------------------------------------
bool vtkVGReferenceMapper::Cast(
  vtkRenderer* ren, vtkVolume* vol, int width, int height, float* rgba, float* depth)
{
  vtkImageData* input = nullptr;
  vtkDataArray* scalars = nullptr;
  std::string inputError = vgmapper::CheckImageInput(this, ren, vol, input, scalars);
  if (inputError.empty())
  {
    inputError = vgmapper::CheckThickness(input);
  }
  if (!inputError.empty())
  {
    vtkErrorMacro(<< inputError);
    return false;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The reference renders 1-component scalars only, not "
      << scalars->GetNumberOfComponents() << " components.");
    return false;
  }
  const int mode = this->BlendMode;
  if (mode != COMPOSITE_BLEND && mode != MAXIMUM_INTENSITY_BLEND &&
    mode != MINIMUM_INTENSITY_BLEND && mode != AVERAGE_INTENSITY_BLEND && mode != ADDITIVE_BLEND &&
    mode != ISOSURFACE_BLEND)
  {
    vtkErrorMacro("Blend mode " << mode << " is not supported by the reference.");
    return false;
  }
  if (this->Cropping)
  {
    vtkErrorMacro("Cropping is not modelled by the reference; turn it off.");
    return false;
  }
  vtkVolumeProperty* property = vol->GetProperty();
  const std::string propertyError = vtkVGTransferTable::CheckProperty(property);
  if (!propertyError.empty())
  {
    vtkErrorMacro(<< propertyError);
    return false;
  }

  Frame frame;
  int dims[3];
  input->GetDimensions(dims);
  glm::dmat4 indexToWorldG;
  const std::string transformError = vgmapper::IndexToWorld(vol, input, indexToWorldG);
  if (!transformError.empty())
  {
    vtkErrorMacro(<< transformError);
    return false;
  }
  frame.Geometry.WorldToIndex = glm::inverse(indexToWorldG);
  frame.Geometry.WorldToIndexLinear = glm::dmat3(frame.Geometry.WorldToIndex);
  for (int a = 0; a < 3; ++a)
  {
    frame.Dims[a] = dims[a];
    frame.Geometry.BoxMax[a] = dims[a] - 1;
  }
  const double smallestSpacing = vgmapper::SmallestSpacing(indexToWorldG);
  // vtkPlane: the half-space normal·(x - origin) >= 0 is kept, as for VTK's mappers.
  frame.Geometry.ClipPlanes = vgmapper::ClipPlanes(this->ClippingPlanes);

  double range[2];
  vgmapper::RangeCache().Get(scalars, 0, this->NumberOfThreads, range);
  if (!(range[0] <= range[1]))
  {
    range[0] = range[1] = 0; // no finite value: every sample is empty
  }
  if (range[1] - range[0] < vg::SmallestScalarSpan)
  {
    range[1] = range[0]; // denormal data: a zero range, as vtkVGTransferTable makes it
  }
  TabulateTransfer(property, range[0], range[1], frame.Transfer);

  vg::ReferenceSettings& s = frame.Settings;
  s.Mode = vgmapper::ToBlendMode(mode);
  s.Linear = property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION;
  s.UnitDistance = property->GetScalarOpacityUnitDistance(0);
  s.InitialStep = this->InitialStepVoxels * smallestSpacing;
  // The bound on a frame's work: no pass of a ray takes more than vg::MaxReferenceSamplesPerRay
  // samples along the volume's longest chord (plus one per cell face it crosses).
  s.LeastStep =
    vg::LeastStep(vg::LongestChord(indexToWorldG, frame.Dims), vg::MaxReferenceSamplesPerRay);
  if (s.InitialStep < s.LeastStep)
  {
    vtkWarningMacro("InitialStepVoxels " << this->InitialStepVoxels << " would take more than "
                                         << vg::MaxReferenceSamplesPerRay
                                         << " samples along the volume's longest chord; the first "
                                            "step is "
                                         << s.LeastStep << " world units instead.");
    s.InitialStep = s.LeastStep;
  }
  s.Tolerance = this->Tolerance;
  s.MaxRefinements = this->MaxRefinements;
  s.ScalarRange[0] = range[0];
  s.ScalarRange[1] = range[1];
  s.AverageRange[0] = this->AverageIPScalarRange[0];
  s.AverageRange[1] = this->AverageIPScalarRange[1];
  if (s.Mode == vg::BlendMode::Isosurface)
  {
    s.IsoValues = vgmapper::IsoValues(property);
  }
  vtkCamera* camera = ren->GetActiveCamera();
  const bool composite = s.Mode == vg::BlendMode::Composite || s.Mode == vg::BlendMode::Isosurface;
  const double span = std::max(range[1] - range[0], 0.0);
  // The ray caster's shading rule (coefficients, lights, the tiny-gradient threshold).
  const std::string shadingError = vgmapper::FrameShading(property, ren, camera, composite, span,
    smallestSpacing, frame.Geometry.WorldToIndexLinear, s.Shading);
  if (!shadingError.empty())
  {
    vtkErrorMacro(<< shadingError);
    return false;
  }
  if (composite && vtkVGTransferTable::UsesGradientOpacity(property))
  {
    // Central differences of values in [min, max] bound every component by span / spacing.
    const double largest = std::sqrt(3.0) * span / smallestSpacing;
    vg::ReferenceTransfer& g = frame.GradientOpacity;
    const std::size_t n = largest > 0 ? TransferIntervals + 1 : 1;
    g.Min = 0;
    g.Max = largest;
    std::vector<double> values(n);
    property->GetGradientOpacity(0)->GetTable(0, largest, static_cast<int>(n), values.data());
    g.Values.assign(4 * n, 1.0);
    for (std::size_t e = 0; e < n; ++e)
    {
      g.Values[4 * e + 3] = std::min(std::max(values[e], 0.0), 1.0);
    }
    s.GradientOpacity = &frame.GradientOpacity;
  }

  vtkMatrix4x4* viewProjection = camera->GetCompositeProjectionTransformMatrix(
    static_cast<double>(width) / static_cast<double>(height), -1, 1);
  frame.Rays = vg::RayGenerator::FromInverseViewProjection(
    glm::inverse(vgmapper::ToGlm(viewProjection)), width, height);

  std::atomic<vtkIdType> samples{ 0 }, unconverged{ 0 };
  std::atomic<int> maxRefinements{ 0 };
  ReferenceWorker worker;
  if (!vtkArrayDispatch::DispatchByArray<vg::AOSNumericArrays>::Execute(scalars, worker, frame,
        rgba, depth, this->NumberOfThreads, samples, unconverged, maxRefinements))
  {
    vtkErrorMacro("Unsupported scalar array " << scalars->GetClassName()
                                              << " (contiguous arrays of numeric types only).");
    return false;
  }
  this->LastSampleCount = samples;
  this->LastUnconvergedPixelCount = unconverged;
  this->LastMaxRefinementsUsed = maxRefinements;
  return true;
}

//------------------------------------------------------------------------------
int vtkVGReferenceMapper::RenderToImage(
  vtkRenderer* ren, vtkVolume* vol, int width, int height, vtkImageData* out)
{
  this->LastSampleCount = 0;
  this->LastUnconvergedPixelCount = 0;
  this->LastMaxRefinementsUsed = 0;
  return vgmapper::RenderToImage(
    this, out, width, height,
    [&](float* rgba, float* depth) { return this->Cast(ren, vol, width, height, rgba, depth); },
    this->LastRenderTimeInSeconds);
}

//------------------------------------------------------------------------------
void vtkVGReferenceMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  this->LastSampleCount = 0;
  this->LastUnconvergedPixelCount = 0;
  this->LastMaxRefinementsUsed = 0;
  vgmapper::RenderInViewport(
    this, this->DisplayPass, ren, vol, this->Image, this->Display,
    [&](const int size[2], const int*, float* rgba)
    { return this->Cast(ren, vol, size[0], size[1], rgba, nullptr); },
    this->LastRenderTimeInSeconds);
}

//------------------------------------------------------------------------------
void vtkVGReferenceMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->DisplayPass->ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkVGReferenceMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InitialStepVoxels: " << this->InitialStepVoxels << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaxRefinements: " << this->MaxRefinements << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "LastRenderTimeInSeconds: " << this->LastRenderTimeInSeconds << "\n";
  os << indent << "LastSampleCount: " << this->LastSampleCount << "\n";
  os << indent << "LastUnconvergedPixelCount: " << this->LastUnconvergedPixelCount << "\n";
  os << indent << "LastMaxRefinementsUsed: " << this->LastMaxRefinementsUsed << "\n";
}
