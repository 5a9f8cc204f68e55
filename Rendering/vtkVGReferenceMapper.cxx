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

/// What the rows read: the kernel's view of one frame.
struct ReferenceFrame
{
  vg::RayGenerator Rays = vg::RayGenerator::FromCamera(vg::CameraParameters{}, 1, 1);
  vg::RayCastGeometry Geometry;
  vg::ReferenceSettings Settings;
  vg::ReferenceTransfer Transfer;
  vg::ReferenceTransfer GradientOpacity;
  const std::int64_t* Dims = nullptr; ///< the input's points per axis (FrameInput::Dims)
};

struct ReferenceWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, const ReferenceFrame& frame, float* rgba, float* depth,
    int threads, std::atomic<vtkIdType>& samples, std::atomic<vtkIdType>& unconverged,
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
/// One frame of Cast after the opening every mapper shares (vgmapper::OpenFrame, the base).
struct vtkVGReferenceMapper::Frame : vgmapper::FrameInput
{
  ReferenceFrame Kernel;
  double SmallestSpacing = 1; ///< vgmapper::SmallestSpacing of index → world
};

//------------------------------------------------------------------------------
bool vtkVGReferenceMapper::Cast(
  vtkRenderer* ren, vtkVolume* vol, int width, int height, float* rgba, float* depth)
{
  Frame f;
  if (!this->CheckInput(ren, vol, f))
  {
    return false;
  }
  this->Tabulate(f);
  this->ChooseSteps(f);
  return this->SetUpShading(ren, f) && this->Integrate(ren, width, height, rgba, depth, f);
}

//------------------------------------------------------------------------------
bool vtkVGReferenceMapper::CheckInput(vtkRenderer* ren, vtkVolume* vol, Frame& f)
{
  vgmapper::InputRules rules;
  rules.Renderer = "the reference";
  rules.NeedsThickness = true;
  rules.BlendModes = { COMPOSITE_BLEND, MAXIMUM_INTENSITY_BLEND, MINIMUM_INTENSITY_BLEND,
    AVERAGE_INTENSITY_BLEND, ADDITIVE_BLEND, ISOSURFACE_BLEND };
  const std::string inputError = vgmapper::OpenFrame(this, ren, vol, rules, f);
  if (!inputError.empty())
  {
    vtkErrorMacro(<< inputError);
    return false;
  }
  if (this->Cropping)
  {
    vtkErrorMacro("Cropping is not modelled by the reference; turn it off.");
    return false;
  }
  const std::string propertyError = vtkVGTransferTable::CheckProperty(f.Property);
  if (!propertyError.empty())
  {
    vtkErrorMacro(<< propertyError);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkVGReferenceMapper::Tabulate(Frame& f)
{
  ReferenceFrame& frame = f.Kernel;
  vgmapper::PlaceBox(f.IndexToWorld, f.Dims, this->ClippingPlanes, frame.Geometry);
  frame.Dims = f.Dims;
  f.SmallestSpacing = vgmapper::SmallestSpacing(f.IndexToWorld);
  double* range = f.Range;
  vgmapper::RangeCache().Get(f.Scalars, 0, this->NumberOfThreads, range);
  vgmapper::ZeroIfEmpty(range);
  if (range[1] - range[0] < vg::SmallestScalarSpan)
  {
    range[1] = range[0]; // denormal data: a zero range, as vtkVGTransferTable makes it
  }
  TabulateTransfer(f.Property, range[0], range[1], frame.Transfer);
}

//------------------------------------------------------------------------------
void vtkVGReferenceMapper::ChooseSteps(Frame& f)
{
  vtkVolumeProperty* property = f.Property;
  vg::ReferenceSettings& s = f.Kernel.Settings;
  s.Mode = vgmapper::ToBlendMode(this->BlendMode);
  s.Linear = property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION;
  s.UnitDistance = property->GetScalarOpacityUnitDistance(0);
  s.InitialStep = this->InitialStepVoxels * f.SmallestSpacing;
  // The bound on a frame's work: no pass of a ray takes more than vg::MaxReferenceSamplesPerRay
  // samples along the volume's longest chord (plus one per cell face it crosses).
  s.LeastStep =
    vg::LeastStep(vg::LongestChord(f.IndexToWorld, f.Dims), vg::MaxReferenceSamplesPerRay);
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
  s.ScalarRange[0] = f.Range[0];
  s.ScalarRange[1] = f.Range[1];
  s.AverageRange[0] = this->AverageIPScalarRange[0];
  s.AverageRange[1] = this->AverageIPScalarRange[1];
  if (s.Mode == vg::BlendMode::Isosurface)
  {
    s.IsoValues = vgmapper::IsoValues(property);
  }
}

//------------------------------------------------------------------------------
bool vtkVGReferenceMapper::SetUpShading(vtkRenderer* ren, Frame& f)
{
  vtkVolumeProperty* property = f.Property;
  vg::ReferenceSettings& s = f.Kernel.Settings;
  const bool composite = s.Mode == vg::BlendMode::Composite || s.Mode == vg::BlendMode::Isosurface;
  const double span = std::max(f.Range[1] - f.Range[0], 0.0);
  // The ray caster's shading rule (coefficients, lights, the tiny-gradient threshold).
  const std::string shadingError = vgmapper::FrameShading(property, ren, ren->GetActiveCamera(),
    composite, span, f.SmallestSpacing, f.Kernel.Geometry.WorldToIndexLinear, s.Shading);
  if (!shadingError.empty())
  {
    vtkErrorMacro(<< shadingError);
    return false;
  }
  if (composite && vtkVGTransferTable::UsesGradientOpacity(property))
  {
    // Central differences of values in [min, max] bound every component by span / spacing.
    const double largest = std::sqrt(3.0) * span / f.SmallestSpacing;
    vg::ReferenceTransfer& g = f.Kernel.GradientOpacity;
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
    s.GradientOpacity = &f.Kernel.GradientOpacity;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkVGReferenceMapper::Integrate(
  vtkRenderer* ren, int width, int height, float* rgba, float* depth, Frame& f)
{
  vtkMatrix4x4* viewProjection = ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    static_cast<double>(width) / static_cast<double>(height), -1, 1);
  f.Kernel.Rays = vg::RayGenerator::FromInverseViewProjection(
    glm::inverse(vgmapper::ToGlm(viewProjection)), width, height);

  std::atomic<vtkIdType> samples{ 0 }, unconverged{ 0 };
  std::atomic<int> maxRefinements{ 0 };
  ReferenceWorker worker;
  if (!vtkArrayDispatch::DispatchByArray<vg::AOSNumericArrays>::Execute(f.Scalars, worker, f.Kernel,
        rgba, depth, this->NumberOfThreads, samples, unconverged, maxRefinements))
  {
    vtkErrorMacro("Unsupported scalar array " << f.Scalars->GetClassName()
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
