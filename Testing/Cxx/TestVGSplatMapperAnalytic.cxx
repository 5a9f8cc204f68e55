// Guards the splatter's reconstruction against closed-form answers and the ray caster: a single
// voxel's footprints must integrate over the image to the kernel's mass (a wrong Jacobian,
// amplitude, low-pass normalisation or spacing changes the sum), in every splat mode, both
// projections and with anisotropic spacing; the X-ray of a constant block must equal
// vtkVGRayCastMapper's ADDITIVE within the kernel's measured lattice ripple; the voxel list must
// be rebuilt on data / transfer-function / threshold changes and never on camera changes;
// 1 and 2 threads must give bit-identical images; opaque-pixel skipping must save splats
// without changing the composite by more than 1 - the termination opacity; GetBounds() must
// contain every pixel the splats draw (IceT crops each rank's image to the props' bounds).
#include "vgTestChecks.h"
#include "vtkVGRayCastMapper.h"
#include "vtkVGSplatMapper.h"

#include "vgSplatKernel.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "vgTestScenes.h"
#include "vgTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <string>

namespace
{
vgtest::Checks Expect;

const char* ModeName(int mode)
{
  static const char* const names[] = { "axis-aligned", "image-aligned", "EWA" };
  return names[mode];
}

vtkSmartPointer<vtkImageData> Zeros(int nx, int ny, int nz, const double spacing[3])
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->AllocateScalars(VTK_FLOAT, 1);
  vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars())->FillValue(0.0f);
  return image;
}

// White, constant opacity a for every value: a·ŝ is linear in the scalar, so the ray caster's
// X-ray of a trilinear field is exact and the splatter's is the Gaussian reconstruction's.
vtkSmartPointer<vtkVolumeProperty> ConstantOpacity(double a, double top, double atZero = -1)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 1, 1, 1);
  color->AddRGBPoint(top, 1, 1, 1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, atZero < 0 ? a : atZero);
  opacity->AddPoint(top, a);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(1.0);
  property->SetInterpolationTypeToLinear();
  return property;
}

// A camera on the +z side of the volume's centre looking down -z; parallel scale / view angle
// chosen so the image spans `span` world units vertically at the centre.
void CameraAlongZ(vtkRenderer* ren, vtkVolume* vol, bool parallel, double span, double distance)
{
  double b[6];
  vol->GetBounds(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  vtkCamera* camera = ren->GetActiveCamera();
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0], c[1], c[2] + distance);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(0.5 * span);
  camera->SetViewAngle(2.0 * std::atan(0.5 * span / distance) * 180.0 / 3.14159265358979);
  camera->SetClippingRange(0.1 * distance, 10 * distance);
}

double Sum(vtkImageData* image, int component)
{
  vtkFloatArray* a = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  double s = 0;
  for (vtkIdType p = 0; p < a->GetNumberOfTuples(); ++p)
  {
    s += a->GetTypedComponent(p, component);
  }
  return s;
}

