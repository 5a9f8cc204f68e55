#include "vtkVGSplatMapper.h"
#include "vgDispatchArrays.h"
#include "vgMapperSupport.h"
#include "vgSetters.h"
#include "vtkVGImageDisplay.h"
#include "vtkVGTransferTable.h"

#include "vgSplatKernel.h"
#include "vgSplatter.h"
#include "vgWorkBounds.h"

#include "vtkAlgorithm.h"
#include "vtkArrayDispatch.h"
#include "vtkAutoInit.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPlaneCollection.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

// VTK's OpenGL2 factories for every user of this library (see vtkVGRayCastMapper.cxx).
VTK_MODULE_INIT(vtkRenderingVolumeOpenGL2);

vtkStandardNewMacro(vtkVGSplatMapper);

// Non-finite values are refused, finite ones clamped (docs/input-policy.md).
vgSetFiniteClampMacro(vtkVGSplatMapper, KernelSigma, 0.05, 100.0);
vgSetFiniteClampMacro(vtkVGSplatMapper, KernelRadius, 0.1, 100.0);
vgSetFiniteClampMacro(vtkVGSplatMapper, OpacityThreshold, 0.0, 1.0);
vgSetFiniteClampMacro(vtkVGSplatMapper, EarlySplatTerminationOpacity, 0.0, 1.0);
vgSetFiniteClampMacro(vtkVGSplatMapper, LowPassVariance, 0.0, 100.0);
vgSetFiniteClampMacro(vtkVGSplatMapper, SheetSpacing, 0.05, 100.0);

namespace
{
/// Classifies the voxels into the splat list (once per data or transfer-function change).
struct CollectWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, const std::int64_t dims[3], const vg::TransferTable& table,
    double threshold, const double range[2], double unitDistance, const double keep[2],
    std::vector<vg::SplatVoxel>& voxels)
  {
    vg::CollectSplatVoxels(
      array->GetPointer(0), dims, table, threshold, range, unitDistance, keep[0], keep[1], voxels);
  }
};

vg::SplatBlend ToSplatBlend(int vtkBlendMode)
{
  switch (vtkBlendMode)
  {
    case vtkVolumeMapper::ADDITIVE_BLEND:
      return vg::SplatBlend::Additive;
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return vg::SplatBlend::Maximum;
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return vg::SplatBlend::Average;
    default:
      return vg::SplatBlend::Composite;
  }
}
} // namespace

struct vtkVGSplatMapper::Internals
{
  vtkNew<vtkVGTransferTable> Transfer;
  vgmapper::RangeCache Range; // the scalars' finite range, until they change
  vg::SplatKernel Kernel;
  double KernelBuilt[3] = { 0, 0, 0 }; // σ, R, resolution of the table
  vg::Splatter Splatter;
  // The voxel list and what it was built from.
  std::vector<vg::SplatVoxel> Voxels;
  vtkDataArray* VoxelsArray = nullptr;
  vtkMTimeType VoxelsBuildTime = 0;
  vtkIdType VoxelsTableBuild = -1;
  double VoxelsThreshold = -1;
  double VoxelsKeep[2] = { 0, 0 };
  double VoxelsUnitDistance = 0;
  std::int64_t VoxelsDims[3] = { 0, 0, 0 };
  std::vector<float> Image;
  std::vector<unsigned char> Display;
  vtkWeakPointer<vtkRenderer> BoundsRenderer; // whose camera GetBounds() pads for
  vtkWeakPointer<vtkVolume> BoundsVolume;     // whose matrix places the box in the world
  int BoundsSize[2] = { 0, 0 };               // the last frame's size, for a windowless renderer
  // The SheetSpacing last raised to the bound on sheets, and the world spacing used: warned once.
  double RaisedSheetSpacing[2] = { -1, -1 };
};

//------------------------------------------------------------------------------
vtkVGSplatMapper::vtkVGSplatMapper()
  : Internal(new Internals)
{
  this->DisplayPass = vtkVGImageDisplay::New();
}

//------------------------------------------------------------------------------
vtkVGSplatMapper::~vtkVGSplatMapper()
{
  this->DisplayPass->Delete();
}

