// Guards the blend modes against VTK's own mappers, same vtkVolume, vtkVolumeProperty and
// camera: MAXIMUM and MINIMUM_INTENSITY and shaded COMPOSITE against
// vtkFixedPointVolumeRayCastMapper; ISOSURFACE, AVERAGE_INTENSITY and ADDITIVE against
// vtkGPUVolumeRayCastMapper (on llvmpipe here). VTK's fixed-point mapper accepts ADDITIVE but
// renders it as compositing with uncorrected opacity (read in its sources and measured), so the
// GPU mapper is the reference for the X-ray mode. A wrong mode definition (colour instead of
// grey, corrected instead of raw opacity, a missing normalisation, a wrong crossing rule or
// normal) moves most covered pixels by tens of levels and fails the bounds below.
//
// The bounds (per channel, /255, over the pixels either image covers) were measured on this
// scene (Marschner–Lobb 41³, trilinear, sample distance 0.02 world = 0.4 voxel for all mappers,
// VTK's auto-adjustment and jittering off) with llvmpipe, 2026-12, and set about a third above
// the measurement; see kBounds. The two mappers differ by design: VTK's fixed-point mapper
// quantises to 15 bits, samples on its own lattice and shades with quantised per-voxel normals;
// the GPU mapper looks its transfer functions up in 1024-entry textures, starts one step inside
// the volume and, for iso-surfaces, composites at the sample after the crossing without
// refinement.
//
// usage: TestVGCrossCheckModes mip|minip|shaded|shadedgpu|iso|average|additive ortho|persp
//          -V baseline.png -T tempdir
#include "vgTestChecks.h"
#include "vgVTKMappers.h" // FixSampleDistance
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVGRayCastMapper.h"

#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "vgTestCompare.h"
#include "vgTestScenes.h"
#include "vgTestUtilities.h"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <string>

