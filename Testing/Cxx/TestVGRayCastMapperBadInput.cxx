// Guards against crashes, hangs and silently wrong pixels on bad input to vtkVGRayCastMapper:
// every case must either report a clear vtkErrorMacro and leave a blank (all-zero) image of
// the requested size, or follow its documented behaviour (checked here). Runs under ASan and
// UBSan in CI, so out-of-range table lookups or voxel reads fail it too.
#include "vgTestChecks.h"
#include "vtkVGRayCastMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "vgTestScenes.h"
#include "vgTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace
{
vgtest::Checks Expect;

struct Scene
{
  vtkNew<vtkVGRayCastMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vgtest::MessageObserver> Observer;
  Scene()
  {
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(vgtest::WhiteRampProperty(0, 0.0, 1, 0.5, 1.0, false));
    this->Renderer->AddVolume(this->Volume);
    this->Mapper->AddObserver(vtkCommand::ErrorEvent, this->Observer);
    this->Mapper->SetSampleDistance(0.25);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetFocalPoint(2, 2, 2);
    camera->SetPosition(2, 2, 20);
    camera->SetClippingRange(1, 100);
  }
  // Renders 16 x 12; returns the RenderToImage result and stores the image.
  int Render(vtkImageData* out)
  {
    this->Observer->Reset();
    return this->Mapper->RenderToImage(this->Renderer, this->Volume, 16, 12, out);
  }
};

// The refusal contract: return 0, an error mentioning `part`, a blank 16 x 12 image.
void ExpectRefused(Scene& scene, const std::string& part, const std::string& what)
{
  vtkNew<vtkImageData> out;
  const int result = scene.Render(out);
  int dims[3];
  out->GetDimensions(dims);
  const bool ok = result == 0 && scene.Observer->Errors > 0 &&
    scene.Observer->ErrorContains(part) && dims[0] == 16 && dims[1] == 12 &&
    vgtest::MaxAbs(out) == 0.0;
  Expect(ok, what + " -> error \"" + part + "\", blank image");
  if (!ok)
  {
    std::cout << "  result " << result << ", errors: " << scene.Observer->AllErrors << "\n";
  }
}
}

/// Non-finite settings: refused with an error naming them, the value kept, the frame renders.
void NonFiniteSettings()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double bad : { nan, inf, -inf })
  {
    Scene scene;
    scene.Mapper->SetInputData(vgtest::FloatCube(5, 0.5));
    scene.Observer->Reset();
    scene.Mapper->SetSampleDistance(bad);
    const bool sdRefused = scene.Observer->ErrorContains("SetSampleDistance") &&
      scene.Mapper->GetSampleDistance() == 0.25;
    scene.Observer->Reset();
    const double ert = scene.Mapper->GetEarlyRayTerminationOpacity();
    scene.Mapper->SetEarlyRayTerminationOpacity(bad);
    const bool ertRefused = scene.Observer->ErrorContains("SetEarlyRayTerminationOpacity") &&
      scene.Mapper->GetEarlyRayTerminationOpacity() == ert;
    vtkNew<vtkImageData> out;
    const int result = scene.Render(out);
    Expect(sdRefused && ertRefused && result == 1 && vgtest::MaxAbs(out) > 0.1,
      "SetSampleDistance / SetEarlyRayTerminationOpacity(" + std::to_string(bad) +
        "): refused with an error, the value kept, the image renders");
  }
}