//------------------------------------------------------------------------------
/// One frame of SplatImage: what the opening every mapper shares (vgmapper::OpenFrame) and the
/// table step find is all its steps read; the voxel list lives in Internals between frames.
struct vtkVGSplatMapper::Frame : vgmapper::FrameInput
{
};

//------------------------------------------------------------------------------
bool vtkVGSplatMapper::SplatImage(
  vtkRenderer* ren, vtkVolume* vol, int width, int height, double aspect, float* rgba, float* depth)
{
  this->Internal->BoundsRenderer = ren;
  this->Internal->BoundsVolume = vol;
  this->Internal->BoundsSize[0] = width;
  this->Internal->BoundsSize[1] = height;
  Frame f;
  if (!this->CheckInput(ren, vol, f) || !this->UpdateTables(f) || !this->UpdateVoxels(f))
  {
    return false;
  }
  this->Splat(ren, width, height, aspect, rgba, depth, f);
  return true;
}

//------------------------------------------------------------------------------
bool vtkVGSplatMapper::CheckInput(vtkRenderer* ren, vtkVolume* vol, Frame& f)
{
  vgmapper::InputRules rules;
  rules.Renderer = "the splatter"; // flat volumes too: each voxel's kernel has its own extent
  rules.BlendModes = { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND,
    vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, vtkVolumeMapper::ADDITIVE_BLEND };
  const std::string inputError = vgmapper::OpenFrame(this, ren, vol, rules, f);
  if (!inputError.empty())
  {
    vtkErrorMacro(<< inputError);
    return false;
  }
  if (this->Cropping || (this->ClippingPlanes && this->ClippingPlanes->GetNumberOfItems() > 0))
  {
    vtkErrorMacro("Cropping and clipping planes are not supported by the splatter.");
    return false;
  }
  if (f.Image->GetNumberOfPoints() >= (vtkIdType(1) << 32))
  {
    vtkErrorMacro("Volumes of 2^32 voxels or more are not supported by the splatter.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkVGSplatMapper::UpdateTables(Frame& f)
{
  Internals& in = *this->Internal;
  double* range = f.Range;
  in.Range.Get(f.Scalars, 0, this->NumberOfThreads, range);
  if (!in.Transfer->Update(f.Property, f.Scalars->GetDataType(), range))
  {
    vtkErrorMacro(<< in.Transfer->GetLastError());
    return false;
  }
  vgmapper::ZeroIfEmpty(range); // no finite value: no voxel is listed
  f.UnitDistance = in.Transfer->GetUnitDistance();
  return true;
}

//------------------------------------------------------------------------------
bool vtkVGSplatMapper::UpdateVoxels(Frame& f)
{
  Internals& in = *this->Internal;
  // The kernel's table: rebuilt when σ, R or the resolution change.
  if (in.KernelBuilt[0] != this->KernelSigma || in.KernelBuilt[1] != this->KernelRadius ||
    in.KernelBuilt[2] != this->FootprintResolution)
  {
    in.Kernel.Build(this->KernelSigma, this->KernelRadius, this->FootprintResolution);
    in.KernelBuilt[0] = this->KernelSigma;
    in.KernelBuilt[1] = this->KernelRadius;
    in.KernelBuilt[2] = this->FootprintResolution;
  }

  // The voxel list: rebuilt when the scalars, the table, the threshold or the kept range change.
  vtkDataArray* scalars = f.Scalars;
  const std::int64_t* dims = f.Dims;
  const bool average = this->BlendMode == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND;
  const double keep[2] = { average ? this->AverageIPScalarRange[0] : -VTK_DOUBLE_MAX,
    average ? this->AverageIPScalarRange[1] : VTK_DOUBLE_MAX };
  const double unitDistance = f.UnitDistance;
  if (in.VoxelsArray != scalars || scalars->GetMTime() > in.VoxelsBuildTime ||
    in.VoxelsTableBuild != in.Transfer->GetNumberOfBuilds() ||
    in.VoxelsThreshold != this->OpacityThreshold || in.VoxelsKeep[0] != keep[0] ||
    in.VoxelsKeep[1] != keep[1] || in.VoxelsUnitDistance != unitDistance ||
    in.VoxelsDims[0] != dims[0] || in.VoxelsDims[1] != dims[1] || in.VoxelsDims[2] != dims[2])
  {
    in.Voxels.clear();
    CollectWorker worker;
    if (!vtkArrayDispatch::DispatchByArray<vg::AOSNumericArrays>::Execute(scalars, worker, dims,
          in.Transfer->GetTable(), this->OpacityThreshold, f.Range, unitDistance, keep, in.Voxels))
    {
      vtkErrorMacro("Unsupported scalar array " << scalars->GetClassName()
                                                << " (contiguous arrays of numeric types only).");
      in.VoxelsArray = nullptr;
      return false;
    }
    in.Voxels.shrink_to_fit();
    in.VoxelsArray = scalars;
    in.VoxelsBuildTime = scalars->GetMTime();
    in.VoxelsTableBuild = in.Transfer->GetNumberOfBuilds();
    in.VoxelsThreshold = this->OpacityThreshold;
    in.VoxelsKeep[0] = keep[0];
    in.VoxelsKeep[1] = keep[1];
    in.VoxelsUnitDistance = unitDistance;
    std::copy(dims, dims + 3, in.VoxelsDims);
    ++this->NumberOfVoxelListBuilds;
  }
  this->VoxelListSize = static_cast<vtkIdType>(in.Voxels.size());
  return true;
}

//------------------------------------------------------------------------------
void vtkVGSplatMapper::Splat(
  vtkRenderer* ren, int width, int height, double aspect, float* rgba, float* depth, Frame& f)
{
  Internals& in = *this->Internal;
  vg::SplatFrameSettings settings;
  settings.IndexToWorld = f.IndexToWorld;
  vtkCamera* camera = ren->GetActiveCamera();
  settings.View = vgmapper::ToGlm(camera->GetViewTransformMatrix());
  settings.Projection = vgmapper::ToGlm(camera->GetProjectionTransformMatrix(aspect, -1, 1));
  settings.Perspective = !camera->GetParallelProjection();
  settings.Width = width;
  settings.Height = height;
  for (int a = 0; a < 3; ++a)
  {
    settings.Dims[a] = f.Dims[a];
  }
  settings.Mode = this->SplatMode == EWA
    ? vg::SplatMode::EWA
    : (this->SplatMode == AXIS_ALIGNED_SHEETS ? vg::SplatMode::AxisAlignedSheets
                                              : vg::SplatMode::ImageAlignedSheets);
  settings.Blend = ToSplatBlend(this->BlendMode);
  settings.TerminationOpacity = this->EarlySplatTerminationOpacity;
  settings.LowPassVariance = this->LowPassVariance;
  settings.SheetSpacingVoxels = this->SheetSpacing;
  settings.UnitDistance = f.UnitDistance;

  vg::Splatter& splatter = in.Splatter;
  splatter.Begin(settings, in.Kernel, in.Voxels);
  // The bounds on a frame's work (vgWorkBounds.h): image-aligned sheets more finely spaced than
  // vg::MaxSamplesPerRay across the volume's longest chord, or than vg::MaxSlabsPerSplat across
  // a kernel, are spread out; warned once per setting and resulting spacing, not every frame.
  if (settings.Mode == vg::SplatMode::ImageAlignedSheets &&
    splatter.GetSheetSpacingWorld() > splatter.GetRequestedSheetSpacingWorld())
  {
    const double used = splatter.GetSheetSpacingWorld();
    if (in.RaisedSheetSpacing[0] != this->SheetSpacing || in.RaisedSheetSpacing[1] != used)
    {
      vtkWarningMacro("SheetSpacing "
        << this->SheetSpacing << " voxels would take more than " << vg::MaxSamplesPerRay
        << " sheets across the volume's longest chord or cut a kernel of KernelRadius "
        << this->KernelRadius << " voxels into more than " << vg::MaxSlabsPerSplat
        << " slabs; using " << used << " world units instead.");
      in.RaisedSheetSpacing[0] = this->SheetSpacing;
      in.RaisedSheetSpacing[1] = used;
    }
  }
  // ParaView's VTK defaults to the Sequential SMP backend: ask for threads explicitly.
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ this->NumberOfThreads, "STDThread", false },
    [&]()
    {
      vtkSMPTools::For(0, static_cast<vtkIdType>(in.Voxels.size()), 16384,
        [&](vtkIdType first, vtkIdType last)
        { splatter.Project(static_cast<std::size_t>(first), static_cast<std::size_t>(last)); });
      splatter.Sort();
      vtkSMPTools::For(0, splatter.GetNumberOfTiles(), 1,
        [&](vtkIdType first, vtkIdType last)
        {
          for (vtkIdType tile = first; tile < last; ++tile)
          {
            splatter.RenderTile(static_cast<int>(tile), rgba, depth);
          }
        });
    });
  this->LastSampleCount = splatter.GetDrawnCount();
  this->LastSkippedSplatCount = splatter.GetSkippedCount();
  this->LastVisibleSplatCount = splatter.GetVisibleCount();
  this->LastFragmentCount = splatter.GetFragmentCount();
}

//------------------------------------------------------------------------------
void vtkVGSplatMapper::SetBoundsRenderer(vtkRenderer* ren)
{
  this->Internal->BoundsRenderer = ren;
}

//------------------------------------------------------------------------------
namespace
{
/// The data distance one pixel spans at the far corner of `bounds` (grown by `pad`), where a
/// pixel is widest under perspective, through the smallest scale of `matrix` (the vtkVolume's,
/// or none).
double DataPerPixel(
  vtkCamera* camera, vtkMatrix4x4* matrix, const int size[2], const double bounds[6], double pad)
{
  double smallestScale = 1.0;
  if (matrix)
  {
    smallestScale = VTK_DOUBLE_MAX;
    for (int c = 0; c < 3; ++c)
    {
      const double column[3] = { matrix->GetElement(0, c), matrix->GetElement(1, c),
        matrix->GetElement(2, c) };
      smallestScale = std::min(smallestScale, vtkMath::Norm(column));
    }
  }
  double worldPerPixel = 0;
  if (camera->GetParallelProjection())
  {
    worldPerPixel = 2.0 * camera->GetParallelScale() / size[1];
  }
  else
  {
    const double* eye = camera->GetPosition();
    const double* forward = camera->GetDirectionOfProjection();
    double farthest = 0;
    for (int corner = 0; corner < 8; ++corner)
    {
      double p[4] = { bounds[(corner & 1) ? 1 : 0], bounds[(corner & 2) ? 3 : 2],
        bounds[(corner & 4) ? 5 : 4], 1.0 };
      if (matrix)
      {
        matrix->MultiplyPoint(p, p);
      }
      farthest = std::max(farthest,
        (p[0] - eye[0]) * forward[0] + (p[1] - eye[1]) * forward[1] + (p[2] - eye[2]) * forward[2]);
    }
    const double halfAngle = 0.5 * vtkMath::RadiansFromDegrees(camera->GetViewAngle());
    const int across = camera->GetUseHorizontalViewAngle() ? size[0] : size[1];
    worldPerPixel = 2.0 * (farthest + pad * smallestScale) * std::tan(halfAngle) / across;
  }
  return worldPerPixel / smallestScale;
}
} // namespace

//------------------------------------------------------------------------------
double* vtkVGSplatMapper::GetBounds()
{
  double* bounds = this->Superclass::GetBounds(); // the data's box, in data coordinates
  if (bounds != this->Bounds)
  {
    std::copy(bounds, bounds + 6, this->Bounds);
  }
  auto* input = vtkImageData::SafeDownCast(this->GetDataSetInput());
  if (!input || !(this->Bounds[0] <= this->Bounds[1]) || !(this->Bounds[2] <= this->Bounds[3]) ||
    !(this->Bounds[4] <= this->Bounds[5]))
  {
    return this->Bounds; // empty: nothing to pad
  }
  // A voxel's kernel is cut at KernelRadius voxels: under any direction matrix its box is within
  // R times the largest spacing of its centre, the boundary voxels' splats reach that far.
  const double* spacing = input->GetSpacing();
  const double largestSpacing =
    std::max({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
  double pad = this->KernelRadius * largestSpacing;

  // EWA's low-pass widens every footprint in screen space: its ellipse's half extent grows from
  // (R/σ)√(σ²|J|²) to (R/σ)√(σ²|J|² + V) pixels, at most (R/σ)√V more. That width becomes a
  // world distance with the camera of the last frame (or of SetBoundsRenderer), taken at the
  // box corner farthest along the view direction, where a pixel is widest under perspective,
  // and a data distance through the smallest scale of the last frame's vtkVolume matrix. One
  // pixel more covers the perspective footprint's affine approximation (a second-order
  // difference) and the rounding of the compositor's pixel bounds.
  vtkRenderer* ren = this->Internal->BoundsRenderer;
  vtkCamera* camera = ren ? ren->GetActiveCamera() : nullptr;
  // The renderer's size in a window; the last frame's (RenderToImage's) without one.
  const int* rendererSize = ren ? ren->GetSize() : nullptr;
  const int* size = rendererSize && rendererSize[0] > 0 && rendererSize[1] > 0
    ? rendererSize
    : this->Internal->BoundsSize;
  if (camera && size[0] > 0 && size[1] > 0)
  {
    vtkVolume* vol = this->Internal->BoundsVolume;
    const double lowPass = this->SplatMode == EWA ? this->LowPassVariance : 0.0;
    const double pixels = this->KernelRadius / this->KernelSigma * std::sqrt(lowPass) + 1.0;
    const double dataPerPixel =
      DataPerPixel(camera, vol ? vol->GetMatrix() : nullptr, size, this->Bounds, pad);
    if (std::isfinite(dataPerPixel) && dataPerPixel > 0)
    {
      pad += pixels * dataPerPixel;
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    this->Bounds[2 * a] -= pad;
    this->Bounds[2 * a + 1] += pad;
  }
  return this->Bounds;
}

//------------------------------------------------------------------------------
int vtkVGSplatMapper::RenderToImage(
  vtkRenderer* ren, vtkVolume* vol, int width, int height, vtkImageData* out)
{
  this->LastSampleCount = this->LastSkippedSplatCount = this->LastVisibleSplatCount = 0;
  this->LastFragmentCount = 0;
  return vgmapper::RenderToImage(
    this, out, width, height,
    [&](float* rgba, float* depth)
    {
      return this->SplatImage(ren, vol, width, height,
        static_cast<double>(width) / static_cast<double>(height), rgba, depth);
    },
    this->LastRenderTimeInSeconds);
}

//------------------------------------------------------------------------------
void vtkVGSplatMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  this->LastSampleCount = this->LastSkippedSplatCount = this->LastVisibleSplatCount = 0;
  this->LastFragmentCount = 0;
  Internals& in = *this->Internal;
  vgmapper::RenderInViewport(
    this, this->DisplayPass, ren, vol, in.Image, in.Display,
    [&](const int size[2], const int*, float* rgba) {
      return this->SplatImage(
        ren, vol, size[0], size[1], ren->GetTiledAspectRatio(), rgba, nullptr);
    },
    this->LastRenderTimeInSeconds);
}

//------------------------------------------------------------------------------
void vtkVGSplatMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->DisplayPass->ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkVGSplatMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const modes[] = { "AxisAlignedSheets", "ImageAlignedSheets", "EWA" };
  os << indent << "SplatMode: " << modes[this->SplatMode] << "\n";
  os << indent << "KernelSigma: " << this->KernelSigma << " voxels\n";
  os << indent << "KernelRadius: " << this->KernelRadius << " voxels\n";
  os << indent << "FootprintResolution: " << this->FootprintResolution << "\n";
  os << indent << "OpacityThreshold: " << this->OpacityThreshold << "\n";
  os << indent << "EarlySplatTerminationOpacity: " << this->EarlySplatTerminationOpacity << "\n";
  os << indent << "LowPassVariance: " << this->LowPassVariance << " pixels^2\n";
  os << indent << "SheetSpacing: " << this->SheetSpacing << " voxels\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "LastRenderTimeInSeconds: " << this->LastRenderTimeInSeconds << "\n";
  os << indent << "LastSampleCount: " << this->LastSampleCount << "\n";
  os << indent << "LastSkippedSplatCount: " << this->LastSkippedSplatCount << "\n";
  os << indent << "LastVisibleSplatCount: " << this->LastVisibleSplatCount << "\n";
  os << indent << "LastFragmentCount: " << this->LastFragmentCount << "\n";
  os << indent << "VoxelListSize: " << this->VoxelListSize << "\n";
  os << indent << "NumberOfVoxelListBuilds: " << this->NumberOfVoxelListBuilds << "\n";
}
