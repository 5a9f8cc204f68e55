#include "vtkVGRayCastMapper.h"
#include "vgDispatchArrays.h"
#include "vgMapperSupport.h"
#include "vgSetters.h"
#include "vtkVGImageDisplay.h"
#include "vtkVGTransferTable.h"

#include "vgBlockGrid.h"
#include "vgRayCaster.h"
#include "vgRayGeneration.h"
#include "vgTileEntry.h"
#include "vgTransferTable.h"
#include "vgVolumeSampler.h"
#include "vgWorkBounds.h"

#include "vtkArrayDispatch.h"
#include "vtkAutoInit.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

// VTK's OpenGL2 factories (the render window, VTK's own volume mappers beside ours) registered
// for every user of this library, C++ and Python alike: `import volumegraphics` is enough.
VTK_MODULE_INIT(vtkRenderingVolumeOpenGL2);

vtkStandardNewMacro(vtkVGRayCastMapper);

// Non-finite values are refused, finite ones clamped (docs/input-policy.md).
vgSetFiniteClampMacro(vtkVGRayCastMapper, SampleDistance, 0.0, VTK_DOUBLE_MAX);
vgSetFiniteClampMacro(vtkVGRayCastMapper, EarlyRayTerminationOpacity, 0.0, 1.0);

namespace
{
// Square tiles of pixels are the unit of parallel work; a pixel's value depends only on its own
// ray, so the image is the same for any number of threads.
constexpr int TileSize = 16;

using vgmapper::ToGlm;

using AOSArrays = vg::AOSNumericArrays;

/// Everything the tiles need, fixed for the frame.
struct FrameSetup
{
  vg::RayGenerator Rays = vg::RayGenerator::FromCamera(vg::CameraParameters{}, 1, 1);
  vg::RayCastGeometry Geometry;
  vg::RayCastSettings Settings;
  const std::int64_t* Dims = nullptr; ///< the input's points per axis (FrameInput::Dims)
  const vg::TransferTable* Table = nullptr;
  const vg::BlockGrid* Blocks = nullptr;
  const float* DepthLimit = nullptr; ///< window depth per pixel of opaque geometry, or null
  /// Per tile: no ray of the tile meets a non-empty block before this distance
  /// (vg::TileEntryDistances); empty when not computed.
  std::vector<double> TileStart;
  /// Per image row: the columns [RowFirst, RowLast] outside which no ray meets the volume's
  /// box (vg::BoxRowSpans); empty when not computed.
  std::vector<int> RowFirst, RowLast;
};

/// The per-ray kernel for a voxel layout: scalars (vg::RayCaster) or dependent RGBA.
template <typename T>
struct ScalarKernel
{
  const vg::VolumeSampler<T> Volume;
  const vg::RayCaster<T> Caster;
  ScalarKernel(const T* data, const FrameSetup& f)
    : Volume(data, f.Dims)
    , Caster(this->Volume, *f.Table, f.Blocks, f.Settings, f.Geometry)
  {
  }
  vg::RGBA Cast(const vg::Ray& ray, const vg::Interval& clip, std::int64_t& samples,
    vg::RayScratch& scratch, double start) const
  {
    return this->Caster.Cast(ray, clip, samples, scratch, start);
  }
};

template <typename T>
struct RGBAKernel
{
  const vg::RGBARayCaster<T> Caster;
  RGBAKernel(const T* data, const FrameSetup& f)
    // Unsigned char colours are 0 … 255, float ones 0 … 1.
    : Caster(data, f.Dims, *f.Table, std::is_same<T, unsigned char>::value ? 1.0 / 255.0 : 1.0,
        f.Settings, f.Geometry)
  {
  }
  vg::RGBA Cast(const vg::Ray& ray, const vg::Interval& clip, std::int64_t& samples,
    vg::RayScratch& scratch, double /*start: no blocks for RGBA input*/) const
  {
    return this->Caster.Cast(ray, clip, samples, scratch);
  }
};

/// Casts the rays of whole tiles through a kernel; one kernel and scratch buffer per range.
template <typename T, template <typename> class Kernel>
struct TileCaster
{
  const FrameSetup* Frame;
  const T* Data;
  float* Image;           // premultiplied float RGBA, or null when Display is written instead
  unsigned char* Display; // 8-bit RGBA (vgmapper::ToDisplayByte), or null
  float* Depth;           // optional, one float per pixel
  int TilesX;
  std::atomic<vtkIdType>* Samples;

