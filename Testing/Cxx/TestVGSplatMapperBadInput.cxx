// Guards against crashes, hangs and silently wrong pixels on bad input and hard cases in
// vtkVGSplatMapper: every refused case reports a vtkErrorMacro and leaves a blank image of the
// requested size; every accepted hard case (empty volume, a single voxel, NaN voxels, a camera
// inside the volume, voxels behind the camera or straddling the near plane, very anisotropic
// spacing) follows its documented behaviour, checked here. Runs under ASan and UBSan in CI.
#include "vgTestChecks.h"
#include "vtkVGSplatMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "vgTestUtilities.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>

namespace
{
vgtest::Checks Expect;

vtkSmartPointer<vtkImageData> Cube(int n, double value, int components = 1)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(VTK_FLOAT, components);
  vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars())->FillValue(value);
  return image;
}

struct Scene
{
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkVGSplatMapper> mapper;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkRenderer> ren;
  vtkNew<vgtest::MessageObserver> observer;
  vtkNew<vtkImageData> out;
  Scene()
  {
    this->color->AddRGBPoint(0, 1, 1, 1);
    this->color->AddRGBPoint(1, 1, 1, 1);
    this->opacity->AddPoint(0, 0.0);
    this->opacity->AddPoint(1, 0.5);
    this->property->SetColor(this->color);
    this->property->SetScalarOpacity(this->opacity);
    this->volume->SetMapper(this->mapper);
    this->volume->SetProperty(this->property);
    this->mapper->AddObserver(vtkCommand::ErrorEvent, this->observer);
  }
  void Look(bool parallel)
  {
    // Framed on the data's box (the volume's bounds include the kernels' reach).
    this->ren->ResetCamera(this->mapper->GetInput()->GetBounds());
    this->ren->GetActiveCamera()->SetParallelProjection(parallel);
  }
  int Render()
  {
    this->observer->Reset();
    return this->mapper->RenderToImage(this->ren, this->volume, 24, 20, this->out);
  }
  bool Blank() const
  {
    int d[3];
    this->out->GetDimensions(d);
    return d[0] == 24 && d[1] == 20 && vgtest::MaxAbs(this->out) == 0;
  }
  bool Finite() const
  {
    vtkDataArray* a = this->out->GetPointData()->GetScalars();
    for (vtkIdType v = 0; v < 4 * a->GetNumberOfTuples(); ++v)
    {
      const double x = a->GetComponent(v / 4, v % 4);
      if (!std::isfinite(x) || x < 0 || x > 1 + 1e-6)
      {
        return false;
      }
    }
    return true;
  }
};

void Refused(Scene& s, const std::string& part, const std::string& what)
{
  const int result = s.Render();
  Expect(result == 0 && s.observer->ErrorContains(part) && s.Blank(), what + " is refused");
}
}

