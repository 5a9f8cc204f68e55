// Guards the discretised volume-rendering integral against closed-form answers. A box of
// constant density with opacity a per unit distance u seen along a chord of length L must
// composite to 1 - (1 - a)^(L/u) with the exact model, whatever the sample distance (the exact
// model composes: n steps of Δs equal one of nΔs, and the last, fractional step carries its
// own length); the Taylor model must give the product of its per-step opacities
// 1 - (1 - μΔs)^n (1 - μr) with r the remainder. The chord is set up through the image's
// spacing, origin and direction matrix and the vtkVolume's transform, so a mistake in any of
// them changes L and fails the test.
#include "vgTestChecks.h"
#include "vgTestScenes.h"
#include "vtkVGRayCastMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedShortArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include <algorithm>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
vgtest::Checks Expect;

/// Grey = value and opacity 1 over [0, 1], trilinear: a maximum / minimum intensity pixel's grey
/// is the extreme value itself.
vtkSmartPointer<vtkVolumeProperty> GreyValueProperty()
{
  vtkNew<vtkColorTransferFunction> grey;
  grey->AddRGBPoint(0, 0, 0, 0);
  grey->AddRGBPoint(1, 1, 1, 1);
  vtkNew<vtkPiecewiseFunction> one;
  one->AddPoint(0, 1);
  one->AddPoint(1, 1);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(grey);
  property->SetScalarOpacity(one);
  property->SetInterpolationTypeToLinear();
  return property;
}

struct Box
{
  int Dims[3] = { 11, 11, 11 };
  double Spacing[3] = { 1, 1, 1 };
  double Origin[3] = { 0, 0, 0 };
  bool RotateXToZ = false; // direction matrix taking index x to world z
  double VolumeScaleZ = 1;
};

// Renders the box along world -z (orthographic or perspective, an odd image so the centre
// pixel's ray runs through the box's centre line) and returns the centre pixel's R and A.
void RenderCentre(const Box& box, double a, double u, double ds, bool exact, bool parallel,
  double& red, double& alpha, int blendMode = vtkVolumeMapper::COMPOSITE_BLEND,
  double* depth = nullptr, int pixels = 31)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(box.Dims);
  image->SetSpacing(box.Spacing);
  image->SetOrigin(box.Origin);
  if (box.RotateXToZ)
  {
    // Columns are the world images of the index axes: i → +z, j → +y, k → -x.
    const double m[9] = { 0, 0, -1, 0, 1, 0, 1, 0, 0 };
    image->SetDirectionMatrix(m);
  }
  image->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
  vtkUnsignedShortArray::SafeDownCast(image->GetPointData()->GetScalars())->FillValue(700);

  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 1, 1, 1);
  color->AddRGBPoint(1000, 1, 1, 1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(700, a);
  opacity->AddPoint(1000, 1.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(u);
  property->SetInterpolationTypeToLinear();

  vtkNew<vtkVGRayCastMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetSampleDistance(ds);
  mapper->SetBlendMode(blendMode);
  mapper->SetEarlyRayTerminationOpacity(1.0);
  if (!exact)
  {
    mapper->SetOpacityModelToTaylor();
  }
  auto volume = vgtest::MakeVolume(mapper, property);
  volume->SetScale(1, 1, box.VolumeScaleZ);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  double bounds[6];
  volume->GetBounds(bounds);
  vgtest::LookDownZ(renderer, bounds, 50, parallel, 1, 500);
  vtkNew<vtkImageData> out;
  mapper->RenderToImage(renderer, volume, pixels, pixels, out);
  const float* rgba = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars())->GetPointer(0);
  const std::size_t centre = 4 * static_cast<std::size_t>((pixels / 2) * pixels + pixels / 2);
  red = rgba[centre];
  alpha = rgba[centre + 3];
  if (depth)
  {
    *depth =
      vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("Depth"))->GetValue(centre / 4);
  }
}

double ExactComposite(double a, double u, double chord)
{
  return 1.0 - std::pow(1.0 - a, chord / u);
}

double TaylorComposite(double a, double u, double chord, double ds)
{
  const double mu = -std::log1p(-a) / u;
  const double n = std::floor(chord / ds);
  const double remainder = chord - n * ds;
  return 1.0 - std::pow(1.0 - std::min(1.0, mu * ds), n) * (1.0 - std::min(1.0, mu * remainder));
}
}