/// A sample distance far below a voxel: raised so that no ray takes more than 2^16 samples
/// (with a warning), in every mode, sampled and exact extremum, iso-surface included.
void TinySampleDistance()
{
  struct Case
  {
    int Blend;
    bool Exact;
    bool Linear;
    const char* Name;
  };
  const Case cases[] = { { vtkVolumeMapper::COMPOSITE_BLEND, false, true, "composite" },
    { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, false, false, "MIP sampled, nearest" },
    { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, false, true, "MIP sampled, trilinear" },
    { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, true, true, "MIP exact" },
    { vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, true, true, "MinIP exact" },
    { vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, false, true, "average" },
    { vtkVolumeMapper::ADDITIVE_BLEND, false, true, "additive" },
    { vtkVolumeMapper::ISOSURFACE_BLEND, false, true, "iso-surface" } };
  for (const Case& c : cases)
  {
    Scene scene;
    vtkNew<vgtest::MessageObserver> warnings;
    scene.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
    auto ramp = vgtest::FloatCube(5, 0.0);
    auto* values = vtkFloatArray::SafeDownCast(ramp->GetPointData()->GetScalars());
    for (vtkIdType i = 0; i < values->GetNumberOfValues(); ++i)
    {
      values->SetValue(i, static_cast<float>(i % 5) / 4.0f);
    }
    scene.Mapper->SetInputData(ramp);
    scene.Volume->SetProperty(vgtest::WhiteRampProperty(0, 0.0, 1, 0.5, 1.0, c.Linear));
    scene.Volume->GetProperty()->GetIsoSurfaceValues()->SetValue(0, 0.5);
    scene.Mapper->SetBlendMode(c.Blend);
    scene.Mapper->SetExactExtremum(c.Exact);
    scene.Mapper->SetExtremumRefinement(c.Exact ? 0 : 2);
    scene.Mapper->SetSampleDistance(1e-7);
    vtkNew<vtkImageData> out;
    const int result = scene.Render(out);
    // 16 x 12 rays, each at most 2^16 + 1 lattice samples plus 4 refinement samples.
    const vtkIdType bound = 16 * 12 * ((vtkIdType(1) << 16) + 5);
    const vtkIdType samples = scene.Mapper->GetLastSampleCount();
    Expect(result == 1 && scene.Observer->Errors == 0 && warnings->Warnings == 1 && samples > 0 &&
        samples <= bound && vgtest::FiniteUnitPremultiplied(out),
      std::string("SetSampleDistance(1e-7), ") + c.Name + ": " + std::to_string(samples) +
        " samples (at most " + std::to_string(bound) + "), one warning, finite pixels");
    // A second frame: the same bound, no second warning.
    scene.Render(out);
    Expect(warnings->Warnings == 1, std::string(c.Name) + ": the raised step is warned once");
  }
}

/// Shading coefficients: negative ones are clamped to 0 (colour never negative), non-finite
/// ones refused.
void ShadingCoefficients()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  {
    Scene scene;
    scene.Mapper->SetInputData(vgtest::FloatCube(5, 0.5));
    auto* values = vtkFloatArray::SafeDownCast(
      vtkImageData::SafeDownCast(scene.Mapper->GetInput())->GetPointData()->GetScalars());
    for (vtkIdType i = 0; i < values->GetNumberOfValues(); ++i)
    {
      values->SetValue(i, static_cast<float>(i % 25) / 24.0f); // a gradient to shade
    }
    vtkVolumeProperty* property = scene.Volume->GetProperty();
    property->ShadeOn();
    property->SetInterpolationTypeToLinear();
    property->SetAmbient(-1);
    property->SetDiffuse(-0.5);
    property->SetSpecular(-2);
    vtkNew<vtkImageData> out;
    int result = scene.Render(out);
    Expect(result == 1 && scene.Observer->Errors == 0 && vgtest::FiniteUnitPremultiplied(out),
      "negative ambient, diffuse and specular: colour in [0, alpha]");
    property->SetAmbient(0.1);
    property->SetDiffuse(0.7);
    property->SetSpecular(0.2);
    for (const double bad : { nan, inf })
    {
      property->SetSpecularPower(bad);
      ExpectRefused(scene, "SpecularPower", "specular power " + std::to_string(bad));
    }
    property->SetSpecularPower(10);
    property->SetAmbient(nan);
    ExpectRefused(scene, "Ambient", "ambient NaN");
  }
}

/// A NaN node in a transfer function: refused (vtkVGTransferTable decides for every mapper).
void NaNTransferNode()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const bool colour : { false, true })
  {
    Scene scene;
    scene.Mapper->SetInputData(vgtest::FloatCube(5, 0.5));
    auto property = vgtest::WhiteRampProperty(0, 0.0, 1, 0.5, 1.0, true);
    if (colour)
    {
      property->GetRGBTransferFunction(0)->AddRGBPoint(0.5, nan, 1, 1);
    }
    else
    {
      property->GetScalarOpacity(0)->AddPoint(0.5, nan);
    }
    scene.Volume->SetProperty(property);
    scene.Mapper->SetBlendModeToMaximumIntensity();
    ExpectRefused(scene, "non-finite node", colour ? "NaN colour node" : "NaN opacity node");
  }
}