void SingleVoxelMass()
{
  // One voxel of value 1 (ŝ = 1) with opacity a per unit distance: its X-ray footprints sum to
  // a/u · (voxel volume) over the image plane at the voxel, whatever the mode and projection.
  const double a = 0.3;
  for (bool anisotropic : { false, true })
  {
    const double spacing[3] = { 1.0, anisotropic ? 2.5 : 1.0, anisotropic ? 0.4 : 1.0 };
    auto image = Zeros(9, 9, 9, spacing);
    image->SetScalarComponentFromDouble(4, 4, 4, 0, 1.0);
    auto property = ConstantOpacity(a, 1.0, 0.0); // the zero voxels are transparent: one splat
    for (bool parallel : { true, false })
    {
      for (int mode : { 0, 1, 2 })
      {
        vtkNew<vtkVGSplatMapper> mapper;
        mapper->SetInputData(image);
        mapper->SetSplatMode(mode);
        mapper->SetBlendModeToAdditive();
        auto volume = vgtest::MakeVolume(mapper, property);
        vtkNew<vtkRenderer> ren;
        const double span = anisotropic ? 24.0 : 12.0, distance = 40.0;
        CameraAlongZ(ren, volume, parallel, span, distance);
        const int n = 96;
        vtkNew<vtkImageData> out;
        mapper->RenderToImage(ren, volume, n, n, out);
        // The voxel sits at the focal point: pixels there are span/n world units wide.
        const double pixelArea = (span / n) * (span / n);
        const double volumeOfVoxel = spacing[0] * spacing[1] * spacing[2];
        const double mass = Sum(out, 0) * pixelArea;
        const double expected = a * volumeOfVoxel;
        // Bound: the footprint table's error (1.2e-5) and the Riemann sum of a Gaussian of
        // ≥ 5 pixels' σ on a pixel grid (< 1e-6); 1e-4 relative leaves room for float pixels.
        Expect(std::abs(mass - expected) < 1e-4 * expected && mapper->GetLastSampleCount() == 1,
          std::string("single voxel mass, ") + ModeName(mode) + (parallel ? " ortho" : " persp") +
            (anisotropic ? " anisotropic" : "") + ": " + std::to_string(mass) +
            " == a V = " + std::to_string(expected));
      }
    }
  }
}

void XRayOfConstantBlock()
{
  // A 14³ block of 100 in a 24³ field of 0; opacity constant, so a·ŝ is the trilinear (ray
  // caster) or Gaussian (splatter) reconstruction of a block: along z both integrate to 14 a/u
  // at interior pixels, the splatter up to its lattice ripple.
  const double spacing[3] = { 1, 1, 1 };
  auto image = Zeros(24, 24, 24, spacing);
  for (int k = 5; k < 19; ++k)
    for (int j = 5; j < 19; ++j)
      for (int i = 5; i < 19; ++i)
        image->SetScalarComponentFromDouble(i, j, k, 0, 100.0);
  const double a = 0.05;
  auto property = ConstantOpacity(a, 100.0);
  vg::SplatKernel kernel; // the mapper's defaults
  for (bool parallel : { true, false })
  {
    // Orthographic rays run along a grid axis: the 2D footprint lattice's ripple bounds the
    // error. Perspective rays are tilted (and EWA's affine approximation is local): the 3D
    // lattice ripple, the variation of the reconstructed field itself, bounds their integral.
    const double ripple = parallel ? kernel.LatticeRipple2D(17) : kernel.LatticeRipple3D(9);
    const double bound = ripple + 2 * kernel.GetMaximumTableError() + 1e-5;
    vtkNew<vtkVGRayCastMapper> caster;
    caster->SetInputData(image);
    caster->SetBlendModeToAdditive();
    caster->SetSampleDistance(0.25);
    auto volume = vgtest::MakeVolume(caster, property);
    vtkNew<vtkRenderer> ren;
    CameraAlongZ(ren, volume, parallel, 30.0, 200.0);
    const int n = 61;
    vtkNew<vtkImageData> reference;
    caster->RenderToImage(ren, volume, n, n, reference);
    for (int mode : { 0, 1, 2 })
    {
      vtkNew<vtkVGSplatMapper> mapper;
      mapper->SetInputData(image);
      mapper->SetSplatMode(mode);
      mapper->SetBlendModeToAdditive();
      volume->SetMapper(mapper);
      vtkNew<vtkImageData> out;
      mapper->RenderToImage(ren, volume, n, n, out);
      // Interior pixels: within 2.5 voxels of the centre line (the block edge is 7 voxels away,
      // the low-passed footprint reaches < 4).
      double worst = 0, expected = 14 * a;
      for (int j = n / 2 - 5; j <= n / 2 + 5; ++j)
      {
        for (int i = n / 2 - 5; i <= n / 2 + 5; ++i)
        {
          const double s = out->GetScalarComponentAsDouble(i, j, 0, 0);
          const double r = reference->GetScalarComponentAsDouble(i, j, 0, 0);
          worst = std::max(worst, std::abs(s - r) / r);
          if (i == n / 2 && j == n / 2)
          {
            Expect(std::abs(r - expected) < 1e-5,
              "ray caster X-ray of the block = 14 a: " + std::to_string(r));
          }
        }
      }
      Expect(worst < bound,
        std::string("X-ray of a constant block, ") + ModeName(mode) +
          (parallel ? " ortho" : " persp") + ": worst relative difference to the ray caster " +
          std::to_string(worst) + " < ripple bound " + std::to_string(bound));
    }
    volume->SetMapper(caster);
  }
}

