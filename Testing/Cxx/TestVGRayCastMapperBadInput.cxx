// Guards against crashes, hangs and silently wrong pixels on bad input to vtkVGRayCastMapper:
// every case must either report a clear vtkErrorMacro and leave a blank (all-zero) image of
// the requested size, or follow its documented behaviour (checked here). Runs under ASan and
// UBSan in CI, so out-of-range table lookups or voxel reads fail it too.
#include "vtkVGRayCastMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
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
int failures = 0;
void Expect(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok: " : "FAILED: ") << what << "\n";
  failures += ok ? 0 : 1;
}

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

int main()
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

  // Documented behaviours.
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
  {
    // A 1-voxel volume is a point: rays hit it with zero length, so the image is blank, with
    // no error.
    Scene scene;
    scene.Mapper->SetInputData(vgtest::FloatCube(1, 0.5));
    vtkNew<vtkImageData> out;
    const int result = scene.Render(out);
    Expect(result == 1 && scene.Observer->Errors == 0 && vgtest::MaxAbs(out) == 0,
      "1-voxel volume: blank image, no error");
  }
  {
    // A constant volume (zero scalar range) uses one table entry for every sample.
    Scene scene;
    scene.Mapper->SetInputData(vgtest::FloatCube(5, 1.0));
    vtkNew<vtkImageData> out;
    const int result = scene.Render(out);
    Expect(result == 1 && scene.Observer->Errors == 0 && vgtest::MaxAbs(out) > 0.5,
      "constant volume renders");
  }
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
  {
    // The exact maximum / minimum search on the same hard inputs: NaN/Inf voxels (cells with a
    // non-finite corner are empty), a 1-voxel volume (zero-length rays: blank), a constant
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
      ok = run(vgtest::FloatCube(1, 0.5), false, true, exact, finite);
      Expect(ok && largest(exact) == 0, name + ": 1-voxel volume, blank image, no error");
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
        Expect(ok && finite && exact.size() == sampled.size() && difference == 0 &&
            largest(exact) > 0.49,
          name + (inside ? ": camera inside a constant volume" : ": constant volume") +
            ", the sampled search's image (" + std::to_string(largest(exact)) + ")");
      }
    }
  }
  {
    // Input that is not image data is refused (vtkVolumeMapper does not even connect it, so the
    // mapper sees no input).
    Scene scene;
    vtkNew<vtkPolyData> poly;
    scene.Mapper->SetInputData(poly);
    vtkNew<vtkImageData> out;
    const int result = scene.Render(out);
    Expect(
      result == 0 && scene.Observer->ErrorContains("vtkImageData") && vgtest::MaxAbs(out) == 0.0,
      "polydata input: refused with an error, blank image");
  }

  std::cout << (failures ? "FAILED" : "passed") << "\n";
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