// Float images: 1e-6 absolute covers float rounding of a few hundred composited steps.
const double tolerance = 2e-6;
// The box's opacity a per unit distance u.
const double a = 0.1, u = 1.0;

namespace
{
void CompositeAlongTheChord()
{
  for (bool parallel : { true, false })
  {
    const std::string cam = parallel ? "ortho" : "persp";
    for (double ds : { 0.3, 0.7, 1.9, 0.05 })
    {
      Box box; // chord along z: 10 voxels of spacing 1
      double r, al;
      RenderCentre(box, a, u, ds, true, parallel, r, al);
      const double expected = ExactComposite(a, u, 10.0);
      Expect(std::abs(al - expected) < tolerance && std::abs(r - expected) < tolerance,
        cam + " exact, ds " + std::to_string(ds) + ": alpha " + std::to_string(al) +
          " == 1-(1-a)^(L/u) = " + std::to_string(expected));
      RenderCentre(box, a, u, ds, false, parallel, r, al);
      const double taylor = TaylorComposite(a, u, 10.0, ds);
      Expect(std::abs(al - taylor) < tolerance,
        cam + " Taylor, ds " + std::to_string(ds) + ": alpha " + std::to_string(al) +
          " == product of μΔs steps = " + std::to_string(taylor));
    }
  }
}

void AnisotropicSpacingFarOrigin()
{
  // Anisotropic spacing and a far-away origin: chord = 10 × 0.25 = 2.5.
  const Box box{ { 11, 11, 11 }, { 0.5, 2.0, 0.25 }, { 1e4, -3e3, 5e3 } };
  double r, al;
  RenderCentre(box, 0.3, 0.2, 0.07, true, true, r, al);
  const double expected = ExactComposite(0.3, 0.2, 2.5);
  Expect(std::abs(al - expected) < tolerance,
    "anisotropic spacing, far origin: alpha " + std::to_string(al) +
      " == " + std::to_string(expected));
}

void DirectionMatrix()
{
  // Direction matrix: index x (21 points, spacing 0.5 → 10) runs along world z.
  const Box box{ { 21, 7, 5 }, { 0.5, 1, 1 }, { 0, 0, 0 }, true };
  double r, al;
  RenderCentre(box, a, u, 0.3, true, true, r, al);
  const double expected = ExactComposite(a, u, 10.0);
  Expect(std::abs(al - expected) < tolerance,
    "direction matrix: alpha " + std::to_string(al) + " == " + std::to_string(expected));
}

void VolumeTransform()
{
  // vtkVolume transform: scaling z by 2 doubles the chord to 20.
  Box box;
  box.VolumeScaleZ = 2;
  double r, al;
  RenderCentre(box, a, u, 0.3, true, true, r, al);
  const double expected = ExactComposite(a, u, 20.0);
  Expect(std::abs(al - expected) < tolerance,
    "volume transform: alpha " + std::to_string(al) + " == " + std::to_string(expected));
}

/// Sample distance → 0: 10⁵ and 10⁶ steps along the chord. The pixel is accumulated in double,
/// so transmittance stays exact to the float output (a float accumulator drifted by 4e-4 at
/// 10⁶ steps); X-ray sums are compensated (below).
void TinySampleDistances()
{
  for (double ds : { 1e-4, 1e-5 })
  {
    Box box;
    double r, al;
    RenderCentre(box, a, u, ds, true, true, r, al, vtkVolumeMapper::COMPOSITE_BLEND, nullptr, 3);
    const double expected = ExactComposite(a, u, 10.0);
    Expect(std::abs(al - expected) < 2e-7,
      "composite with " + std::to_string(static_cast<long>(10.0 / ds)) + " steps: error " +
        std::to_string(al - expected));
    RenderCentre(
      box, 0.01, 1.0, ds, true, true, r, al, vtkVolumeMapper::ADDITIVE_BLEND, nullptr, 3);
    Expect(std::abs(r - 0.1) < 2e-7,
      "additive with " + std::to_string(static_cast<long>(10.0 / ds)) + " steps: error " +
        std::to_string(r - 0.1));
  }
}

/// X-ray (ADDITIVE, VTK's meaning): Σ a/u · ℓ · ŝ; a constant volume normalises to ŝ = 1, so
/// the centre ray sums to a · L / u exactly, whatever the step (the last one fractional).
void XRay()
{
  for (double ds : { 0.3, 0.7, 1e-3 })
  {
    Box box;
    double r, al;
    RenderCentre(box, 0.01, 1.0, ds, true, true, r, al, vtkVolumeMapper::ADDITIVE_BLEND);
    const double expected = 0.01 * 10.0 / 1.0;
    // 10⁴ steps at ds = 1e-3: the compensated sum keeps the float result exact to rounding.
    Expect(std::abs(r - expected) < 1e-6 && al == 1.0f,
      "additive, ds " + std::to_string(ds) + ": " + std::to_string(r) +
        " == a L / u = " + std::to_string(expected));
  }
}

void AverageIntensity()
{
  // Average intensity of a constant volume: the mean of a · ŝ = a.
  Box box;
  double r, al;
  RenderCentre(box, 0.3, 1.0, 0.3, true, true, r, al, vtkVolumeMapper::AVERAGE_INTENSITY_BLEND);
  Expect(std::abs(r - 0.3) < 1e-6 && al == 1.0f,
    "average intensity of a constant volume: " + std::to_string(r) + " == a = 0.3");
  // MIP of a constant volume: the value's colour with the TF's own opacity.
  RenderCentre(box, 0.3, 1.0, 0.3, true, true, r, al, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
  Expect(std::abs(al - 0.3) < 1e-6 && std::abs(r - 0.3) < 1e-6,
    "MIP of a constant volume: alpha " + std::to_string(al) + " == a = 0.3");
}

void PreAgainstPostClassification()
{
  // Pre- vs post-classification on a field of 0 and 1 layers, where only the value 0.5 (which
  // no voxel holds) is visible: post-classification shows it between the layers, pre-
  // classification (classify the voxels, then interpolate) must show nothing at all.
  vtkNew<vtkImageData> layers;
  layers->SetDimensions(9, 9, 9);
  layers->AllocateScalars(VTK_FLOAT, 1);
  auto* v = vtkFloatArray::SafeDownCast(layers->GetPointData()->GetScalars());
  for (vtkIdType p = 0; p < 729; ++p)
  {
    v->SetValue(p, static_cast<float>((p / 81) % 2)); // alternating z layers
  }
  vtkNew<vtkColorTransferFunction> green;
  green->AddRGBPoint(0, 0, 1, 0);
  green->AddRGBPoint(1, 0, 1, 0);
  vtkNew<vtkPiecewiseFunction> spike;
  spike->AddPoint(0.0, 0.0);
  spike->AddPoint(0.4, 0.0);
  spike->AddPoint(0.5, 0.9);
  spike->AddPoint(0.6, 0.0);
  spike->AddPoint(1.0, 0.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(green);
  property->SetScalarOpacity(spike);
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkVGRayCastMapper> mapper;
  mapper->SetInputData(layers);
  mapper->SetSampleDistance(0.1);
  auto volume = vgtest::MakeVolume(mapper, property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vgtest::LookDownZ(renderer, layers->GetBounds(), 32, false, 1, 100);
  vtkNew<vtkImageData> post, pre;
  mapper->RenderToImage(renderer, volume, 21, 21, post);
  mapper->ClassifyBeforeInterpolationOn();
  mapper->RenderToImage(renderer, volume, 21, 21, pre);
  const float* centre =
    vtkFloatArray::SafeDownCast(post->GetPointData()->GetScalars())->GetPointer(0) + 4 * 220;
  double preMax = 0;
  auto* prePixels = vtkFloatArray::SafeDownCast(pre->GetPointData()->GetScalars());
  for (vtkIdType t = 0; t < prePixels->GetNumberOfValues(); ++t)
  {
    preMax = std::max(preMax, static_cast<double>(prePixels->GetValue(t)));
  }
  Expect(centre[1] > 0.5 && centre[3] > 0.5,
    "post-classification shows the interpolated value 0.5 (green " + std::to_string(centre[1]) +
      ")");
  Expect(preMax == 0.0, "pre-classification shows nothing (max " + std::to_string(preMax) + ")");
}

void ThinVolume()
{
  // A 2-voxel-thick volume seen across its thin axis: the chord is one voxel, alpha = a.
  Box slab;
  slab.Dims[2] = 2;
  double r, al;
  RenderCentre(slab, a, u, 0.3, true, true, r, al);
  Expect(std::abs(al - ExactComposite(a, u, 1.0)) < tolerance,
    "2-voxel-thick volume: alpha " + std::to_string(al) + " == a");
}

void MaximumIntensity()
{
  // MIP never exceeds the true maximum: random voxels, grey = value, opacity 1; every pixel's
  // grey is an interpolated value, so at most the largest voxel.
  vtkNew<vtkImageData> noise;
  noise->SetDimensions(17, 17, 17);
  noise->AllocateScalars(VTK_FLOAT, 1);
  auto* v = vtkFloatArray::SafeDownCast(noise->GetPointData()->GetScalars());
  unsigned state = 12345u;
  float largest = 0;
  for (vtkIdType p = 0; p < v->GetNumberOfValues(); ++p)
  {
    state = state * 1664525u + 1013904223u;
    const float value = static_cast<float>((state >> 8) & 0xffff) / 65535.0f;
    v->SetValue(p, value);
    largest = std::max(largest, value);
  }
  auto property = GreyValueProperty();
  vtkNew<vtkVGRayCastMapper> mapper;
  mapper->SetInputData(noise);
  mapper->SetBlendModeToMaximumIntensity();
  Expect(mapper->GetExactExtremum(), "the exact search is the default");
  mapper->ExactExtremumOff(); // first the sampled search
  mapper->SetSampleDistance(0.37);
  auto volume = vgtest::MakeVolume(mapper, property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->ResetCamera();
  vtkNew<vtkImageData> out;
  mapper->RenderToImage(renderer, volume, 64, 64, out);
  auto* pixels = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
  double brightest = 0;
  for (vtkIdType t = 0; t < pixels->GetNumberOfTuples(); ++t)
  {
    brightest = std::max(brightest, static_cast<double>(pixels->GetTypedComponent(t, 0)));
  }
  // The table is exact at its entries and linear between: 1e-4 is its measured-error bound.
  Expect(brightest <= largest + 1e-4 && brightest > 0.8 * largest,
    "MIP brightest pixel " + std::to_string(brightest) + " <= largest voxel " +
      std::to_string(largest));

  // The exact search (ExactExtremumOn): the extreme of the reconstruction, so never darker
  // than the sampled search at any pixel, still never beyond the largest voxel, and the same
  // image whatever the sample distance. Guards against the mapper not passing the setting on
  // and against a search that depends on the sample lattice.
  mapper->ExactExtremumOn();
  vtkNew<vtkImageData> exact;
  mapper->RenderToImage(renderer, volume, 64, 64, exact);
  mapper->SetSampleDistance(3.0);
  vtkNew<vtkImageData> exactCoarse;
  mapper->RenderToImage(renderer, volume, 64, 64, exactCoarse);
  auto* e = vtkFloatArray::SafeDownCast(exact->GetPointData()->GetScalars());
  auto* ec = vtkFloatArray::SafeDownCast(exactCoarse->GetPointData()->GetScalars());
  double exactBrightest = 0, darkest = 0;
  bool sameImage = true;
  int brighter = 0;
  for (vtkIdType t = 0; t < e->GetNumberOfTuples(); ++t)
  {
    const double ev = e->GetTypedComponent(t, 0), sv = pixels->GetTypedComponent(t, 0);
    exactBrightest = std::max(exactBrightest, ev);
    darkest = std::min(darkest, ev - sv);
    brighter += ev > sv + 1e-3 ? 1 : 0;
    for (int c = 0; c < 4; ++c)
    {
      sameImage = sameImage && e->GetTypedComponent(t, c) == ec->GetTypedComponent(t, c);
    }
  }
  // 1e-4: the table's error between entries (as above).
  Expect(darkest >= -1e-4 && brighter > 0,
    "exact MIP never darker than the sampled one (worst " + std::to_string(darkest) + "), " +
      std::to_string(brighter) + " pixels brighter");
  Expect(exactBrightest <= largest + 1e-4,
    "exact MIP brightest " + std::to_string(exactBrightest) + " <= largest voxel");
  Expect(sameImage, "exact MIP: the same image at sample distance 0.37 and 3");

  // Each ray of the exact search is seeded by its neighbours' extremes, reset per tile: the
  // colour and the depth of the extreme must not depend on the threads. On a plateau (a box
  // of voxels 1 in the noise) every ray through it has its maximum along a whole segment, a
  // tie, so a seed that took part in the choice would move the depth. Guards against seeds
  // that flow across tiles (then across threads) and win ties. 100 × 90 pixels: tiles of 16
  // that do not divide the image.
  vtkNew<vtkImageData> plateau;
  plateau->DeepCopy(noise);
  auto* pv = vtkFloatArray::SafeDownCast(plateau->GetPointData()->GetScalars());
  for (int k = 4; k <= 12; ++k)
  {
    for (int j = 4; j <= 12; ++j)
    {
      for (int i = 4; i <= 12; ++i)
      {
        pv->SetValue(i + 17 * (j + 17 * k), 1.0f);
      }
    }
  }
  mapper->SetInputData(plateau);
  // Colour and depth, bit for bit.
  auto sameBits = [](vtkImageData* one, vtkImageData* two)
  {
    bool same = true;
    for (const char* name : { static_cast<const char*>(nullptr), "Depth" })
    {
      vtkDataArray* a1 =
        name ? one->GetPointData()->GetArray(name) : one->GetPointData()->GetScalars();
      vtkDataArray* a2 =
        name ? two->GetPointData()->GetArray(name) : two->GetPointData()->GetScalars();
      same = same && a1 && a2 && a1->GetNumberOfValues() == a2->GetNumberOfValues();
      for (vtkIdType v = 0; same && v < a1->GetNumberOfValues(); ++v)
      {
        same = a1->GetVariantValue(v) == a2->GetVariantValue(v);
      }
    }
    return same;
  };
  vtkNew<vtkImageData> oneThread, twoThreads;
  mapper->SetNumberOfThreads(1);
  mapper->RenderToImage(renderer, volume, 100, 90, oneThread);
  mapper->SetNumberOfThreads(2);
  mapper->RenderToImage(renderer, volume, 100, 90, twoThreads);
  Expect(sameBits(oneThread, twoThreads),
    "exact MIP: 1 and 2 threads give bit-identical colour and depth");

  // The sampled search with blocks is seeded the same way (the value of the ray's sample
  // nearest to a neighbour's extreme is its bar): the same plateau with 1 and 2 threads, and
  // against the unseeded search without blocks (SpaceLeapingOff), bit for bit.
  mapper->ExactExtremumOff();
  mapper->SetSampleDistance(0.37);
  // 1 thread, 2 threads, 2 threads without blocks (so without seeds): the same bits.
  auto threadsAndPlain = [&](const std::string& search)
  {
    vtkNew<vtkImageData> one, two, plain;
    mapper->SetNumberOfThreads(1);
    mapper->RenderToImage(renderer, volume, 100, 90, one);
    mapper->SetNumberOfThreads(2);
    mapper->RenderToImage(renderer, volume, 100, 90, two);
    mapper->SpaceLeapingOff();
    mapper->RenderToImage(renderer, volume, 100, 90, plain);
    mapper->SpaceLeapingOn();
    Expect(sameBits(one, two), search + ": 1 and 2 threads give bit-identical colour and depth");
    Expect(sameBits(two, plain),
      search + ": seeds and blocks give the plain search's colour and depth bit for bit");
  };
  threadsAndPlain("sampled MIP");

  // Refinement about the extreme sample (SetExtremumRefinement) refines the search's own
  // result, so the same holds with it on; and on the plateau, where the maximum is a tie
  // along a segment, a refinement that took a tie would move the depth with the lattice.
  mapper->SetExtremumRefinement(3);
  threadsAndPlain("refined MIP");
  mapper->SetExtremumRefinement(0);
}

void Refinement()
{
  // Refinement about the extreme sample on a smooth peak: a Gaussian blob (sigma 3 voxels)
  // centred between voxels, seen at 3 voxels per step. Every level may only raise a pixel (it
  // moves to a more extreme value), never beyond the exact extreme of the reconstruction
  // (ExactExtremumOn), and must cut the mean shortfall below the exact image: measured 0.0120
  // at 0 levels, then 0.0038, 0.0014, 0.00068, 0.00033 (3.1x, 2.8x, 2.0x, 2.1x per level:
  // quadratic near a smooth top while the step spans cells, linear once it is below a cell,
  // where the trilinear field is only piecewise smooth), asserted at 1.6x per level. Guards
  // against a refinement that does nothing, that first steps a whole Δs (onto the lattice's
  // own neighbours) or that takes a less extreme value. MinIP of 1 - blob mirrors it (the same
  // shortfalls, measured).
  vtkNew<vtkImageData> blob;
  blob->SetDimensions(32, 32, 32);
  blob->AllocateScalars(VTK_FLOAT, 1);
  auto* bv = vtkFloatArray::SafeDownCast(blob->GetPointData()->GetScalars());
  for (int k = 0; k < 32; ++k)
  {
    for (int j = 0; j < 32; ++j)
    {
      for (int i = 0; i < 32; ++i)
      {
        const double r2 =
          (i - 15.5) * (i - 15.5) + (j - 15.3) * (j - 15.3) + (k - 15.6) * (k - 15.6);
        bv->SetValue(i + 32 * (j + 32 * k), static_cast<float>(std::exp(-r2 / 18.0)));
      }
    }
  }
  auto property = GreyValueProperty();
  vtkNew<vtkVGRayCastMapper> mapper;
  mapper->SetInputData(blob);
  mapper->SetBlendModeToMaximumIntensity();
  mapper->SetSampleDistance(3.0);
  auto volume = vgtest::MakeVolume(mapper, property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(23);
  renderer->GetActiveCamera()->Elevation(17);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(2.0);
  auto render = [&](int levels, bool exact)
  {
    mapper->SetExtremumRefinement(levels);
    mapper->SetExactExtremum(exact);
    auto image = vtkSmartPointer<vtkImageData>::New();
    mapper->RenderToImage(renderer, volume, 48, 48, image);
    return image;
  };
  // The same for the minimum: MinIP of 1 - blob, where each level may only darken a pixel.
  vtkNew<vtkImageData> dip;
  dip->DeepCopy(blob);
  auto* dv = vtkFloatArray::SafeDownCast(dip->GetPointData()->GetScalars());
  for (vtkIdType p = 0; p < dv->GetNumberOfValues(); ++p)
  {
    dv->SetValue(p, 1.0f - dv->GetValue(p));
  }
  for (const bool minimum : { false, true })
  {
    const std::string mode = minimum ? "MinIP" : "MIP";
    mapper->SetInputData(minimum ? static_cast<vtkImageData*>(dip) : blob);
    mapper->SetBlendMode(minimum ? vtkVolumeMapper::MINIMUM_INTENSITY_BLEND
                                 : vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
    // +1: more extreme is brighter (MIP); -1: darker (MinIP).
    const double sign = minimum ? -1.0 : 1.0;
    auto exactImage = render(0, true);
    auto* exact = vtkFloatArray::SafeDownCast(exactImage->GetPointData()->GetScalars());
    vtkSmartPointer<vtkImageData> previous;
    double previousMean = 0;
    for (int levels = 0; levels <= 4; ++levels)
    {
      const std::string tag = mode + " refinement " + std::to_string(levels);
      auto image = render(levels, false);
      auto* grey8 = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
      auto* before =
        previous ? vtkFloatArray::SafeDownCast(previous->GetPointData()->GetScalars()) : nullptr;
      double shortfall = 0, worstOver = 0, worstDrop = 0;
      int lit = 0;
      for (vtkIdType t = 0; t < exact->GetNumberOfTuples(); ++t)
      {
        const double e = exact->GetTypedComponent(t, 0), g = grey8->GetTypedComponent(t, 0);
        if (minimum ? e < 0.95 : e > 0.05)
        {
          shortfall += sign * (e - g);
          ++lit;
        }
        worstOver = std::max(worstOver, sign * (g - e));
        if (before)
        {
          worstDrop =
            std::max(worstDrop, sign * (static_cast<double>(before->GetTypedComponent(t, 0)) - g));
        }
      }
      const double mean = lit ? shortfall / lit : 0;
      std::cout << tag << ": mean shortfall " << mean << " over " << lit << " pixels, worst excess "
                << worstOver << "\n";
      // 1e-4: the colour table's error between entries (as above).
      Expect(lit > 400 && worstOver <= 1e-4, tag + ": never beyond the exact extreme");
      if (before)
      {
        Expect(worstDrop <= 0, tag + ": no pixel less extreme than with one level fewer");
        Expect(mean * 1.6 < previousMean,
          tag + ": mean shortfall " + std::to_string(mean) + " at least 1.6x below " +
            std::to_string(previousMean));
      }
      previous = image;
      previousMean = mean;
    }
  }
}

} // namespace

int main()
{
  CompositeAlongTheChord();
  AnisotropicSpacingFarOrigin();
  DirectionMatrix();
  VolumeTransform();
  TinySampleDistances();
  XRay();
  AverageIntensity();
  PreAgainstPostClassification();
  ThinVolume();
  MaximumIntensity();
  Refinement();
  return Expect.Finish();
}