  void operator()(vtkIdType firstTile, vtkIdType endTile) const
  {
    const FrameSetup& f = *this->Frame;
    const Kernel<T> kernel(this->Data, f);
    const int width = f.Rays.GetWidth();
    const int height = f.Rays.GetHeight();
    std::int64_t samples = 0;
    vg::RayScratch scratch;
    const bool spans = !f.RowFirst.empty(); // vg::BoxRowSpans gave a bound
    for (vtkIdType tile = firstTile; tile < endTile; ++tile)
    {
      const int x0 = static_cast<int>(tile % this->TilesX) * TileSize;
      const int y0 = static_cast<int>(tile / this->TilesX) * TileSize;
      const double start = f.TileStart.empty() ? -std::numeric_limits<double>::infinity()
                                               : f.TileStart[static_cast<std::size_t>(tile)];
      if (start == std::numeric_limits<double>::infinity())
      {
        // No ray of the tile meets a non-empty block: every pixel is what Cast would return
        // for it (transparent, no contributing sample), without generating the rays.
        for (int j = y0; j < std::min(y0 + TileSize, height); ++j)
        {
          for (int i = x0; i < std::min(x0 + TileSize, width); ++i)
          {
            this->WriteEmpty(static_cast<std::size_t>(j) * width + i);
          }
        }
        continue;
      }
      // Each ray is seeded with the extremes of the pixel to its left and the one above
      // (RayScratch::Seed; the exact extreme, and the sampled one with space leaping, read
      // them). A tile starts unseeded, so the seeds do not depend on which thread casts it.
      const vg::Vec3 none(std::numeric_limits<double>::quiet_NaN());
      vg::Vec3 above[TileSize];
      std::fill(above, above + TileSize, none);
      for (int j = y0; j < std::min(y0 + TileSize, height); ++j)
      {
        scratch.Seed[0] = none;
        // Columns whose rays can meet the box; the others are what Cast returns for a ray
        // that misses (transparent, no contributing sample, so no seed for their neighbours).
        const int inFirst = spans ? f.RowFirst[static_cast<std::size_t>(j)] : 0;
        const int inLast = spans ? f.RowLast[static_cast<std::size_t>(j)] : width - 1;
        for (int i = x0; i < std::min(x0 + TileSize, width); ++i)
        {
          if (i < inFirst || i > inLast)
          {
            this->WriteEmpty(static_cast<std::size_t>(j) * width + i);
            scratch.Seed[0] = none;
            above[i - x0] = none;
            continue;
          }
          scratch.Seed[1] = above[i - x0];
          vg::Interval clip;
          const vg::Ray ray = f.Rays.PixelRay(i, j, &clip);
          if (f.DepthLimit)
          {
            // Opaque geometry already in the depth buffer stops the ray there.
            const float d = f.DepthLimit[static_cast<std::size_t>(j) * width + i];
            if (d < 1.0f)
            {
              clip.Far = std::min(clip.Far, f.Rays.DistanceAtDepth(i, j, d));
            }
          }
          const vg::RGBA pixel = kernel.Cast(ray, clip, samples, scratch, start);
          scratch.Seed[0] =
            std::isnan(scratch.HitT) ? none : ray.Origin + scratch.HitT * ray.Direction;
          above[i - x0] = scratch.Seed[0];
          const std::size_t index = static_cast<std::size_t>(j) * width + i;
          this->Write(index, pixel);
          if (this->Depth)
          {
            // Window depth of the first contributing sample (1: nothing on this ray).
            this->Depth[index] = std::isnan(scratch.HitT)
              ? 1.0f
              : static_cast<float>(f.Rays.DepthOfPoint(ray.Origin + scratch.HitT * ray.Direction));
          }
        }
      }
    }
    *this->Samples += static_cast<vtkIdType>(samples);
  }

