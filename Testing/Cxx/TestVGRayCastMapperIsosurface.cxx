// Guards the ISOSURFACE mode of vtkVGRayCastMapper against closed-form answers:
//  - a linear ramp f = z: the hit depth must be the iso value's plane to 1e-4 voxel (refinement
//    below the sample spacing), whatever the step, orthographic and perspective;
//  - a one-voxel-thick slab sampled every 2 voxels, whose samples all read 0: a naive sign test
//    misses it; the mapper must find both crossings (alpha 1 - (1 - a)²);
//  - the Marschner–Lobb signal: the hit on the centre line must sit at the analytic
//    z* = (2/π) asin(0.25) up to the reconstruction error of the 41³ sampling;
//  - shading of the ramp's plane with a headlight: (ka + kd)·c·a + ks·a exactly (normal, two-sided
//    flip, Blinn–Phong half vector).
#include "vgTestChecks.h"
#include "vgTestScenes.h"
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVGRayCastMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>

namespace
{
vgtest::Checks Expect;

vtkSmartPointer<vtkImageData> Field(
  int nx, int ny, int nz, const std::function<float(int, int, int)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->AllocateScalars(VTK_FLOAT, 1);
  float* v = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars())->GetPointer(0);
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        v[i + nx * (j + ny * k)] = f(i, j, k);
      }
    }
  }
  return image;
}

struct Hit
{
  double R = 0, A = 0, Z = 0; // centre pixel colour, alpha and hit height (world z)
};

// Looks straight down -z at the centre of `image` (31 x 31, odd: the centre ray is the axis).
Hit RenderDown(
  vtkImageData* image, double iso, double opacity, double ds, bool parallel, bool shade = false)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1e3, 0.8, 0.6, 0.4);
  color->AddRGBPoint(1e3, 0.8, 0.6, 0.4);
  vtkNew<vtkPiecewiseFunction> alpha;
  alpha->AddPoint(-1e3, opacity);
  alpha->AddPoint(1e3, opacity);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(alpha);
  property->SetInterpolationTypeToLinear();
  property->GetIsoSurfaceValues()->SetValue(0, iso);
  property->SetShade(shade);
  property->SetAmbient(0.1);
  property->SetDiffuse(0.6);
  property->SetSpecular(0.25);
  property->SetSpecularPower(7);
  vtkNew<vtkVGRayCastMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetBlendModeToIsoSurface();
  mapper->SetSampleDistance(ds);
  mapper->SetEarlyRayTerminationOpacity(1.0);
  auto volume = vgtest::MakeVolume(mapper, property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  double b[6];
  image->GetBounds(b);
  vgtest::LookDownZ(renderer, b, 40, parallel, 10, 100);
  vtkNew<vtkImageData> out;
  mapper->RenderToImage(renderer, volume, 31, 31, out);
  const std::size_t centre = 15 * 31 + 15;
  const float* rgba =
    vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars())->GetPointer(0) + 4 * centre;
  const double depth =
    vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("Depth"))->GetValue(centre);
  Hit hit;
  hit.R = rgba[0];
  hit.A = rgba[3];
  // Window depth → distance along the view direction (the centre ray is the view axis).
  const double n = 10, f = 100, zNdc = 2 * depth - 1;
  const double distance = parallel ? n + depth * (f - n) : 2 * f * n / ((f + n) - zNdc * (f - n));
  hit.Z = (b[5] + 40) - distance;
  return hit;
}
}