namespace
{
void RefusedInput()
{
  Scene s;
  Refused(s, "No input", "no input");
  vtkNew<vtkPolyData> poly;
  s.mapper->SetInputData(poly);
  Refused(s, "vtkImageData", "polydata input");
  s.mapper->SetInputData(Cube(5, 0.5, 3));
  Refused(s, "components", "3-component scalars");
  s.mapper->SetInputData(Cube(5, 0.5));
  s.Look(true);
  for (int blend : { vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, vtkVolumeMapper::ISOSURFACE_BLEND,
         vtkVolumeMapper::SLICE_BLEND })
  {
    s.mapper->SetBlendMode(blend);
    Refused(s, "not supported", "blend mode " + std::to_string(blend));
  }
  s.mapper->SetBlendModeToComposite();
  s.mapper->CroppingOn();
  Refused(s, "Cropping", "cropping");
  s.mapper->CroppingOff();
  Expect(s.mapper->RenderToImage(s.ren, s.volume, 0, 10, s.out) == 0, "zero image size");
  auto flat = Cube(5, 0.5);
  flat->SetSpacing(1, 0, 1);
  s.mapper->SetInputData(flat);
  Refused(s, "singular", "zero spacing");
  vtkNew<vtkVolumeProperty> bare;
  s.volume->SetProperty(bare);
  s.mapper->SetInputData(Cube(5, 0.5));
  Refused(s, "has no", "a property without transfer functions");
}

void EmptyVolume()
{
  // Empty volume: every voxel transparent → no splat listed, nothing projected, blank image.
  Scene s;
  s.mapper->SetInputData(Cube(16, 0.0));
  s.Look(false);
  Expect(s.Render() == 1 && s.Blank() && s.mapper->GetVoxelListSize() == 0 &&
      s.mapper->GetLastVisibleSplatCount() == 0 && s.mapper->GetLastFragmentCount() == 0,
    "empty volume: zero splats, no work, blank image");
}

void OneVoxel()
{
  // A 1x1x1 volume (its box is a point): one splat, finite pixels, centred.
  Scene s;
  s.mapper->SetInputData(Cube(1, 1.0));
  s.Look(true);
  s.ren->GetActiveCamera()->SetParallelScale(4);
  Expect(s.Render() == 1 && s.mapper->GetLastSampleCount() == 1 && s.Finite() &&
      vgtest::MaxAbs(s.out) > 0,
    "single-voxel volume: one splat drawn");
}

void NonFiniteVoxels()
{
  // NaN and Inf voxels are never listed: a cube of NaN with one finite voxel splats once.
  Scene s;
  auto image = Cube(6, std::numeric_limits<double>::quiet_NaN());
  image->SetScalarComponentFromDouble(0, 0, 0, 0, std::numeric_limits<double>::infinity());
  image->SetScalarComponentFromDouble(3, 3, 3, 0, 1.0);
  s.mapper->SetInputData(image);
  s.Look(false);
  Expect(s.Render() == 1 && s.mapper->GetVoxelListSize() == 1 && s.Finite(),
    "NaN/Inf voxels are not splatted");
}

void OpaqueVolume()
{
  // Fully opaque volume: finite, saturated, and most splats skipped.
  Scene s;
  s.opacity->AddPoint(1, 1.0);
  s.mapper->SetInputData(Cube(12, 1.0));
  s.Look(false);
  const int ok = s.Render();
  Expect(ok == 1 && s.Finite() && s.mapper->GetLastSkippedSplatCount() > 12 * 12 * 10,
    "fully opaque volume: " + std::to_string(s.mapper->GetLastSkippedSplatCount()) +
      " splats skipped");
}

void CameraInside()
{
  // Camera inside the volume (perspective): voxels behind the eye or before the near plane are
  // dropped, those straddling it are drawn whole; the image stays finite and nothing hangs.
  Scene s;
  s.mapper->SetInputData(Cube(20, 0.3));
  vtkCamera* camera = s.ren->GetActiveCamera();
  camera->SetPosition(9.5, 9.5, 9.5);
  camera->SetFocalPoint(9.5, 9.5, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetClippingRange(0.5, 100);
  for (int mode : { 0, 1, 2 })
  {
    s.mapper->SetSplatMode(mode);
    const int ok = s.Render();
    const vtkIdType visible = s.mapper->GetLastVisibleSplatCount();
    // In front of the eye: z < 9.5 - 0.5, i.e. k = 0 … 8 (9 slices of 400), minus the voxels
    // outside the 30° view cone or off screen.
    Expect(ok == 1 && s.Finite() && visible > 0 && visible <= 9 * 400,
      "camera inside the volume, mode " + std::to_string(mode) + ": " + std::to_string(visible) +
        " splats in front of the near plane");
  }
  // Move the near plane across the slice k = 8 (1.5 from the eye): its voxels drop out.
  s.mapper->SetSplatModeToEWA();
  camera->SetClippingRange(1.4, 100);
  s.Render();
  const vtkIdType before = s.mapper->GetLastVisibleSplatCount();
  camera->SetClippingRange(1.6, 100);
  s.Render();
  const vtkIdType after = s.mapper->GetLastVisibleSplatCount();
  Expect(after < before && s.Finite(),
    "a voxel centre behind the near plane is dropped (" + std::to_string(before) + " -> " +
      std::to_string(after) + ")");
}

void AnisotropicSpacing()
{
  // Very anisotropic spacing (1 : 1 : 20): footprints follow the spacing (a wrong Jacobian
  // would give a round blob); the image of one voxel seen from the side is 20x taller than wide.
  Scene s;
  auto image = Cube(5, 0.0);
  image->SetSpacing(1, 1, 20);
  image->SetScalarComponentFromDouble(2, 2, 2, 0, 1.0);
  s.mapper->SetInputData(image);
  s.mapper->SetBlendModeToAdditive();
  vtkCamera* camera = s.ren->GetActiveCamera();
  camera->SetFocalPoint(2, 2, 40);
  camera->SetPosition(2, 200, 40); // looking along -y: x horizontal, z vertical
  camera->SetViewUp(0, 0, 1);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(60);
  camera->SetClippingRange(1, 1000);
  s.mapper->SetLowPassVariance(0.0);
  vtkNew<vtkImageData> out;
  s.mapper->RenderToImage(s.ren, s.volume, 240, 240, out);
  int wide = 0, tall = 0;
  for (int i = 0; i < 240; ++i)
  {
    wide += out->GetScalarComponentAsDouble(i, 120, 0, 0) > 0 ? 1 : 0;
    tall += out->GetScalarComponentAsDouble(120, i, 0, 0) > 0 ? 1 : 0;
  }
  // Cut radius R = 3 voxels: 6 x-units (12 pixels) wide and 120 z-units (240 pixels) tall.
  Expect(wide >= 10 && wide <= 13 && tall >= 200,
    "anisotropic footprint " + std::to_string(wide) + " x " + std::to_string(tall) + " pixels");
}

void BoundedSheets()
{
  // The bound on sheets (vgWorkBounds.h): a 2 x 2 x 2 volume 4000 units long in z has a chord
  // of about 4000 smallest spacings, so SheetSpacing 0.05 would ask for 8e4 image-aligned
  // sheets. They are spread to 2^16, with one warning (not one per frame), and it renders.
  Scene s;
  auto tall = Cube(2, 0.5);
  tall->SetSpacing(1, 1, 4e3);
  s.mapper->SetInputData(tall);
  s.mapper->AddObserver(vtkCommand::WarningEvent, s.observer);
  s.Look(false);
  s.mapper->SetSplatModeToImageAlignedSheets();
  s.mapper->SetSheetSpacing(0.05);
  s.observer->Reset();
  vtkNew<vtkImageData> first, second;
  const int ok = s.mapper->RenderToImage(s.ren, s.volume, 16, 16, first);
  const int warnings = s.observer->Warnings;
  const bool named = s.observer->WarningContains("SheetSpacing 0.05");
  const int ok2 = s.mapper->RenderToImage(s.ren, s.volume, 16, 16, second);
  Expect(ok == 1 && ok2 == 1 && warnings == 1 && named && s.observer->Warnings == 1 &&
      s.observer->Errors == 0 && vgtest::FiniteUnitPremultiplied(second),
    "image-aligned sheets beyond the bound: spread, warned once (" + std::to_string(warnings) +
      " then " + std::to_string(s.observer->Warnings - warnings) + ")");
}

void BoundedSlabs()
{
  // The bound on slabs per kernel (vgWorkBounds.h; found by the fuzzing campaign, where it
  // took 29 s for one 40 x 40 frame under ASan): KernelRadius 100 with SheetSpacing 0.05 cut
  // every kernel into 4000 slabs, each drawing the whole footprint again. The spacing is
  // raised so that a kernel spans at most vg::MaxSlabsPerSplat of them, with one warning
  // that names both settings; the frame is the spread one's, finite and premultiplied.
  Scene s;
  s.mapper->SetInputData(Cube(6, 0.5));
  s.mapper->AddObserver(vtkCommand::WarningEvent, s.observer);
  s.Look(false);
  s.mapper->SetSplatModeToImageAlignedSheets();
  s.mapper->SetKernelRadius(100);
  s.mapper->SetSheetSpacing(0.05);
  s.observer->Reset();
  vtkNew<vtkImageData> fine, again;
  const int ok = s.mapper->RenderToImage(s.ren, s.volume, 40, 40, fine);
  const int warnings = s.observer->Warnings;
  const bool named =
    s.observer->WarningContains("KernelRadius 100") && s.observer->WarningContains("slabs");
  const int ok2 = s.mapper->RenderToImage(s.ren, s.volume, 40, 40, again);
  Expect(ok == 1 && ok2 == 1 && warnings == 1 && named && s.observer->Warnings == 1 &&
      s.observer->Errors == 0 && vgtest::FiniteUnitPremultiplied(again),
    "a large kernel with fine sheets: spacing raised to the slab bound, warned once (" +
      std::to_string(warnings) + " then " + std::to_string(s.observer->Warnings - warnings) + ")");
}

void NonFiniteSettings()
{
  // Issue 23: non-finite settings slipped through vtkSetClampMacro. SheetSpacing NaN hung the
  // image-aligned sheets (16³ volume, 32² image); OpacityThreshold and LowPassVariance NaN gave
  // a blank image without an error. Each is now refused with an error naming it, the value
  // kept, and the frame renders.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double bad : { nan, inf, -inf })
  {
    Scene s;
    s.mapper->SetInputData(Cube(16, 0.5));
    s.Look(false);
    s.mapper->SetSplatModeToImageAlignedSheets();
    s.observer->Reset();
    s.mapper->SetSheetSpacing(bad);
    s.mapper->SetOpacityThreshold(bad);
    s.mapper->SetLowPassVariance(bad);
    s.mapper->SetKernelSigma(bad);
    s.mapper->SetKernelRadius(bad);
    const double termination = s.mapper->GetEarlySplatTerminationOpacity();
    s.mapper->SetEarlySplatTerminationOpacity(bad);
    const bool refused = s.observer->Errors == 6 && s.observer->ErrorContains("SetSheetSpacing") &&
      s.observer->ErrorContains("SetOpacityThreshold") &&
      s.observer->ErrorContains("SetLowPassVariance") && s.mapper->GetSheetSpacing() == 1.0 &&
      s.mapper->GetOpacityThreshold() == 0.0 && s.mapper->GetLowPassVariance() == 1.0 &&
      s.mapper->GetKernelSigma() == 0.7 && s.mapper->GetKernelRadius() == 3.0 &&
      s.mapper->GetEarlySplatTerminationOpacity() == termination;
    for (int mode : { 0, 1, 2 })
    {
      s.mapper->SetSplatMode(mode);
      vtkNew<vtkImageData> out;
      s.observer->Reset();
      const int ok = s.mapper->RenderToImage(s.ren, s.volume, 32, 32, out);
      Expect(refused && ok == 1 && s.observer->Errors == 0 &&
          vgtest::FiniteUnitPremultiplied(out) && vgtest::MaxAbs(out) > 0.1,
        "non-finite settings (" + std::to_string(bad) + ") refused, the values kept; mode " +
          std::to_string(mode) + " renders");
    }
  }
}

void DenormalVolume()
{
  // Issue 23: a float64 volume whose values are all denormal (~1e-311): finite pixels in
  // [0, 1] in every blend mode and splat mode.
  for (const int blend :
    { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND,
      vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, vtkVolumeMapper::ADDITIVE_BLEND })
  {
    for (int mode : { 0, 1, 2 })
    {
      Scene s;
      auto denormal = vgtest::DenormalCube(16);
      double range[2];
      denormal->GetPointData()->GetScalars()->GetRange(range);
      s.color->RemoveAllPoints();
      s.color->AddRGBPoint(range[0], 1, 1, 1);
      s.color->AddRGBPoint(range[1], 1, 1, 1);
      s.opacity->RemoveAllPoints();
      s.opacity->AddPoint(range[0], 0.2);
      s.opacity->AddPoint(range[1], 0.8);
      s.mapper->SetInputData(denormal);
      s.mapper->SetBlendMode(blend);
      s.mapper->SetSplatMode(mode);
      s.Look(false);
      const int ok = s.Render();
      Expect(ok == 1 && s.observer->Errors == 0 && vgtest::FiniteUnitPremultiplied(s.out) &&
          vgtest::MaxAbs(s.out) > 0.05,
        "denormal float64 volume, blend " + std::to_string(blend) + ", mode " +
          std::to_string(mode) + ": finite pixels in [0, 1]");
    }
  }
}

} // namespace

int main()
{
  RefusedInput();
  EmptyVolume();
  OneVoxel();
  NonFiniteVoxels();
  OpaqueVolume();
  CameraInside();
  AnisotropicSpacing();
  BoundedSheets();
  BoundedSlabs();
  NonFiniteSettings();
  DenormalVolume();
  return Expect.Finish();
}
