// Guards the claim that vtkVGRayCastMapper is a drop-in beside vtkFixedPointVolumeRayCastMapper:
// the same vtkVolume, vtkVolumeProperty and camera must give the same picture. A wrong ray
// setup (axis order, origin/spacing, camera convention, pixel centre), a wrong opacity unit
// distance or a wrong colour table shows up here as a large difference even when our own
// baseline still matches. It also checks that the normal Render() path (the window) shows what
// RenderToImage computes.
//
// The bound. The two mappers differ by design: VTK's samples on its own lattice with 15-bit
// fixed-point colour and opacity and its own opacity-correction tables; ours samples each step
// at its midpoint in double precision. VTK's window image passes through
// vtkRayCastImageDisplayHelper, which resamples its in-use rectangle about its centre; ours is
// shown pixel for pixel. So ours is passed through the same resampling model over VTK's
// rectangle (vgtest::AsDisplayed, vgtest::FixedPointDrawn) and the renderings are compared.
// Measured on this scene (Marschner–Lobb 41³, trilinear, sample distance 0.02 world = 0.4 voxel
// for both, VTK's auto-adjust off), per channel over the covered pixels, llvmpipe, 2026-12:
//   orthographic: mean 0.55/255, RMS 0.96/255, max 14/255, 0.16% of pixels off by > 8/255
//   perspective:  mean 0.59/255, RMS 1.07/255, max 18/255, 0.41% of pixels off by > 8/255
// (when both were compared as displayed, each through the helper over its own rectangle:
// 0.57/0.98/14/0.15% and 0.61/1.08/18/0.41%; before the midpoint rule, with each step sampled
// at its start: RMS 1.45 and 1.40). The test
// asserts mean <= 0.9/255, RMS <= 1.4/255 and < 1% of pixels off by > 8/255: about a third
// above the measurement, for rounding differences between machines, while a real
// disagreement in geometry or opacity (a shift of one voxel, a 20% opacity-unit error) moves
// thousands of pixels by tens of levels.
//
// usage: TestVGCrossCheckFixedPoint ortho|persp -V baseline.png -T tempdir
#include "vgTestChecks.h"
#include "vgVTKMappers.h" // FixSampleDistance
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVGRayCastMapper.h"

#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkWindowToImageFilter.h"

#include "vgTestCompare.h"
#include "vgTestScenes.h"
#include "vgTestUtilities.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: " << argv[0] << " ortho|persp -V baseline -T dir\n";
    return EXIT_FAILURE;
  }
  const bool parallel = std::strcmp(argv[1], "ortho") == 0;
  vgtest::Checks expect;

  const int w = 240, h = 200;
  auto source = vgtest::MarschnerLobbSource(41);
  auto property = vgtest::MarschnerLobbProperty(true);

  vtkNew<vtkVGRayCastMapper> ours;
  ours->SetInputConnection(source->GetOutputPort());
  ours->SetSampleDistance(0.02);
  vtkNew<vtkFixedPointVolumeRayCastMapper> theirs;
  theirs->SetInputConnection(source->GetOutputPort());
  vgexample::FixSampleDistance(theirs, 0.02);

  const vgtest::WindowScene scene = vgtest::ObliqueWindowScene(property, w, h, parallel);
  vtkVolume* volume = scene.Volume;
  vtkRenderer* renderer = scene.Renderer;

  // VTK's mapper, in the window, and the rectangle its display helper resampled.
  auto vtkImage = scene.Show(theirs);
  int vtkDrawn[4];
  vgtest::FixedPointDrawn(theirs, vtkDrawn);

  // Ours, through the window (display helper) ...
  auto oursWindow = scene.Show(ours);
  // It draws only the volume box's projection (every other pixel is transparent), which must
  // lie inside the viewport here and hold every pixel the volume covers.
  int drawn[4];
  ours->GetLastDisplayRectangle(drawn);
  expect(0 <= drawn[0] && drawn[0] <= drawn[2] && drawn[2] < w && 0 <= drawn[1] &&
      drawn[1] <= drawn[3] && drawn[3] < h,
    "Render() drew a rectangle within the viewport");
  // ... and through RenderToImage with the same camera.
  vtkNew<vtkImageData> oursFloat;
  expect(ours->RenderToImage(renderer, volume, w, h, oursFloat) == 1, "RenderToImage succeeds");
  auto oursImage = vgtest::ToRGB8(oursFloat);

  // All three pictures go to the -T folder, for a look when the bounds fail.
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-T") == 0)
    {
      const std::string stem = std::string(argv[i + 1]) + "/CrossCheckFixedPoint_" + argv[1];
      vtkImageData* images[3] = { oursWindow, oursImage, vtkImage };
      const char* names[3] = { "_ours_window.png", "_ours_image.png", "_vtk_fixedpoint.png" };
      for (int k = 0; k < 3; ++k)
      {
        vtkNew<vtkPNGWriter> writer;
        writer->SetInputData(images[k]);
        writer->SetFileName((stem + names[k]).c_str());
        writer->Write();
      }
    }
  }

  // Render() shows exactly what RenderToImage computes, to 8-bit rounding.
  const vgtest::Difference display = vgtest::Compare(oursWindow, oursImage);
  std::cout << "window vs RenderToImage: mean " << display.Mean << " rms " << display.RMS << " max "
            << display.Max << " (/255) over " << display.Covered << " pixels\n";
  expect(display.Covered > w * h / 10, "the volume covers the image");
  expect(display.Max <= 1.0, "Render() shows what RenderToImage computes (max <= 1/255)");

  // VTK's window image went through its display helper, which resamples it over its rectangle:
  // ours through the same model, so that the two renderings are compared.
  const vgtest::Difference cross =
    vgtest::Compare(vgtest::AsDisplayed(oursImage, vtkDrawn), vtkImage);
  std::cout << "ours vs vtkFixedPointVolumeRayCastMapper: mean " << cross.Mean << " rms "
            << cross.RMS << " max " << cross.Max << " (/255), " << 100 * cross.FractionOver8
            << "% of " << cross.Covered << " pixels off by > 8/255\n";
  expect(cross.RMS <= 1.4, "RMS difference to VTK's fixed-point mapper <= 1.4/255");
  expect(cross.Mean <= 0.9, "mean difference <= 0.9/255");
  expect(cross.FractionOver8 < 0.01, "under 1% of pixels off by more than 8/255");

  expect(vgtest::MatchesBaseline(argc, argv, oursWindow), "window image matches the baseline");
  return expect.Finish();
}