struct MLScene
{
  vtkNew<vtkVGMarschnerLobbSource> source;
  vtkSmartPointer<vtkVolumeProperty> property = vgtest::MarschnerLobbProperty(true);
  vtkNew<vtkVGSplatMapper> mapper;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkRenderer> ren;
  MLScene(bool parallel)
  {
    this->source->SetDimensions(33, 33, 33);
    this->source->Update();
    this->mapper->SetInputConnection(this->source->GetOutputPort());
    this->volume->SetMapper(this->mapper);
    this->volume->SetProperty(this->property);
    this->ren->AddVolume(this->volume);
    vgtest::ObliqueCamera(this->ren, parallel);
  }
  vtkSmartPointer<vtkImageData> Render(int n = 64)
  {
    auto out = vtkSmartPointer<vtkImageData>::New();
    this->mapper->RenderToImage(this->ren, this->volume, n, n, out);
    return out;
  }
};

bool Identical(vtkImageData* a, vtkImageData* b)
{
  for (const char* name : { "RGBA", "Depth" })
  {
    vtkFloatArray* x = vtkFloatArray::SafeDownCast(a->GetPointData()->GetArray(name));
    vtkFloatArray* y = vtkFloatArray::SafeDownCast(b->GetPointData()->GetArray(name));
    const std::size_t bytes = sizeof(float) * x->GetNumberOfValues();
    if (x->GetNumberOfValues() != y->GetNumberOfValues() ||
      std::memcmp(x->GetPointer(0), y->GetPointer(0), bytes) != 0)
    {
      return false;
    }
  }
  return true;
}

void ThreadsAreBitIdentical()
{
  for (bool parallel : { true, false })
  {
    MLScene scene(parallel);
    for (int mode : { 0, 1, 2 })
    {
      for (int blend : { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::ADDITIVE_BLEND,
             vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, vtkVolumeMapper::AVERAGE_INTENSITY_BLEND })
      {
        scene.mapper->SetSplatMode(mode);
        scene.mapper->SetBlendMode(blend);
        scene.mapper->SetNumberOfThreads(1);
        auto one = scene.Render(80);
        scene.mapper->SetNumberOfThreads(2);
        auto two = scene.Render(80);
        Expect(Identical(one, two) && vgtest::MaxAbs(one) > 0,
          std::string("1 and 2 threads bit-identical, ") + ModeName(mode) + " blend " +
            std::to_string(blend) + (parallel ? " ortho" : " persp"));
      }
    }
  }
}

void VoxelListFollowsDataAndTransferFunction()
{
  MLScene scene(true);
  scene.Render(32);
  const vtkIdType listed = scene.mapper->GetVoxelListSize();
  Expect(scene.mapper->GetNumberOfVoxelListBuilds() == 1 && listed > 0 && listed < 33 * 33 * 33,
    "first frame builds the list of " + std::to_string(listed) + " voxels");
  scene.ren->GetActiveCamera()->Azimuth(40);
  scene.mapper->SetSplatModeToImageAlignedSheets();
  scene.Render(32);
  scene.Render(32);
  Expect(scene.mapper->GetNumberOfVoxelListBuilds() == 1, "camera and mode changes keep it");
  scene.property->GetScalarOpacity()->AddPoint(0.25, 0.2);
  scene.Render(32);
  Expect(
    scene.mapper->GetNumberOfVoxelListBuilds() == 2 && scene.mapper->GetVoxelListSize() > listed,
    "a transfer-function change rebuilds it (" + std::to_string(scene.mapper->GetVoxelListSize()) +
      " voxels)");
  scene.source->SetAlpha(0.3);
  scene.Render(32);
  Expect(scene.mapper->GetNumberOfVoxelListBuilds() == 3, "a data change rebuilds it");
  const vtkIdType before = scene.mapper->GetVoxelListSize();
  scene.mapper->SetOpacityThreshold(0.1);
  scene.Render(32);
  Expect(
    scene.mapper->GetNumberOfVoxelListBuilds() == 4 && scene.mapper->GetVoxelListSize() < before,
    "a threshold change rebuilds it");
}