/// A float64 volume whose values are all denormal (~1e-311: the range's reciprocal
/// overflows): every mode gives finite pixels in [0, 1].
void DenormalVolume()
{
  for (const int blend :
    { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND,
      vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, vtkVolumeMapper::ADDITIVE_BLEND })
  {
    Scene scene;
    auto denormal = vgtest::DenormalCube(16);
    double range[2];
    denormal->GetPointData()->GetScalars()->GetRange(range);
    scene.Mapper->SetInputData(denormal);
    scene.Volume->SetProperty(vgtest::WhiteRampProperty(range[0], 0.2, range[1], 0.8, 1.0, true));
    scene.Mapper->SetBlendMode(blend);
    scene.Renderer->GetActiveCamera()->SetFocalPoint(7.5, 7.5, 7.5);
    scene.Renderer->GetActiveCamera()->SetPosition(7.5, 7.5, 60);
    vtkNew<vtkImageData> out;
    const int result = scene.Render(out);
    Expect(result == 1 && scene.Observer->Errors == 0 && vgtest::FiniteUnitPremultiplied(out) &&
        vgtest::MaxAbs(out) > 0.1,
      "denormal float64 volume, blend " + std::to_string(blend) + ": finite pixels in [0, 1]");
  }
}

// Issue 23 ("Hostile input"): settings that used to hang a frame, slip NaN through the clamp,
// give NaN pixels or negative colour. Each case must now be refused with an error naming the
// setting, or be rendered within the documented bounds (docs/input-policy.md).
void HostileSettings()
{
  NonFiniteSettings();
  TinySampleDistance();
  ShadingCoefficients();
  NaNTransferNode();
  DenormalVolume();
}

