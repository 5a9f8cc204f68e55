// The reference renderer is what every speed-against-error figure is measured against, so it
// must itself be right. Guards against: a reference that does not converge (pixels left
// unconverged, or a tighter tolerance moving the image), a wrong optical model (closed-form
// answers for a constant box and a linear ramp, composite and X-ray, trilinear and nearest),
// inexact extremum/iso solvers, the ray caster losing its second-order convergence towards it,
// and bad input that would crash or silently render.
#include "vgTestChecks.h"
#include "vtkVGImageMetrics.h"
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVGRayCastMapper.h"
#include "vtkVGReferenceMapper.h"

#include "vgTestScenes.h"
#include "vgTestUtilities.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <string>

namespace
{
vgtest::Checks Expect;

// Camera on the +z axis looking down -z at (cx, cy, cz), orthographic; an odd image so the
// centre pixel's ray is the axis x = cx, y = cy.
void AxisCamera(vtkRenderer* ren, double cx, double cy, double cz, double far)
{
  vtkCamera* camera = ren->GetActiveCamera();
  camera->SetFocalPoint(cx, cy, cz);
  camera->SetPosition(cx, cy, cz + far);
  camera->SetViewUp(0, 1, 0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(4);
  camera->SetClippingRange(0.5 * far - 0.01, 3 * far);
}

// Centre pixel (RGBA) of a RenderToImage of `mapper`, size x size.
template <class Mapper>
void Centre(Mapper* mapper, vtkRenderer* ren, vtkVolume* volume, int size, double rgba[4])
{
  vtkNew<vtkImageData> out;
  mapper->RenderToImage(ren, volume, size, size, out);
  auto* pixels = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
  const vtkIdType centre = static_cast<vtkIdType>(size / 2) * size + size / 2;
  for (int c = 0; c < 4; ++c)
  {
    rgba[c] = pixels->GetComponent(centre, c);
  }
}

void ConstantBox()
{
  // 11³ voxels of spacing 0.5: the chord along z through the centre is L = 5 world units.
  vtkNew<vtkImageData> image;
  image->SetDimensions(11, 11, 11);
  image->SetSpacing(0.5, 0.5, 0.5);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars())->FillValue(100);
  vtkNew<vtkRenderer> ren;
  AxisCamera(ren, 2.5, 2.5, 2.5, 20);
  vtkNew<vtkVolume> volume;
  vtkNew<vtkVGReferenceMapper> mapper;
  mapper->SetInputData(image);
  volume->SetMapper(mapper);

  // Composite: 1 - (1 - a)^(L/u), colour white.
  const double a = 0.2, u = 0.7, L = 5.0;
  volume->SetProperty(vgtest::WhiteRampProperty(0, a, 255, a, u, true));
  double rgba[4];
  Centre(mapper.Get(), ren, volume, 31, rgba);
  const double expected = 1 - std::pow(1 - a, L / u);
  Expect(std::abs(rgba[3] - expected) < 1e-6 && std::abs(rgba[0] - expected) < 1e-6,
    "constant box composite " + std::to_string(rgba[3]) + " = 1 - (1-a)^(L/u) " +
      std::to_string(expected));
  Expect(mapper->GetLastUnconvergedPixelCount() == 0, "constant box: every pixel converged");

  // X-ray: a constant field (zero range) normalises to 1, so the sum is a L / u.
  mapper->SetBlendMode(vtkVolumeMapper::ADDITIVE_BLEND);
  volume->SetProperty(vgtest::WhiteRampProperty(0, 0.05, 255, 0.05, u, true));
  Centre(mapper.Get(), ren, volume, 31, rgba);
  Expect(std::abs(rgba[0] - 0.05 * L / u) < 1e-6,
    "constant box X-ray " + std::to_string(rgba[0]) + " = a L / u " + std::to_string(0.05 * L / u));
}

void Ramp()
{
  // f = z index over 41 slices (values 0 … 40), ray along z through x = y = 1: the
  // reconstruction is exact for trilinear, and piecewise constant for nearest.
  vtkNew<vtkImageData> image;
  image->SetDimensions(3, 3, 41);
  image->AllocateScalars(VTK_FLOAT, 1);
  auto* values = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  for (vtkIdType p = 0; p < values->GetNumberOfTuples(); ++p)
  {
    values->SetValue(p, static_cast<float>(p / 9));
  }
  vtkNew<vtkRenderer> ren;
  AxisCamera(ren, 1, 1, 20, 100);
  vtkNew<vtkVolume> volume;
  vtkNew<vtkVGReferenceMapper> mapper;
  mapper->SetInputData(image);
  volume->SetMapper(mapper);
  double rgba[4];

  // Composite with a(s) = s / 400, u = 1: τ = ∫₀⁴⁰ -ln(1 - t/400) dt = 400 (0.9 ln 0.9) + 40.
  volume->SetProperty(vgtest::WhiteRampProperty(0, 0, 40, 0.1, 1, true));
  Centre(mapper.Get(), ren, volume, 5, rgba);
  const double tau = 400 * 0.9 * std::log(0.9) + 40;
  const double composite = 1 - std::exp(-tau);
  Expect(std::abs(rgba[3] - composite) < 2e-6 && std::abs(rgba[0] - composite) < 2e-6,
    "ramp composite " + std::to_string(rgba[3]) + " = 1 - exp(-τ) " + std::to_string(composite) +
      " (refinements " + std::to_string(mapper->GetLastMaxRefinementsUsed()) + ")");
  Expect(mapper->GetLastUnconvergedPixelCount() == 0, "ramp composite converged");

  // X-ray with a(s) = s / 1600: ∫₀⁴⁰ (t/1600)(t/40) dt = 1/3.
  mapper->SetBlendMode(vtkVolumeMapper::ADDITIVE_BLEND);
  volume->SetProperty(vgtest::WhiteRampProperty(0, 0, 40, 0.025, 1, true));
  Centre(mapper.Get(), ren, volume, 5, rgba);
  Expect(std::abs(rgba[0] - 1.0 / 3.0) < 1e-6, "ramp X-ray " + std::to_string(rgba[0]) + " = 1/3");

  // Nearest: value k on [k - 1/2, k + 1/2] ∩ [0, 40], so Σ_{k=1}^{39} k²/64000 + (1/2)(1/40).
  volume->SetProperty(vgtest::WhiteRampProperty(0, 0, 40, 0.025, 1, false));
  Centre(mapper.Get(), ren, volume, 5, rgba);
  const double nearest = (39.0 * 40.0 * 79.0 / 6.0) / 64000.0 + 0.5 / 40.0;
  Expect(std::abs(rgba[0] - nearest) < 1e-7, // the output is float
    "ramp X-ray, nearest " + std::to_string(rgba[0]) + " = " + std::to_string(nearest));

  // Average intensity: the length-weighted mean of a(s) ŝ, (1/40) · 1/3.
  mapper->SetBlendMode(vtkVolumeMapper::AVERAGE_INTENSITY_BLEND);
  volume->SetProperty(vgtest::WhiteRampProperty(0, 0, 40, 0.025, 1, true));
  Centre(mapper.Get(), ren, volume, 5, rgba);
  Expect(
    std::abs(rgba[0] - 1.0 / 120.0) < 1e-6, "ramp average " + std::to_string(rgba[0]) + " = 1/120");
}

// Marschner–Lobb 41³ seen obliquely: the reference converges, and the ray caster with ever finer
// steps (no early termination) approaches it.
void MarschnerLobb()
{
  auto source = vgtest::MarschnerLobbSource(41);
  vtkNew<vtkRenderer> ren;
  vgtest::ObliqueCamera(ren, false);
  vtkNew<vtkVolume> volume;
  volume->SetProperty(vgtest::MarschnerLobbProperty(true));
  vtkNew<vtkVGReferenceMapper> reference;
  reference->SetInputConnection(source->GetOutputPort());
  volume->SetMapper(reference);
  const int size = 48;
  vtkNew<vtkImageData> ref, tight;
  reference->RenderToImage(ren, volume, size, size, ref);
  Expect(reference->GetLastUnconvergedPixelCount() == 0,
    "ML composite reference: every pixel converged (most refinements " +
      std::to_string(reference->GetLastMaxRefinementsUsed()) + ", " +
      std::to_string(reference->GetLastRenderTimeInSeconds()) + " s)");
  // A 100× tighter tolerance moves no pixel by more than a few times the tolerance.
  reference->SetTolerance(1e-8);
  reference->SetMaxRefinements(12);
  reference->RenderToImage(ren, volume, size, size, tight);
  vtkNew<vtkVGImageMetrics> metrics;
  metrics->SetNumberOfChannels(4);
  metrics->Compare(ref, tight);
  Expect(metrics->GetMaxAbsError() < 5e-6,
    "tolerance 1e-6 vs 1e-8: max change " + std::to_string(metrics->GetMaxAbsError()));

  vtkNew<vtkVGRayCastMapper> caster;
  caster->SetInputConnection(source->GetOutputPort());
  caster->SetEarlyRayTerminationOpacity(1.0);
  volume->SetMapper(caster);
  const double voxel = 2.0 / 40.0;
  double previous = 1;
  for (double fraction : { 1.0, 0.25, 1.0 / 16 })
  {
    caster->SetSampleDistance(fraction * voxel);
    vtkNew<vtkImageData> image;
    caster->RenderToImage(ren, volume, size, size, image);
    metrics->Compare(ref, image);
    const double rmse = metrics->GetRMSE();
    // The midpoint rule is second order: a 4× smaller step cuts the error about 16× (measured
    // 15 and 17 here); sampling each step at its start (first order) cut it only 4×.
    Expect(fraction == 1.0 ? rmse < 1.0 / 255 : rmse < previous / 10,
      "ray caster at " + std::to_string(fraction) + " voxel: RMSE " + std::to_string(rmse * 255) +
        "/255" + (fraction == 1.0 ? "" : " (at least 10× below the 4× larger step)"));
    previous = rmse;
  }
  Expect(previous < 0.01 / 255, "ray caster at 1/16 voxel is within 0.01/255 RMS of the reference");

  // MIP: the exact extremum is never below a sampled one (red rises with the value in this
  // transfer function above 0.5, and the maximum along most rays is above 0.5).
  volume->SetMapper(reference);
  reference->SetBlendMode(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
  caster->SetBlendMode(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
  vtkNew<vtkImageData> mipRef, mip;
  reference->RenderToImage(ren, volume, size, size, mipRef);
  volume->SetMapper(caster);
  caster->SetSampleDistance(0.5 * voxel);
  caster->RenderToImage(ren, volume, size, size, mip);
  metrics->Compare(mipRef, mip);
  Expect(metrics->GetRMSE() < 2.0 / 255,
    "MIP: ray caster at 1/2 voxel within 2/255 RMS of the exact maximum (" +
      std::to_string(metrics->GetRMSE() * 255) + ")");

  // Iso-surface 0.5: the ray caster's refined hits against the exact crossing.
  vtkVolumeProperty* property = volume->GetProperty();
  property->GetIsoSurfaceValues()->SetValue(0, 0.5);
  reference->SetBlendMode(vtkVolumeMapper::ISOSURFACE_BLEND);
  caster->SetBlendMode(vtkVolumeMapper::ISOSURFACE_BLEND);
  vtkNew<vtkImageData> isoRef, iso;
  volume->SetMapper(reference);
  reference->RenderToImage(ren, volume, size, size, isoRef);
  volume->SetMapper(caster);
  caster->RenderToImage(ren, volume, size, size, iso);
  metrics->SetVoxelSize(voxel);
  metrics->CompareHits(isoRef, iso, ren);
  // Grazing rays may touch the surface between two samples and miss it, or hit it later: a
  // technique's error that stays on a few silhouette pixels; where both hit the same surface
  // the refined hits agree far below a voxel.
  Expect(metrics->GetHitMaskMismatch() < 0.01 && metrics->GetFractionOtherSurface() < 0.01 &&
      metrics->GetSameSurfaceDepthRMS() < 1e-3,
    "iso 0.5: mask mismatch " + std::to_string(metrics->GetHitMaskMismatch()) + ", other surface " +
      std::to_string(metrics->GetFractionOtherSurface()) + ", same-surface depth RMS " +
      std::to_string(metrics->GetSameSurfaceDepthRMS()) + " voxels");
}

// Every mapper updates its producer before a frame, so RenderToImage works on a pipeline that
// was never updated (the shared input check does it; it once lived in the splatter only).
void UnupdatedPipeline()
{
  vtkNew<vtkRenderer> ren;
  vgtest::ObliqueCamera(ren, true);
  vtkNew<vtkVolume> volume;
  volume->SetProperty(vgtest::MarschnerLobbProperty(true));
  vtkNew<vtkVGRayCastMapper> caster;
  vtkNew<vtkVGReferenceMapper> reference;
  vtkVolumeMapper* mappers[2] = { caster, reference };
  for (vtkVolumeMapper* mapper : mappers)
  {
    vtkNew<vtkVGMarschnerLobbSource> source; // not updated
    source->SetDimensions(9, 9, 9);
    mapper->SetInputConnection(source->GetOutputPort());
    volume->SetMapper(mapper);
    vtkNew<vtkImageData> out;
    const int ok = mapper == caster.Get() ? caster->RenderToImage(ren, volume, 16, 16, out)
                                          : reference->RenderToImage(ren, volume, 16, 16, out);
    Expect(ok == 1 && vgtest::MaxAbs(out) > 0,
      std::string(mapper->GetClassName()) + " renders a pipeline that was never updated");
  }
}

void BadInput()
{
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkVGReferenceMapper> mapper;
  volume->SetMapper(mapper);
  volume->SetProperty(vgtest::WhiteRampProperty(0, 0, 1, 1, 1, true));
  vtkNew<vgtest::MessageObserver> errors;
  mapper->AddObserver(vtkCommand::ErrorEvent, errors);
  mapper->AddObserver(vtkCommand::WarningEvent, errors);
  vtkNew<vtkImageData> out;
  Expect(mapper->RenderToImage(ren, volume, 8, 8, out) == 0 && errors->ErrorContains("No input"),
    "no input is refused");
  vtkNew<vtkImageData> rgba;
  rgba->SetDimensions(4, 4, 4);
  rgba->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  mapper->SetInputData(rgba);
  Expect(mapper->RenderToImage(ren, volume, 8, 8, out) == 0 && errors->ErrorContains("1-component"),
    "RGBA input is refused");
  vtkNew<vtkImageData> scalar;
  scalar->SetDimensions(4, 4, 4);
  scalar->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  mapper->SetInputData(scalar);
  mapper->CroppingOn();
  Expect(mapper->RenderToImage(ren, volume, 8, 8, out) == 0 && errors->ErrorContains("Cropping"),
    "cropping is refused");
  mapper->CroppingOff();
  // Render() draws in a window (TestVGWindowDisplay checks its pixels); without one it says so.
  mapper->Render(ren, volume);
  Expect(errors->ErrorContains("render window"),
    "Render() with a renderer in no window reports an error instead of drawing");
}
// Issue 23 ("Hostile input") for the reference: a NaN opacity node gave NaN pixels in MIP (the
// ray caster did not), denormal float64 data gave NaN averages, and nothing bounded the
// refinement's samples per ray. Now: the NaN node is refused as by every mapper, denormal data
// renders finite pixels in [0, 1], a pass of a ray takes at most 2^20 samples, and non-finite
// settings are refused.
void HostileInput()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  vtkNew<vtkRenderer> ren;
  vtkCamera* camera = ren->GetActiveCamera();
  camera->SetFocalPoint(7.5, 7.5, 7.5);
  camera->SetPosition(7.5, 7.5, 60);
  camera->SetClippingRange(1, 200);
  vtkNew<vtkVolume> volume;
  vtkNew<vtkVGReferenceMapper> mapper;
  volume->SetMapper(mapper);
  vtkNew<vgtest::MessageObserver> messages;
  mapper->AddObserver(vtkCommand::ErrorEvent, messages);
  mapper->AddObserver(vtkCommand::WarningEvent, messages);
  {
    auto property = vgtest::WhiteRampProperty(0, 0.0, 1, 0.5, 1.0, true);
    property->GetScalarOpacity(0)->AddPoint(0.5, nan);
    volume->SetProperty(property);
    mapper->SetInputData(vgtest::FloatCube(16, 0.5));
    mapper->SetBlendModeToMaximumIntensity();
    vtkNew<vtkImageData> out;
    messages->Reset();
    const int ok = mapper->RenderToImage(ren, volume, 8, 8, out);
    Expect(ok == 0 && messages->ErrorContains("non-finite node") && vgtest::MaxAbs(out) == 0,
      "reference, MIP with a NaN opacity node: refused, blank image");
  }
  for (const int shape : { 0, 1, 2 })
  {
    // One point along an axis: the box is flat, refused as by the ray caster.
    volume->SetProperty(vgtest::WhiteRampProperty(0, 0.0, 1, 0.5, 1.0, true));
    auto flat = vtkSmartPointer<vtkImageData>::New();
    flat->SetDimensions(shape == 0 ? 1 : 16, shape == 1 ? 1 : 16, shape == 2 ? 1 : 16);
    flat->AllocateScalars(VTK_FLOAT, 1);
    vtkFloatArray::SafeDownCast(flat->GetPointData()->GetScalars())->FillValue(1.0f);
    mapper->SetInputData(flat);
    mapper->SetBlendModeToComposite();
    vtkNew<vtkImageData> out;
    messages->Reset();
    const int ok = mapper->RenderToImage(ren, volume, 8, 8, out);
    Expect(ok == 0 && messages->ErrorContains("is flat") && vgtest::MaxAbs(out) == 0,
      "reference, a volume one point thick along axis " + std::to_string(shape) +
        ": refused, blank image");
  }
  for (const int blend :
    { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND,
      vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, vtkVolumeMapper::ADDITIVE_BLEND })
  {
    auto denormal = vgtest::DenormalCube(16);
    double range[2];
    denormal->GetPointData()->GetScalars()->GetRange(range);
    volume->SetProperty(vgtest::WhiteRampProperty(range[0], 0.2, range[1], 0.8, 1.0, true));
    mapper->SetInputData(denormal);
    mapper->SetBlendMode(blend);
    vtkNew<vtkImageData> out;
    messages->Reset();
    const int ok = mapper->RenderToImage(ren, volume, 8, 8, out);
    Expect(ok == 1 && messages->Errors == 0 && vgtest::FiniteUnitPremultiplied(out) &&
        vgtest::MaxAbs(out) > 0.1,
      "reference, denormal float64 volume, blend " + std::to_string(blend) +
        ": finite pixels in [0, 1]");
  }
  {
    // The finest first step and 20 halvings at a tolerance no pass reaches: every pass of a ray
    // stays within 2^20 samples (plus one per cell face), and the pixels are unconverged.
    volume->SetProperty(vgtest::WhiteRampProperty(0, 0.0, 1, 0.5, 1.0, true));
    auto ramp = vgtest::FloatCube(16, 0.0);
    auto* values = vtkFloatArray::SafeDownCast(ramp->GetPointData()->GetScalars());
    for (vtkIdType i = 0; i < values->GetNumberOfValues(); ++i)
    {
      values->SetValue(i, static_cast<float>(i % 16) / 15.0f);
    }
    mapper->SetInputData(ramp);
    mapper->SetBlendModeToComposite();
    mapper->SetInitialStepVoxels(1e-6);
    mapper->SetMaxRefinements(20);
    mapper->SetTolerance(1e-12);
    vtkNew<vtkImageData> out;
    messages->Reset();
    const int ok = mapper->RenderToImage(ren, volume, 4, 4, out);
    const vtkIdType bound = 4 * 4 * ((vtkIdType(1) << 20) + 3 * 16 + 1);
    const vtkIdType samples = mapper->GetLastSampleCount();
    Expect(ok == 1 && messages->Errors == 0 && messages->Warnings == 1 && samples > 0 &&
        samples <= bound && vgtest::FiniteUnitPremultiplied(out),
      "reference refinement bounded: " + std::to_string(samples) + " samples (at most " +
        std::to_string(bound) + "), one warning");
    messages->Reset();
    mapper->SetInitialStepVoxels(nan);
    mapper->SetTolerance(nan);
    Expect(messages->ErrorContains("SetInitialStepVoxels") &&
        messages->ErrorContains("SetTolerance") && mapper->GetInitialStepVoxels() == 1e-6 &&
        mapper->GetTolerance() == 1e-12,
      "reference: non-finite InitialStepVoxels and Tolerance refused, the values kept");
  }
}
} // namespace

int main()
{
  ConstantBox();
  Ramp();
  MarschnerLobb();
  UnupdatedPipeline();
  BadInput();
  HostileInput();
  return Expect.Finish();
}