void OpaqueSkippingSavesSplats()
{
  // A fully opaque volume seen front to back: after the first layers every pixel is opaque.
  const double spacing[3] = { 1, 1, 1 };
  auto image = Zeros(20, 20, 20, spacing);
  vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars())->FillValue(1.0f);
  auto property = ConstantOpacity(0.9, 1.0);
  for (int mode : { 0, 1, 2 })
  {
    vtkNew<vtkVGSplatMapper> mapper;
    mapper->SetInputData(image);
    mapper->SetSplatMode(mode);
    auto volume = vgtest::MakeVolume(mapper, property);
    vtkNew<vtkRenderer> ren;
    CameraAlongZ(ren, volume, true, 14.0, 100.0);
    vtkNew<vtkImageData> skipped;
    mapper->RenderToImage(ren, volume, 48, 48, skipped);
    const vtkIdType drawn = mapper->GetLastSampleCount();
    const vtkIdType saved = mapper->GetLastSkippedSplatCount();
    mapper->SetEarlySplatTerminationOpacity(1.0);
    vtkNew<vtkImageData> full;
    mapper->RenderToImage(ren, volume, 48, 48, full);
    double worst = 0;
    for (vtkIdType p = 0; p < 48 * 48; ++p)
    {
      for (int c = 0; c < 4; ++c)
      {
        worst = std::max(worst,
          std::abs(skipped->GetPointData()->GetScalars()->GetComponent(p, c) -
            full->GetPointData()->GetScalars()->GetComponent(p, c)));
      }
    }
    // With termination 1, only pixels of opacity exactly 1.0 (in double) skip: lossless.
    Expect(saved > drawn && drawn + saved == 8000 && mapper->GetLastSkippedSplatCount() < saved &&
        worst <= 0.01 + 1e-6,
      std::string("opaque skipping, ") + ModeName(mode) + ": " + std::to_string(drawn) +
        " drawn, " + std::to_string(saved) + " skipped of 8000; image within " +
        std::to_string(worst) + " of the full composite");
  }
}

// The pixel rectangle (pixel-centre coordinates, as the splatter's) that the 8 corners of a
// world box project to, for an n x n image.
void ProjectBox(vtkRenderer* ren, const double b[6], int n, double rect[4])
{
  vtkMatrix4x4* m = ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(1.0, -1, 1);
  rect[0] = rect[2] = VTK_DOUBLE_MAX;
  rect[1] = rect[3] = -VTK_DOUBLE_MAX;
  for (int corner = 0; corner < 8; ++corner)
  {
    double p[4] = { b[(corner & 1) ? 1 : 0], b[(corner & 2) ? 3 : 2], b[(corner & 4) ? 5 : 4], 1 };
    m->MultiplyPoint(p, p);
    const double x = (p[0] / p[3] + 1.0) * 0.5 * n - 0.5, y = (p[1] / p[3] + 1.0) * 0.5 * n - 0.5;
    rect[0] = std::min(rect[0], x);
    rect[1] = std::max(rect[1], x);
    rect[2] = std::min(rect[2], y);
    rect[3] = std::max(rect[3], y);
  }
}