namespace
{
void RefusedInput()
{
  {
    Scene scene;
    ExpectRefused(scene, "No input", "no input");
  }
  {
    Scene scene;
    vtkNew<vtkImageData> empty;
    scene.Mapper->SetInputData(empty);
    ExpectRefused(scene, "empty", "empty image (no points)");
  }
  {
    Scene scene;
    vtkNew<vtkImageData> noScalars;
    noScalars->SetDimensions(4, 4, 4);
    scene.Mapper->SetInputData(noScalars);
    ExpectRefused(scene, "no scalars", "image without scalars (0 components)");
  }
  {
    Scene scene;
    vtkNew<vtkImageData> rgb;
    rgb->SetDimensions(4, 4, 4);
    rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    scene.Mapper->SetInputData(rgb);
    ExpectRefused(scene, "3 components", "3-component scalars");
  }
  {
    Scene scene;
    scene.Mapper->SetInputData(vgtest::FloatCube(5, 0.5));
    scene.Volume->SetProperty(vtkSmartPointer<vtkVolumeProperty>::New());
    ExpectRefused(scene, "transfer function", "vtkVolumeProperty without transfer functions");
  }
  {
    Scene scene;
    scene.Mapper->SetInputData(vgtest::FloatCube(5, 0.5));
    auto property = vtkSmartPointer<vtkVolumeProperty>::New();
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(0, 1, 1, 1);
    property->SetColor(color);
    scene.Volume->SetProperty(property);
    ExpectRefused(scene, "scalar opacity", "property with colour but no opacity function");
  }
  {
    Scene scene;
    scene.Mapper->SetInputData(vgtest::FloatCube(5, 0.5));
    auto property = vgtest::WhiteRampProperty(0, 0.0, 1, 0.5, 1.0, false);
    vtkNew<vtkPiecewiseFunction> empty;
    property->SetScalarOpacity(empty);
    scene.Volume->SetProperty(property);
    ExpectRefused(scene, "no points", "opacity function without points");
  }
  {
    Scene scene;
    auto flat = vgtest::FloatCube(5, 0.5);
    flat->SetSpacing(1, 0, 1);
    scene.Mapper->SetInputData(flat);
    ExpectRefused(scene, "singular", "zero spacing");
  }
  {
    Scene scene;
    scene.Mapper->SetInputData(vgtest::FloatCube(5, 0.5));
    scene.Mapper->SetBlendModeToSlice();
    ExpectRefused(scene, "is not supported", "a blend mode the mapper does not have (SLICE)");
  }
  {
    Scene scene;
    vtkNew<vtkImageData> out;
    scene.Observer->Reset();
    const int result = scene.Mapper->RenderToImage(scene.Renderer, scene.Volume, 0, 10, out);
    Expect(result == 0 && scene.Observer->ErrorContains("positive size"), "zero image size");
  }
}

void NonFiniteVoxels()
{
  // NaN and ±Inf voxels are empty samples: the ray through them sees only the finite ones.
  Scene scene;
  auto cube = vgtest::FloatCube(5, 0.5);
  auto* values = vtkFloatArray::SafeDownCast(cube->GetPointData()->GetScalars());
  values->SetValue(0, std::numeric_limits<float>::quiet_NaN());
  values->SetValue(1, std::numeric_limits<float>::infinity());
  values->SetValue(2, -std::numeric_limits<float>::infinity());
  values->SetValue(62, std::numeric_limits<float>::quiet_NaN()); // the central voxel
  scene.Mapper->SetInputData(cube);
  vtkNew<vtkImageData> out;
  const int result = scene.Render(out);
  bool finite = true;
  vtkDataArray* pixels = out->GetPointData()->GetScalars();
  for (vtkIdType v = 0; v < pixels->GetNumberOfValues(); ++v)
  {
    finite = finite && std::isfinite(pixels->GetTuple(v / 4)[v % 4]);
  }
  Expect(result == 1 && scene.Observer->Errors == 0 && finite && vgtest::MaxAbs(out) > 0,
    "NaN/Inf voxels: no error, finite pixels, the rest of the volume still renders");
}

void DefaultSampleDistance()
{
  // The default sample distance (SampleDistance 0) is half the smallest voxel edge in world
  // units, every axis counting, the vtkVolume's scale and the direction matrix included: one
  // rule (vgmapper::SmallestSpacing), which the reference's first step uses too.
  Scene scene;
  auto box = vgtest::FloatCube(6, 0.5);
  box->SetSpacing(2.0, 0.5, 3.0);
  const double rotation[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 };
  box->SetDirectionMatrix(rotation);
  scene.Mapper->SetInputData(box);
  scene.Mapper->SetSampleDistance(0);
  vtkNew<vtkImageData> out;
  const int plain = scene.Render(out);
  const double unscaled = scene.Mapper->GetLastSampleDistance();
  scene.Volume->SetScale(3.0, 4.0, 0.2);
  const int scaled = scene.Render(out);
  // Index axes after the rotation and scale: x-steps 2 -> world y (x4: 8), y-steps 0.5 ->
  // world x (x3: 1.5), z-steps 3 (x0.2: 0.6); half the smallest is 0.3.
  Expect(plain == 1 && scaled == 1 && std::abs(unscaled - 0.25) < 1e-12 &&
      std::abs(scene.Mapper->GetLastSampleDistance() - 0.3) < 1e-12,
    "default sample distance: half the smallest world voxel edge (" + std::to_string(unscaled) +
      ", scaled " + std::to_string(scene.Mapper->GetLastSampleDistance()) + ")");
}

void FlatVolumes()
{
  // A volume with one point along an axis (a point, a line, a single slice) has a flat box:
  // every ray would cross it in zero length and draw nothing. Refused with a message naming
  // the dimensions, in every blend mode (the fuzzing found these silently blank).
  const int shapes[][3] = { { 1, 1, 1 }, { 16, 16, 1 }, { 16, 1, 16 }, { 1, 16, 16 }, { 5, 1, 1 } };
  for (const auto& shape : shapes)
  {
    for (int blend : { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND,
           vtkVolumeMapper::ADDITIVE_BLEND })
    {
      Scene scene;
      auto flat = vtkSmartPointer<vtkImageData>::New();
      flat->SetDimensions(shape[0], shape[1], shape[2]);
      flat->AllocateScalars(VTK_FLOAT, 1);
      vtkFloatArray::SafeDownCast(flat->GetPointData()->GetScalars())->FillValue(1.0f);
      scene.Mapper->SetInputData(flat);
      scene.Mapper->SetBlendMode(blend);
      const std::string dims = std::to_string(shape[0]) + " x " + std::to_string(shape[1]) + " x " +
        std::to_string(shape[2]);
      ExpectRefused(scene, "is flat (dimensions " + dims + ")",
        "flat volume " + dims + ", blend " + std::to_string(blend));
    }
  }
}

void ConstantVolume()
{
  // A constant volume (zero scalar range) uses one table entry for every sample.
  Scene scene;
  scene.Mapper->SetInputData(vgtest::FloatCube(5, 1.0));
  vtkNew<vtkImageData> out;
  const int result = scene.Render(out);
  Expect(result == 1 && scene.Observer->Errors == 0 && vgtest::MaxAbs(out) > 0.5,
    "constant volume renders");
}

void CameraInside()
{
  // Camera inside the volume: rays start at the near plane, inside the box.
  Scene scene;
  scene.Mapper->SetInputData(vgtest::FloatCube(9, 1.0));
  scene.Renderer->GetActiveCamera()->SetPosition(4, 4, 5);
  scene.Renderer->GetActiveCamera()->SetFocalPoint(4, 4, 0);
  scene.Renderer->GetActiveCamera()->SetClippingRange(0.1, 100);
  vtkNew<vtkImageData> out;
  const int result = scene.Render(out);
  Expect(result == 1 && scene.Observer->Errors == 0 && vgtest::MaxAbs(out) > 0.5,
    "camera inside the volume renders what lies ahead");
}

void ExactExtremumOnHardInput()
{
  // The exact maximum / minimum search on the same hard inputs: NaN/Inf voxels (cells with a
  // non-finite corner are empty), a constant
  // volume and a camera inside it (both: the sampled search's image, white at opacity 0.5).
  // Guards against a cell walk that reads past the array, loops, or lets a non-finite value
  // through.
  for (int blend :
    { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, vtkVolumeMapper::MINIMUM_INTENSITY_BLEND })
  {
    const std::string name =
      blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ? "exact MIP" : "exact MinIP";
    // Renders input with the exact (or the sampled) search; true for no error. `pixels` gets
    // the image, `finite` whether every value is finite.
    auto run =
      [&](vtkImageData* input, bool inside, bool exact, std::vector<double>& pixels, bool& finite)
    {
      Scene scene;
      scene.Mapper->SetInputData(input);
      scene.Mapper->SetBlendMode(blend);
      scene.Mapper->SetExactExtremum(exact);
      if (inside)
      {
        scene.Renderer->GetActiveCamera()->SetPosition(4, 4, 5);
        scene.Renderer->GetActiveCamera()->SetFocalPoint(4, 4, 0);
        scene.Renderer->GetActiveCamera()->SetClippingRange(0.1, 100);
      }
      vtkNew<vtkImageData> out;
      const int result = scene.Render(out);
      vtkDataArray* image = out->GetPointData()->GetScalars();
      pixels.resize(static_cast<std::size_t>(image->GetNumberOfValues()));
      finite = true;
      for (vtkIdType v = 0; v < image->GetNumberOfValues(); ++v)
      {
        pixels[v] = image->GetTuple(v / 4)[v % 4];
        finite = finite && std::isfinite(pixels[v]);
      }
      return result == 1 && scene.Observer->Errors == 0;
    };
    auto largest = [](const std::vector<double>& p)
    {
      return p.empty() ? 0.0 : *std::max_element(p.begin(), p.end());
    };
    auto cube = vgtest::FloatCube(5, 0.5);
    auto* values = vtkFloatArray::SafeDownCast(cube->GetPointData()->GetScalars());
    values->SetValue(0, std::numeric_limits<float>::quiet_NaN());
    values->SetValue(1, std::numeric_limits<float>::infinity());
    values->SetValue(2, -std::numeric_limits<float>::infinity());
    values->SetValue(62, std::numeric_limits<float>::quiet_NaN());
    std::vector<double> exact, sampled;
    bool finite = false, sampledFinite = false;
    bool ok = run(cube, false, true, exact, finite);
    Expect(ok && finite && largest(exact) > 0, name + ": NaN/Inf voxels, finite pixels");
    for (bool inside : { false, true })
    {
      auto constant = vgtest::FloatCube(inside ? 9 : 5, 1.0);
      ok = run(constant, inside, true, exact, finite) &&
        run(constant, inside, false, sampled, sampledFinite);
      double difference = 0;
      for (std::size_t v = 0; v < exact.size() && v < sampled.size(); ++v)
      {
        difference = std::max(difference, std::abs(exact[v] - sampled[v]));
      }
      Expect(
        ok && finite && exact.size() == sampled.size() && difference == 0 && largest(exact) > 0.49,
        name + (inside ? ": camera inside a constant volume" : ": constant volume") +
          ", the sampled search's image (" + std::to_string(largest(exact)) + ")");
    }
  }
}

void NotImageData()
{
  // Input that is not image data is refused (vtkVolumeMapper does not even connect it, so the
  // mapper sees no input).
  Scene scene;
  vtkNew<vtkPolyData> poly;
  scene.Mapper->SetInputData(poly);
  vtkNew<vtkImageData> out;
  const int result = scene.Render(out);
  Expect(result == 0 && scene.Observer->ErrorContains("vtkImageData") && vgtest::MaxAbs(out) == 0.0,
    "polydata input: refused with an error, blank image");
}

} // namespace

int main()
{
  RefusedInput();
  // Documented behaviours.
  NonFiniteVoxels();
  DefaultSampleDistance();
  FlatVolumes();
  ConstantVolume();
  CameraInside();
  ExactExtremumOnHardInput();
  NotImageData();
  HostileSettings();
  return Expect.Finish();
}
