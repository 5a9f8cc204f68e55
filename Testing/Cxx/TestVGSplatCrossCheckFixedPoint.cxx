// Guards the splatter's contract with VTK: the same vtkVolume, vtkVolumeProperty and camera that
// drive vtkFixedPointVolumeRayCastMapper must give the same picture up to the difference of
// reconstruction. A wrong projection (axis order, pixel centre, perspective Jacobian), a wrong
// opacity unit distance or a wrong depth order shows up here as a large difference.
//
// The bound. VTK's mapper interpolates trilinearly and classifies each sample; the splatter
// classifies each voxel and reconstructs with σ = 0.7 voxel Gaussians (a low-pass of the
// field), and its kernels reach 3 voxels beyond the box. So the two agree on the broad shape
// and opacity and differ on the Marschner–Lobb rings (4 voxels long on this 33³ grid) and at the
// silhouette. The fixed-point image is compared as displayed by its display helper, the
// splatter's RenderToImage through the same resampling model over the same rectangle
// (vgtest::AsDisplayed, vgtest::FixedPointDrawn), so the renderings are compared. Measured
// RMS per channel over covered pixels (/255), per mode and projection, are in kMeasured: 17–18,
// about half of the covered pixels off by more than 8/255, the same size as the splatter's
// difference to our own ray caster (VG.Splat.*: 13.4 at RMS) and so a difference of
// reconstruction, not of geometry (our ray caster and VTK's agree to 1.45/255 on this kind of
// scene). The bound is 1.25 times the measurement, for rounding differences between machines.
//
// usage: TestVGSplatCrossCheckFixedPoint ewa|axis|image ortho|persp
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVGSplatMapper.h"

#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"

#include "vgTestCompare.h"
#include "vgTestScenes.h"
#include "vgTestUtilities.h"
#include "vgVTKMappers.h" // FixSampleDistance

#include <cstdlib>
#include <iostream>
#include <map>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " ewa|axis|image ortho|persp\n";
    return EXIT_FAILURE;
  }
  const std::string mode = argv[1], projection = argv[2];
  // RMS /255 measured on llvmpipe, 2026-12 (see the file comment).
  const std::map<std::string, double> kMeasured = { { "ewa ortho", 16.8 }, { "ewa persp", 18.1 },
    { "axis ortho", 16.6 }, { "axis persp", 17.8 }, { "image ortho", 16.6 },
    { "image persp", 17.8 } };
  const double bound = 1.25 * kMeasured.at(mode + " " + projection);

  const int w = 200, h = 200;
  auto source = vgtest::MarschnerLobbSource(33);
  vtkNew<vtkVGSplatMapper> splatter;
  splatter->SetInputConnection(source->GetOutputPort());
  splatter->SetSplatMode(mode == "axis" ? vtkVGSplatMapper::AXIS_ALIGNED_SHEETS
      : mode == "image"                 ? vtkVGSplatMapper::IMAGE_ALIGNED_SHEETS
                                        : vtkVGSplatMapper::EWA);
  vtkNew<vtkFixedPointVolumeRayCastMapper> theirs;
  theirs->SetInputConnection(source->GetOutputPort());
  vgexample::FixSampleDistance(theirs, 0.5 * 2.0 / 32); // half a voxel

  const vgtest::WindowScene scene =
    vgtest::ObliqueWindowScene(vgtest::MarschnerLobbProperty(true), w, h, projection == "ortho");
  vtkVolume* volume = scene.Volume;
  vtkRenderer* renderer = scene.Renderer;
  auto vtkImage = scene.Show(theirs);
  int vtkDrawn[4];
  vgtest::FixedPointDrawn(theirs, vtkDrawn);
  volume->SetMapper(splatter);
  vtkNew<vtkImageData> splatted;
  if (!splatter->RenderToImage(renderer, volume, w, h, splatted))
  {
    return EXIT_FAILURE;
  }
  const vgtest::Difference d =
    vgtest::Compare(vgtest::AsDisplayed(vgtest::ToRGB8(splatted), vtkDrawn), vtkImage);
  std::cout << mode << " " << projection << " against vtkFixedPointVolumeRayCastMapper: RMS "
            << d.RMS << "/255, mean " << d.Mean << ", max " << d.Max << ", "
            << 100 * d.FractionOver8 << "% of " << d.Covered << " pixels off by > 8/255 (bound RMS "
            << bound << ")\n";
  const bool ok = d.Covered > w * h / 10 && d.RMS <= bound;
  std::cout << (ok ? "passed" : "FAILED") << "\n";
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