int main()
{
  // Linear ramp f = z on 11 x 11 x 21 voxels of spacing 1: the iso plane sits at z = v.
  auto ramp = Field(11, 11, 21, [](int, int, int k) { return static_cast<float>(k); });
  for (bool parallel : { true, false })
  {
    for (double ds : { 0.9, 0.37, 1.6 })
    {
      const Hit hit = RenderDown(ramp, 7.3, 0.5, ds, parallel);
      // Depth is stored as float: its rounding in [0, 1] is the larger part of the tolerance.
      const double tolerance = parallel ? 1e-4 : 2e-3;
      Expect(std::abs(hit.Z - 7.3) < tolerance && std::abs(hit.A - 0.5) < 1e-6,
        std::string(parallel ? "ortho" : "persp") + " ramp, ds " + std::to_string(ds) +
          ": hit at z " + std::to_string(hit.Z) + " (iso plane 7.3), alpha " +
          std::to_string(hit.A));
    }
  }

  // A slab of value 1 at k = 10 in zeros, 22 layers: samples every 2 from the top (z = 21) read
  // z = 21, 19, …, 11, 9, … — all 0. The slab's two crossings (z = 10.5 and 9.5) must be found.
  auto slab = Field(11, 11, 22, [](int, int, int k) { return k == 10 ? 1.0f : 0.0f; });
  {
    const Hit hit = RenderDown(slab, 0.5, 0.4, 2.0, true);
    const double expected = 1 - 0.6 * 0.6;
    Expect(std::abs(hit.A - expected) < 1e-6 && std::abs(hit.Z - 10.5) < 1e-4,
      "thin slab between samples: alpha " + std::to_string(hit.A) + " == 1-(1-a)^2 = " +
        std::to_string(expected) + ", first hit at z " + std::to_string(hit.Z) + " (10.5)");
  }

  // Marschner–Lobb 41³ on [-1,1]³, iso 0.5: on the centre line ρ(0,0,z) = 0.5 at
  // z* = (2/π) asin(0.25). Measured error 9.2e-5 (trilinear reconstruction of the sampled
  // signal, O(h²) with h = 0.05); the bound 5e-4 is a hundredth of a voxel.
  {
    auto source = vgtest::MarschnerLobbSource(41);
    const double zStar = 2.0 / 3.14159265358979323846 * std::asin(0.25);
    const Hit hit = RenderDown(source->GetOutput(), 0.5, 1.0, 0.02, true);
    std::cout << "Marschner-Lobb centre-line hit error: " << hit.Z - zStar << "\n";
    Expect(std::abs(hit.Z - zStar) < 5e-4,
      "Marschner-Lobb iso 0.5 at z " + std::to_string(hit.Z) + " (analytic " +
        std::to_string(zStar) + ")");
  }

  // Shading of the ramp's plane with the implicit headlight: the normal -∇f/|∇f| = -z flips to
  // face the viewer (+z) = L = H, so colour = (ka + kd)·c·a + ks·a.
  {
    const Hit hit = RenderDown(ramp, 7.3, 0.5, 0.9, true, true);
    const double expected = (0.1 + 0.6) * 0.8 * 0.5 + 0.25 * 0.5;
    Expect(std::abs(hit.R - expected) < 1e-5,
      "shaded plane: red " + std::to_string(hit.R) +
        " == (ka+kd) c a + ks a = " + std::to_string(expected));
  }

  // Gradient-magnitude opacity (composite): the ramp's gradient is 1 per world unit everywhere
  // (one-sided at the faces, still 1). A gradient opacity function that is 1 there leaves the
  // image as without it; one that is 0 there removes the volume.
  {
    auto render = [&](double goAtOne)
    {
      vtkNew<vtkColorTransferFunction> color;
      color->AddRGBPoint(0, 1, 1, 1);
      color->AddRGBPoint(20, 1, 1, 1);
      vtkNew<vtkPiecewiseFunction> alpha;
      alpha->AddPoint(0, 0.05);
      alpha->AddPoint(20, 0.05);
      vtkNew<vtkVolumeProperty> property;
      property->SetColor(color);
      property->SetScalarOpacity(alpha);
      property->SetInterpolationTypeToLinear();
      if (goAtOne >= 0)
      {
        vtkNew<vtkPiecewiseFunction> go;
        go->AddPoint(0, 1 - goAtOne);
        go->AddPoint(0.5, 1 - goAtOne);
        go->AddPoint(0.9, goAtOne);
        go->AddPoint(2, goAtOne);
        property->SetGradientOpacity(go);
      }
      vtkNew<vtkVGRayCastMapper> mapper;
      mapper->SetInputData(ramp);
      mapper->SetSampleDistance(0.5);
      mapper->SetEarlyRayTerminationOpacity(1.0);
      auto volume = vgtest::MakeVolume(mapper, property);
      vtkNew<vtkRenderer> renderer;
      renderer->AddVolume(volume);
      vgtest::LookDownZ(renderer, ramp->GetBounds(), 40, false, 10, 100);
      vtkNew<vtkImageData> out;
      mapper->RenderToImage(renderer, volume, 11, 11, out);
      return static_cast<double>(
        vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars())->GetComponent(60, 3));
    };
    const double plain = render(-1), kept = render(1), removed = render(0);
    Expect(plain > 0.3 && std::abs(kept - plain) < 1e-6 && removed == 0.0,
      "gradient opacity: 1 at |grad| = 1 keeps alpha " + std::to_string(plain) + " (" +
        std::to_string(kept) + "), 0 removes it (" + std::to_string(removed) + ")");
  }

  return Expect.Finish();
}