  /// What Cast returns for a ray that meets nothing: transparent, depth 1.
  void WriteEmpty(std::size_t index) const
  {
    this->Write(index, vg::RGBA{ 0.f, 0.f, 0.f, 0.f });
    if (this->Depth)
    {
      this->Depth[index] = 1.0f;
    }
  }

  void Write(std::size_t index, const vg::RGBA& pixel) const
  {
    if (this->Image)
    {
      float* out = this->Image + 4 * index;
      out[0] = pixel.R;
      out[1] = pixel.G;
      out[2] = pixel.B;
      out[3] = pixel.A;
    }
    else
    {
      unsigned char* out = this->Display + 4 * index;
      out[0] = vgmapper::ToDisplayByte(pixel.R);
      out[1] = vgmapper::ToDisplayByte(pixel.G);
      out[2] = vgmapper::ToDisplayByte(pixel.B);
      out[3] = vgmapper::ToDisplayByte(pixel.A);
    }
  }
};

using RGBAArrays =
  vtkTypeList::Create<vtkAOSDataArrayTemplate<unsigned char>, vtkAOSDataArrayTemplate<float>>;

/// Dispatch target: tiles of the image over the worker threads, for one voxel layout.
template <template <typename> class Kernel>
struct CastWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, const FrameSetup& frame, float* image, unsigned char* display,
    float* depth, std::atomic<vtkIdType>& samples, int threads)
  {
    using T = typename ArrayT::ValueType;
    const int width = frame.Rays.GetWidth();
    const int height = frame.Rays.GetHeight();
    const int tilesX = (width + TileSize - 1) / TileSize;
    TileCaster<T, Kernel> caster{ &frame, array->GetPointer(0), image, display, depth, tilesX,
      &samples };
    const vtkIdType tiles = static_cast<vtkIdType>(tilesX) * ((height + TileSize - 1) / TileSize);
    // ParaView's VTK defaults to the Sequential SMP backend: ask for threads explicitly.
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads, "STDThread", false },
      [&]() { vtkSMPTools::For(0, tiles, 1, caster); });
  }
};

/// Builds the block ranges of a volume, slabs of blocks in parallel.
struct BlockWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, vg::BlockGrid& blocks, int threads)
  {
    auto* data = array->GetPointer(0);
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads, "STDThread", false },
      [&]()
      {
        vtkSMPTools::For(0, blocks.GetDims()[2], 1,
          [&](vtkIdType z0, vtkIdType z1) { blocks.Build(data, z0, z1); });
      });
  }
};

} // namespace

struct vtkVGRayCastMapper::Internals
{
  vtkNew<vtkVGTransferTable> Transfer;
  vgmapper::RangeCache Range; // the scalars' finite range, until they change
  // RGBA input: the scalar-opacity function of component 3 alone, rebuilt when it changes.
  vg::TransferTable AlphaTable;
  vtkMTimeType AlphaBuildTime = 0;
  double AlphaRange[2] = { 1, 0 };
  // Space leaping: block ranges follow the scalars (rebuilt when they change), the empty flags
  // follow the table (re-classified when it is rebuilt).
  vg::BlockGrid Blocks;
  vtkDataArray* BlocksArray = nullptr;
  vtkMTimeType BlocksBuildTime = 0;
  unsigned long BlocksTableVersion = ~0ul; // the table build the empty flags were made for
  // Shading's x^p table (ShadingSettings::SpecularTable), rebuilt when the power changes.
  std::vector<float> SpecularTable;
  double SpecularTablePower = std::numeric_limits<double>::quiet_NaN();
  // The SampleDistance last raised to the bound on samples per ray, and the distance it was
  // raised to: warned once, not on every frame.
  double RaisedSampleDistance[2] = { -1, -1 };
  std::vector<unsigned char> Display; // the window path's RGBA8 image for the display helper
  std::vector<float> DepthBuffer;     // the window's depth buffer over the viewport (Render path)
};

//------------------------------------------------------------------------------
vtkVGRayCastMapper::vtkVGRayCastMapper()
  : Internal(new Internals)
{
  this->DisplayPass = vtkVGImageDisplay::New();
}

//------------------------------------------------------------------------------
vtkVGRayCastMapper::~vtkVGRayCastMapper()
{
  this->DisplayPass->Delete();
}