namespace
{
struct Bound
{
  double Mean, RMS, FractionOver8;
};

// Asserted bounds (mean, RMS, fraction of pixels off by > 8/255) per mode and projection, each
// about a third above what was measured (in the comment: mean / RMS / % > 8, per channel /255).
// Composite with shading is compared with both VTK mappers: they disagree with each other.
// VTK's fixed-point mapper takes the ambient light from vtkLight's ambient colour, black by
// default, so its default shading has no ambient term; the GPU mapper (and this mapper) use a
// white ambient ka. Iso-surfaces: the GPU mapper composites a crossing at the sample after it,
// unrefined, so its image still moves by a mean 14/255 when its step goes from 0.02 to 0.002,
// while ours moves by 1.2/255; the two converged images still differ by a mean 17/255 (the
// normals: ours at the refined hit, the GPU's at the next sample). These two bounds are loose
// by necessity; the iso-surface's position and shading are pinned exactly by
// TestVGRayCastMapperIsosurface.
const std::map<std::string, Bound> kBounds = {
  { "mip.ortho", { 0.9, 2.7, 0.016 } },        // 0.63 / 2.08 / 0.88
  { "mip.persp", { 1.0, 3.3, 0.017 } },        // 0.74 / 2.70 / 1.19
  { "minip.ortho", { 1.6, 4.0, 0.036 } },      // 1.14 / 3.14 / 1.96
  { "minip.persp", { 1.8, 5.4, 0.048 } },      // 1.40 / 4.44 / 3.36
  { "shaded.ortho", { 27, 32, 0.9 } },         // 20.7 / 24.8 / 82.0 (no ambient in VTK's)
  { "shaded.persp", { 27, 32, 0.9 } },         // 20.4 / 24.4 / 81.0
  { "shadedgpu.ortho", { 8.0, 10.0, 0.45 } },  // 5.97 / 7.82 / 34.4
  { "shadedgpu.persp", { 7.0, 9.0, 0.35 } },   // 5.13 / 6.87 / 26.7
  { "iso.ortho", { 32, 47, 0.95 } },           // 24.0 / 35.9 / 72.8
  { "iso.persp", { 30, 44, 0.95 } },           // 22.3 / 33.4 / 71.8
  { "average.ortho", { 0.22, 0.58, 0.002 } },  // 0.16 / 0.43 / 0
  { "average.persp", { 0.19, 0.52, 0.002 } },  // 0.14 / 0.39 / 0
  { "additive.ortho", { 1.35, 1.85, 0.001 } }, // 1.01 / 1.39 / 0 (max 5/255, about 0.7%)
  { "additive.persp", { 1.3, 1.75, 0.001 } },  // 0.96 / 1.31 / 0 (max 5/255)
};

void WritePNG(vtkImageData* image, const std::string& path)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  writer->Write();
}
}

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " mode ortho|persp -T dir\n";
    return EXIT_FAILURE;
  }
  const std::string mode = argv[1];
  const bool parallel = std::strcmp(argv[2], "ortho") == 0;
  const std::string key = mode + "." + argv[2];
  if (!kBounds.count(key))
  {
    std::cerr << "unknown mode " << mode << "\n";
    return EXIT_FAILURE;
  }
  vgtest::Checks expect;

  const int w = 240, h = 200;
  auto source = vgtest::MarschnerLobbSource(41);
  auto property = vgtest::MarschnerLobbProperty(true);
  int blend = vtkVolumeMapper::COMPOSITE_BLEND;
  bool gpuReference = false;
  if (mode == "mip")
  {
    blend = vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
  }
  else if (mode == "minip")
  {
    blend = vtkVolumeMapper::MINIMUM_INTENSITY_BLEND;
  }
  else if (mode == "shaded")
  {
    property->ShadeOn();
  }
  else if (mode == "shadedgpu")
  {
    property->ShadeOn();
    gpuReference = true;
  }
  else if (mode == "iso")
  {
    blend = vtkVolumeMapper::ISOSURFACE_BLEND;
    gpuReference = true;
    vtkNew<vtkPiecewiseFunction> opaque;
    opaque->AddPoint(0.0, 0.8);
    opaque->AddPoint(1.0, 0.8);
    property->SetScalarOpacity(opaque);
    property->GetIsoSurfaceValues()->SetValue(0, 0.5);
    property->ShadeOn();
  }
  else if (mode == "average")
  {
    blend = vtkVolumeMapper::AVERAGE_INTENSITY_BLEND;
    gpuReference = true;
  }
  else if (mode == "additive")
  {
    blend = vtkVolumeMapper::ADDITIVE_BLEND;
    gpuReference = true;
    // A longer unit distance keeps the X-ray sums below 1 (no clamping: a stronger test).
    property->SetScalarOpacityUnitDistance(0.4);
  }

  vtkNew<vtkVGRayCastMapper> ours;
  ours->SetInputConnection(source->GetOutputPort());
  ours->SetSampleDistance(0.02);
  ours->SetBlendMode(blend);
  // The sampled search, like VTK's mappers: the exact one (the default) finds the peaks they
  // miss between samples, which is a difference of method, not of geometry or mode.
  ours->ExactExtremumOff();
  vtkSmartPointer<vtkVolumeMapper> theirs;
  if (gpuReference)
  {
    auto gpu = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
    vgexample::FixSampleDistance(gpu, 0.02);
    theirs = gpu;
  }
  else
  {
    auto fixed = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
    vgexample::FixSampleDistance(fixed, 0.02);
    theirs = fixed;
  }
  theirs->SetInputConnection(source->GetOutputPort());
  theirs->SetBlendMode(blend);

  const vgtest::WindowScene scene = vgtest::ObliqueWindowScene(property, w, h, parallel);
  vtkVolume* volume = scene.Volume;
  vtkRenderer* renderer = scene.Renderer;

  auto theirImage = scene.Show(theirs);
  int theirDrawn[4] = { 0, 0, w - 1, h - 1 };
  if (!gpuReference)
  {
    vgtest::FixedPointDrawn(vtkFixedPointVolumeRayCastMapper::SafeDownCast(theirs), theirDrawn);
  }
  // Same lights as VTK's frame (the renderer created its headlight).
  auto oursWindow = scene.Show(ours);
  vtkNew<vtkImageData> oursFloat;
  expect(ours->RenderToImage(renderer, volume, w, h, oursFloat) == 1, "RenderToImage succeeds");
  auto oursImage = vgtest::ToRGB8(oursFloat);

  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-T") == 0)
    {
      const std::string stem = std::string(argv[i + 1]) + "/CrossCheck_" + key;
      WritePNG(oursImage, stem + "_ours.png");
      WritePNG(theirImage, stem + (gpuReference ? "_vtk_gpu.png" : "_vtk_fixedpoint.png"));
    }
  }

  // Our window shows RenderToImage's pixels.
  const vgtest::Difference shown = vgtest::Compare(oursWindow, oursImage);
  expect(shown.Max <= 1, "the window shows RenderToImage's pixels (max difference <= 1/255)");
  // The GPU mapper draws straight into the framebuffer at pixel centres: compare with
  // RenderToImage. The fixed-point mapper's image passes through its display helper, which
  // resamples it (vgtest::AsDisplayed): compare it with ours through the same resampling, so
  // that the renderings are compared, not the displays.
  const vgtest::Difference d = gpuReference
    ? vgtest::Compare(oursImage, theirImage)
    : vgtest::Compare(vgtest::AsDisplayed(oursImage, theirDrawn), theirImage);
  const Bound& bound = kBounds.at(key);
  std::cout << "ours vs "
            << (gpuReference ? "vtkGPUVolumeRayCastMapper" : "vtkFixedPointVolumeRayCastMapper")
            << " (" << key << "): mean " << d.Mean << " rms " << d.RMS << " max " << d.Max
            << " (/255), " << 100 * d.FractionOver8 << "% of " << d.Covered
            << " pixels off by > 8/255\n";
  expect(d.Covered > w * h / 20, "the volume covers the image");
  expect(d.Mean <= bound.Mean, "mean difference <= " + std::to_string(bound.Mean) + "/255");
  expect(d.RMS <= bound.RMS, "RMS difference <= " + std::to_string(bound.RMS) + "/255");
  expect(d.FractionOver8 <= bound.FractionOver8,
    "pixels off by > 8/255: <= " + std::to_string(100 * bound.FractionOver8) + "%");
  // Our own image of the mode against its committed baseline.
  expect(vgtest::MatchesBaseline(argc, argv, oursImage), "RenderToImage matches the baseline");
  return expect.Finish();
}