// Pixels that show (any premultiplied channel at half an 8-bit level or more) whose square lies
// wholly outside the rectangle: what a compositor cropping to the prop's bounds would cut.
int PixelsOutside(vtkImageData* out, int n, const double rect[4])
{
  vtkFloatArray* a = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
  int outside = 0;
  for (int y = 0; y < n; ++y)
  {
    for (int x = 0; x < n; ++x)
    {
      bool shows = false;
      for (int c = 0; c < 4; ++c)
      {
        shows = shows || a->GetTypedComponent(y * n + x, c) >= 0.5 / 255.0;
      }
      const bool inside =
        x + 0.5 > rect[0] && x - 0.5 < rect[1] && y + 0.5 > rect[2] && y - 0.5 < rect[3];
      outside += (shows && !inside) ? 1 : 0;
    }
  }
  return outside;
}

void BoundsCoverEveryDrawnPixel()
{
  // IceT (ParaView's parallel view) crops each piece's image to the projection of the props'
  // bounds. The boundary voxels' kernels, and in EWA mode the screen-space low-pass, reach
  // beyond the data's box: GetBounds() must include them, near and far (where a voxel is a
  // fraction of a pixel and the low-pass dominates), in every mode, projection and under a
  // vtkVolume rotation and scale. The data's own box must miss pixels in some of these cases,
  // or the check would pass without the padding.
  const double spacing[3] = { 1.0, 1.5, 0.8 };
  auto image = Zeros(6, 6, 6, spacing);
  vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars())->FillValue(1.0f);
  auto property = ConstantOpacity(0.6, 1.0);
  int missedByDataBox = 0;
  for (bool transformed : { false, true })
  {
    for (bool parallel : { true, false })
    {
      for (int mode : { 0, 1, 2 })
      {
        for (double span : { 20.0, 300.0 })
        {
          vtkNew<vtkVGSplatMapper> mapper;
          mapper->SetInputData(image);
          mapper->SetSplatMode(mode);
          auto volume = vgtest::MakeVolume(mapper, property);
          if (transformed)
          {
            volume->RotateZ(30);
            volume->RotateX(20);
            volume->SetScale(0.5, 0.5, 0.5);
          }
          vtkNew<vtkRenderer> ren;
          CameraAlongZ(ren, volume, parallel, span, 60.0);
          const int n = 64;
          vtkNew<vtkImageData> out;
          mapper->RenderToImage(ren, volume, n, n, out);
          double bounds[6], rect[4];
          volume->GetBounds(bounds); // through the mapper's padded bounds
          ProjectBox(ren, bounds, n, rect);
          const int outside = PixelsOutside(out, n, rect);
          // The data's box alone, placed by the volume's matrix.
          double data[6],
            dataWorld[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
              VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
          image->GetBounds(data);
          for (int corner = 0; corner < 8; ++corner)
          {
            double p[4] = { data[(corner & 1) ? 1 : 0], data[(corner & 2) ? 3 : 2],
              data[(corner & 4) ? 5 : 4], 1 };
            volume->GetMatrix()->MultiplyPoint(p, p);
            for (int a = 0; a < 3; ++a)
            {
              dataWorld[2 * a] = std::min(dataWorld[2 * a], p[a]);
              dataWorld[2 * a + 1] = std::max(dataWorld[2 * a + 1], p[a]);
            }
          }
          double dataRect[4];
          ProjectBox(ren, dataWorld, n, dataRect);
          missedByDataBox += PixelsOutside(out, n, dataRect);
          Expect(outside == 0 && mapper->GetLastSampleCount() > 0,
            std::string("bounds cover the drawn pixels, ") + ModeName(mode) +
              (parallel ? " ortho" : " persp") + (transformed ? " rotated+scaled" : "") + " span " +
              std::to_string(span) + ": " + std::to_string(outside) +
              " pixels outside the projected GetBounds()");
        }
      }
    }
  }
  Expect(missedByDataBox > 0,
    "the data's own box misses drawn pixels (" + std::to_string(missedByDataBox) +
      "), so the check above tests the padding");
}
}

int main()
{
  SingleVoxelMass();
  XRayOfConstantBlock();
  ThreadsAreBitIdentical();
  VoxelListFollowsDataAndTransferFunction();
  OpaqueSkippingSavesSplats();
  BoundsCoverEveryDrawnPixel();
  return Expect.Finish();
}