//------------------------------------------------------------------------------
/// One frame of CastRays: what its steps find in the input and build from it, in the order they
/// run (CheckInput, UpdateTables, PlaceVolume, ChooseSampling, UpdateBlocks, SetUpShading,
/// SetUpRays) after the opening every mapper shares (vgmapper::OpenFrame, the base); Setup is
/// what the tiles read. RGBA: dependent 4-component voxels, colour 0-2, opacity from 3.
struct vtkVGRayCastMapper::Frame : vgmapper::FrameInput
{
  FrameSetup Setup;
};

//------------------------------------------------------------------------------
bool vtkVGRayCastMapper::CastRays(vtkRenderer* ren, vtkVolume* vol, int width, int height,
  double aspect, float* rgba, float* depth, const float* depthLimit, unsigned char* display,
  int* drawn)
{
  Frame f;
  if (!this->CheckInput(ren, vol, f) || !this->UpdateTables(f))
  {
    return false;
  }
  this->PlaceVolume(f);
  this->ChooseSampling(f);
  if (!this->UpdateBlocks(f) || !this->SetUpShading(ren, f))
  {
    return false;
  }
  this->SetUpRays(ren, width, height, aspect, depthLimit, drawn, f);
  return this->Dispatch(f, rgba, depth, display);
}

//------------------------------------------------------------------------------
bool vtkVGRayCastMapper::CheckInput(vtkRenderer* ren, vtkVolume* vol, Frame& f)
{
  vgmapper::InputRules rules;
  rules.Renderer = "the ray caster";
  rules.NeedsThickness = true;
  rules.DependentRGBA = true; // what vtkVGClassifier writes
  rules.BlendModes = { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND,
    vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, vtkVolumeMapper::AVERAGE_INTENSITY_BLEND,
    vtkVolumeMapper::ADDITIVE_BLEND, vtkVolumeMapper::ISOSURFACE_BLEND };
  const std::string inputError = vgmapper::OpenFrame(this, ren, vol, rules, f);
  if (!inputError.empty())
  {
    vtkErrorMacro(<< inputError);
    return false;
  }
  if (f.RGBA && f.Scalars->GetDataType() != VTK_UNSIGNED_CHAR &&
    f.Scalars->GetDataType() != VTK_FLOAT)
  {
    vtkErrorMacro("RGBA scalars must be unsigned char or float, not "
      << f.Scalars->GetDataTypeAsString() << ".");
    return false;
  }
  if (f.RGBA && this->BlendMode != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    vtkErrorMacro("RGBA (4-component, dependent) input renders in COMPOSITE mode only.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkVGRayCastMapper::UpdateTables(Frame& f)
{
  vtkDataArray* scalars = f.Scalars;
  vtkVolumeProperty* property = f.Property;
  const bool rgbaInput = f.RGBA;
  // The transfer functions become the table the classification filters use too (one
  // vtkVGTransferTable: validation, resolution, MTime cache), so the two cannot disagree.
  Internals& in = *this->Internal;
  double* range = f.Range;
  this->Internal->Range.Get(scalars, rgbaInput ? 3 : 0, this->NumberOfThreads, range);
  if (rgbaInput)
  {
    // RGBA: only the scalar-opacity function is used, on component 3 (the colour function is
    // ignored, as VTK's mappers do for dependent components).
    if (!this->UpdateAlphaTable(property, scalars, range))
    {
      return false;
    }
  }
  else if (!in.Transfer->Update(property, scalars->GetDataType(), range))
  {
    vtkErrorMacro(<< in.Transfer->GetLastError());
    return false;
  }
  vgmapper::ZeroIfEmpty(range);
  f.UnitDistance =
    rgbaInput ? property->GetScalarOpacityUnitDistance(0) : in.Transfer->GetUnitDistance();
  return true;
}

//------------------------------------------------------------------------------
void vtkVGRayCastMapper::PlaceVolume(Frame& f)
{
  FrameSetup& frame = f.Setup;
  vgmapper::PlaceBox(f.IndexToWorld, f.Dims, this->ClippingPlanes, frame.Geometry);
  frame.Dims = f.Dims;
  if (this->Cropping)
  {
    // Cropping planes are in the data's physical coordinates; along each index axis they map
    // to index (plane - origin) / spacing (exact for an identity direction matrix).
    const double* origin = f.Image->GetOrigin();
    const double* spacing = f.Image->GetSpacing();
    double planes[6];
    for (int a = 0; a < 3; ++a)
    {
      double lo = (this->CroppingRegionPlanes[2 * a] - origin[a]) / spacing[a];
      double hi = (this->CroppingRegionPlanes[2 * a + 1] - origin[a]) / spacing[a];
      planes[2 * a] = std::min(lo, hi);
      planes[2 * a + 1] = std::max(lo, hi);
    }
    if (this->CroppingRegionFlags == VTK_CROP_SUBVOLUME)
    {
      // The common case: one box, intersected exactly with every ray.
      for (int a = 0; a < 3; ++a)
      {
        frame.Geometry.BoxMin[a] = std::max(planes[2 * a], 0.0);
        frame.Geometry.BoxMax[a] = std::min(planes[2 * a + 1], static_cast<double>(f.Dims[a] - 1));
      }
    }
    else
    {
      frame.Geometry.CropRegions = true;
      std::copy(planes, planes + 6, frame.Geometry.CropPlanes);
      frame.Geometry.CropFlags = this->CroppingRegionFlags;
    }
  }
}

//------------------------------------------------------------------------------
void vtkVGRayCastMapper::ChooseSampling(Frame& f)
{
  Internals& in = *this->Internal;
  // World-space sample distance; 0 means half the smallest world-space voxel edge.
  double ds = this->SampleDistance;
  if (ds <= 0)
  {
    ds = 0.5 * vgmapper::SmallestSpacing(f.IndexToWorld);
  }
  // The bound on a frame's work: no ray takes more than vg::MaxSamplesPerRay samples, so a
  // tiny sample distance is raised to what the volume's longest chord allows (warned once per
  // setting and volume size).
  const double leastDs =
    vg::LeastStep(vg::LongestChord(f.IndexToWorld, f.Dims), vg::MaxSamplesPerRay);
  if (ds < leastDs)
  {
    if (in.RaisedSampleDistance[0] != this->SampleDistance || in.RaisedSampleDistance[1] != leastDs)
    {
      vtkWarningMacro("SampleDistance " << ds << " would take more than " << vg::MaxSamplesPerRay
                                        << " samples along the volume's longest chord; using "
                                        << leastDs << " instead.");
      in.RaisedSampleDistance[0] = this->SampleDistance;
      in.RaisedSampleDistance[1] = leastDs;
    }
    ds = leastDs;
  }
  vg::RayCastSettings& settings = f.Setup.Settings;
  settings.Mode = vgmapper::ToBlendMode(this->BlendMode);
  settings.SampleDistance = ds;
  this->LastSampleDistance = ds;
  settings.UnitDistance = f.UnitDistance;
  settings.ExactOpacity = this->OpacityModel == EXACT;
  settings.Linear = f.Property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION;
  settings.FrontToBack = this->CompositeOrder == FRONT_TO_BACK;
  settings.TerminationOpacity = this->EarlyRayTerminationOpacity;
  settings.SpaceLeaping = this->SpaceLeaping;
  settings.ExactExtremum = this->ExactExtremum;
  settings.ExtremumRefinement = this->ExtremumRefinement;
  settings.ClassifyBeforeInterpolation = this->ClassifyBeforeInterpolation;
  settings.AverageRange[0] = this->AverageIPScalarRange[0];
  settings.AverageRange[1] = this->AverageIPScalarRange[1];
  const double stepOverUnitDistance = ds / f.UnitDistance;

  if (f.RGBA)
  {
    in.AlphaTable.SetStep(stepOverUnitDistance, settings.ExactOpacity);
    f.Setup.Table = &in.AlphaTable;
  }
  else
  {
    in.Transfer->SetStep(stepOverUnitDistance, settings.ExactOpacity);
    f.Setup.Table = &in.Transfer->GetTable();
  }
}

//------------------------------------------------------------------------------
bool vtkVGRayCastMapper::UpdateBlocks(Frame& f)
{
  Internals& in = *this->Internal;
  vtkDataArray* scalars = f.Scalars;
  // Space-leaping blocks: ranges rebuilt when the scalars change, empty flags when the table
  // was rebuilt. Both cost one pass over the data or the blocks, never per frame.
  if (this->SpaceLeaping && !f.RGBA)
  {
    if (in.BlocksArray != scalars || scalars->GetMTime() > in.BlocksBuildTime)
    {
      in.Blocks.Resize(f.Dims);
      BlockWorker blockWorker;
      if (!vtkArrayDispatch::DispatchByArray<AOSArrays>::Execute(
            scalars, blockWorker, in.Blocks, this->NumberOfThreads))
      {
        vtkErrorMacro("Unsupported scalar array " << scalars->GetClassName()
                                                  << " (contiguous arrays of numeric types only).");
        return false;
      }
      in.BlocksArray = scalars;
      in.BlocksBuildTime = scalars->GetMTime();
      in.BlocksTableVersion = ~0ul;
    }
    // The empty flags depend on the table, re-made only when it was rebuilt.
    const unsigned long tableVersion = static_cast<unsigned long>(in.Transfer->GetNumberOfBuilds());
    if (in.BlocksTableVersion != tableVersion)
    {
      in.Blocks.Classify(in.Transfer->GetTable());
      in.BlocksTableVersion = tableVersion;
    }
    f.Setup.Blocks = &in.Blocks;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkVGRayCastMapper::SetUpShading(vtkRenderer* ren, Frame& f)
{
  Internals& in = *this->Internal;
  vtkVolumeProperty* property = f.Property;
  vg::RayCastSettings& settings = f.Setup.Settings;
  settings.ScalarRange[0] = f.Range[0];
  settings.ScalarRange[1] = f.Range[1];

  // Shading and gradient opacity: composite only (VTK's MIP, MinIP, average and additive are
  // unshaded). Lights and coefficients are per frame; the gradient-opacity table per frame too
  // (1024 entries: cheap next to one image).
  vtkCamera* camera = ren->GetActiveCamera();
  // Iso-surfaces are shaded like composite samples (VTK's GPU mapper does the same).
  const bool composite =
    settings.Mode == vg::BlendMode::Composite || settings.Mode == vg::BlendMode::Isosurface;
  if (settings.Mode == vg::BlendMode::Isosurface)
  {
    settings.IsoValues = vgmapper::IsoValues(property); // finite, sorted, without repeats
  }
  const double smallestSpacing = vgmapper::SmallestSpacing(f.IndexToWorld);
  const double span = std::max(f.Range[1] - f.Range[0], 0.0);
  const std::string shadingError = vgmapper::FrameShading(property, ren, camera, composite, span,
    smallestSpacing, f.Setup.Geometry.WorldToIndexLinear, settings.Shading);
  if (!shadingError.empty())
  {
    vtkErrorMacro(<< shadingError);
    return false;
  }
  if (settings.Shading.Enabled)
  {
    vg::ShadingSettings& shading = settings.Shading;
    // The x^p table follows the property's specular power, not the frame.
    if (!(in.SpecularTablePower == shading.SpecularPower))
    {
      shading.BuildSpecularTable();
      in.SpecularTable = shading.SpecularTable;
      in.SpecularTablePower = shading.SpecularPower;
    }
    shading.SpecularTable = in.SpecularTable;
  }
  if (composite && !f.RGBA && vtkVGTransferTable::UsesGradientOpacity(property))
  {
    // The classifier's gradient-opacity table (same function, same sizing rule).
    if (!in.Transfer->UpdateGradientOpacity(property))
    {
      vtkErrorMacro(<< in.Transfer->GetLastError());
      return false;
    }
    settings.GradientOpacity.Enabled = true;
    settings.GradientOpacity.Table = &in.Transfer->GetGradientOpacityTable();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkVGRayCastMapper::SetUpRays(vtkRenderer* ren, int width, int height, double aspect,
  const float* depthLimit, int* drawn, Frame& f)
{
  vtkCamera* camera = ren->GetActiveCamera();
  FrameSetup& frame = f.Setup;
  const vg::RayCastSettings& settings = frame.Settings;
  // Camera → rays: the inverse of VTK's own composite projection, so window centre, shear and
  // the clipping range are exactly VTK's.
  vtkMatrix4x4* viewProjection = camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  frame.Rays =
    vg::RayGenerator::FromInverseViewProjection(glm::inverse(ToGlm(viewProjection)), width, height);
  frame.DepthLimit = depthLimit;
  if (frame.Blocks && settings.Mode == vg::BlendMode::Composite && settings.FrontToBack)
  {
    // Where each tile's rays can first meet a non-empty block: compositing starts there
    // instead of leaping through the empty space in front of the data (lossless).
    vg::TileEntryDistances(frame.Rays, f.IndexToWorld, *frame.Blocks, TileSize, frame.TileStart);
  }

  // The rows' pixels whose rays can meet the box at all (every mode; none when a box corner
  // lies behind the eye, e.g. a camera inside the volume).
  if (vg::BoxRowSpans(frame.Rays, f.IndexToWorld, frame.Geometry.BoxMin, frame.Geometry.BoxMax,
        frame.RowFirst, frame.RowLast) &&
    drawn)
  {
    // Their bounding rectangle: every pixel outside it is transparent.
    drawn[0] = width;
    drawn[1] = height;
    drawn[2] = drawn[3] = -1;
    for (int j = 0; j < height; ++j)
    {
      const std::size_t row = static_cast<std::size_t>(j);
      if (frame.RowFirst[row] <= frame.RowLast[row])
      {
        drawn[0] = std::min(drawn[0], frame.RowFirst[row]);
        drawn[2] = std::max(drawn[2], frame.RowLast[row]);
        drawn[1] = std::min(drawn[1], j);
        drawn[3] = std::max(drawn[3], j);
      }
    }
  }
}

//------------------------------------------------------------------------------
bool vtkVGRayCastMapper::Dispatch(Frame& f, float* rgba, float* depth, unsigned char* display)
{
  vtkDataArray* scalars = f.Scalars;
  std::atomic<vtkIdType> samples{ 0 };
  if (f.RGBA)
  {
    CastWorker<RGBAKernel> worker;
    const bool dispatched = vtkArrayDispatch::DispatchByArray<RGBAArrays>::Execute(
      scalars, worker, f.Setup, rgba, display, depth, samples, this->NumberOfThreads);
    this->LastSampleCount = samples;
    if (!dispatched)
    {
      vtkErrorMacro("Unsupported RGBA array " << scalars->GetClassName() << ".");
    }
    return dispatched;
  }
  CastWorker<ScalarKernel> worker;
  if (!vtkArrayDispatch::DispatchByArray<AOSArrays>::Execute(
        scalars, worker, f.Setup, rgba, display, depth, samples, this->NumberOfThreads))
  {
    vtkErrorMacro("Unsupported scalar array " << scalars->GetClassName()
                                              << " (contiguous arrays of numeric types only).");
    return false;
  }
  this->LastSampleCount = samples;
  return true;
}

//------------------------------------------------------------------------------
bool vtkVGRayCastMapper::UpdateAlphaTable(
  vtkVolumeProperty* property, vtkDataArray* scalars, const double range[2])
{
  Internals& in = *this->Internal;
  // The one property check, without the colour function (the colour is the data's): a missing
  // or empty opacity function, a non-finite node, a unit distance not positive and finite.
  const std::string propertyError = vtkVGTransferTable::CheckProperty(property, false);
  if (!propertyError.empty())
  {
    vtkErrorMacro(<< propertyError);
    return false;
  }
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  double lo = range[0], hi = range[1];
  if (!(lo <= hi))
  {
    lo = hi = 0;
  }
  if (property->GetMTime() <= in.AlphaBuildTime && lo == in.AlphaRange[0] && hi == in.AlphaRange[1])
  {
    return true;
  }
  // Unsigned char: one entry per value (exact); float: 4096 entries, linear in between.
  const bool bytes = scalars->GetDataType() == VTK_UNSIGNED_CHAR;
  const std::size_t n = bytes ? static_cast<std::size_t>(hi - lo) + 1 : 4096;
  in.AlphaTable.Resize(n, lo, hi);
  for (std::size_t e = 0; e < n; ++e)
  {
    const double value = in.AlphaTable.ScalarOfEntry(e);
    in.AlphaTable.SetEntry(e, 1, 1, 1, std::min(std::max(opacity->GetValue(value), 0.0), 1.0));
  }
  in.AlphaBuildTime = property->GetMTime();
  in.AlphaRange[0] = lo;
  in.AlphaRange[1] = hi;
  return true;
}

//------------------------------------------------------------------------------
int vtkVGRayCastMapper::RenderToImage(
  vtkRenderer* ren, vtkVolume* vol, int width, int height, vtkImageData* out)
{
  this->LastSampleCount = 0;
  return vgmapper::RenderToImage(
    this, out, width, height,
    [&](float* rgba, float* depth)
    {
      return this->CastRays(ren, vol, width, height,
        static_cast<double>(width) / static_cast<double>(height), rgba, depth, nullptr);
    },
    this->LastRenderTimeInSeconds);
}

//------------------------------------------------------------------------------
void vtkVGRayCastMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  this->LastSampleCount = 0;
  Internals& in = *this->Internal;
  // The tiles write the display bytes directly: the window path keeps no float image.
  vgmapper::RenderBytesInViewport(
    this, this->DisplayPass, ren, vol, in.Display,
    [&](const int size[2], const int origin[2], unsigned char* rgba8, int drawn[4])
    {
      // Opaque geometry is drawn before volumes: its depth buffer stops the rays (intermixing).
      // It is read only when the renderer has drawn a prop before this volume or keeps the
      // depth of an earlier renderer (PreserveDepthBuffer); otherwise it holds the cleared far
      // plane, which stops no ray (VTK's fixed-point mapper decides the same way), and the
      // read (a full-viewport glReadPixels) is skipped.
      const bool geometry = ren->GetNumberOfPropsRendered() > 0 || ren->GetPreserveDepthBuffer();
      in.DepthBuffer.resize(geometry ? static_cast<std::size_t>(size[0]) * size[1] : 0);
      const float* depthLimit = nullptr;
      if (geometry && ren->GetRenderWindow() &&
        ren->GetRenderWindow()->GetZbufferData(origin[0], origin[1], origin[0] + size[0] - 1,
          origin[1] + size[1] - 1, in.DepthBuffer.data()) == VTK_OK)
      {
        depthLimit = in.DepthBuffer.data();
      }
      return this->CastRays(ren, vol, size[0], size[1], ren->GetTiledAspectRatio(), nullptr,
        nullptr, depthLimit, rgba8, drawn);
    },
    this->LastRenderTimeInSeconds, this->LastDisplayRectangle);
}

//------------------------------------------------------------------------------
void vtkVGRayCastMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->DisplayPass->ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkVGRayCastMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleDistance: " << this->SampleDistance
     << (this->SampleDistance <= 0 ? " (auto: half the smallest voxel spacing)" : "") << "\n";
  os << indent << "EarlyRayTerminationOpacity: " << this->EarlyRayTerminationOpacity << "\n";
  os << indent << "CompositeOrder: "
     << (this->CompositeOrder == FRONT_TO_BACK ? "FrontToBack" : "BackToFront") << "\n";
  os << indent << "OpacityModel: " << (this->OpacityModel == EXACT ? "Exact" : "Taylor") << "\n";
  os << indent << "SpaceLeaping: " << (this->SpaceLeaping ? "On" : "Off") << "\n";
  os << indent << "ExactExtremum: " << (this->ExactExtremum ? "On" : "Off") << "\n";
  os << indent << "ExtremumRefinement: " << this->ExtremumRefinement << "\n";
  os << indent
     << "ClassifyBeforeInterpolation: " << (this->ClassifyBeforeInterpolation ? "On" : "Off")
     << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "LastRenderTimeInSeconds: " << this->LastRenderTimeInSeconds << "\n";
  os << indent << "LastSampleCount: " << this->LastSampleCount << "\n";
  os << indent << "LastSampleDistance: " << this->LastSampleDistance << "\n";
  os << indent << "LastDisplayRectangle: " << this->LastDisplayRectangle[0] << " "
     << this->LastDisplayRectangle[1] << " " << this->LastDisplayRectangle[2] << " "
     << this->LastDisplayRectangle[3] << "\n";
}
