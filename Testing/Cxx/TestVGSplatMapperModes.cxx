// Regression image of the splatter for one splat mode x projection x blend mode (ARGS), on the
// Marschner–Lobb scene the ray caster's tests use, against a committed baseline; and a measured
// bound against vtkVGRayCastMapper on the same scene, the same property and camera. Guards
// against any change of the footprint, sorting, sheet or blend code that moves pixels.
//
// Why the splatter differs from the ray caster, and so the bounds (RMS per channel /255 over
// the pixels either covers, measured when the baselines were made, with about 40 % margin):
// the splatter classifies each voxel and reconstructs with a σ = 0.7 voxel Gaussian (a low-pass
// of the field: the ray caster interpolates trilinearly and classifies the interpolated value),
// and EWA adds a 1-pixel² screen low-pass. On this 33³ signal, whose ripples are 4 voxels long,
// both blur the high-frequency rings; the composite differs most where the transfer function's
// opacity ramp meets those rings. At the silhouette the kernels reach R = 3 voxels beyond the box
// the ray caster stops at: the X-ray there is a blurred edge instead of a cut, and the average
// divides the splats' integral by the box chord, which is short there (bright rims). Inside the
// box the X-ray agrees with the ray caster to the kernel's ripple (TestVGSplatMapperAnalytic).
#include "vtkVGRayCastMapper.h"
#include "vtkVGSplatMapper.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderer.h"
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVolume.h"

#include "vgTestCompare.h"
#include "vgTestScenes.h"
#include "vgTestUtilities.h"

#include <cstdlib>
#include <iostream>
#include <map>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "usage: " << argv[0]
              << " ewa|axis|image ortho|persp composite|additive|mip|average"
              << " -V baseline -T dir\n";
    return EXIT_FAILURE;
  }
  const std::string mode = argv[1], projection = argv[2], blend = argv[3];
  const std::map<std::string, int> blends = { { "composite", vtkVolumeMapper::COMPOSITE_BLEND },
    { "additive", vtkVolumeMapper::ADDITIVE_BLEND },
    { "mip", vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND },
    { "average", vtkVolumeMapper::AVERAGE_INTENSITY_BLEND } };
  // Bounds against the ray caster, RMS /255 (see the file comment).
  // Measured worst over modes and projections: composite 13.4, MIP 18.8, additive 31.3,
  // average 32.7 (the last two dominated by the silhouette, see the file comment).
  const std::map<std::string, double> bounds = { { "composite", 19.0 }, { "additive", 44.0 },
    { "mip", 27.0 }, { "average", 46.0 } };

  vtkNew<vtkVGMarschnerLobbSource> source;
  source->SetDimensions(33, 33, 33);
  vtkNew<vtkVGSplatMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  if (mode == "axis")
  {
    mapper->SetSplatModeToAxisAlignedSheets();
  }
  else if (mode == "image")
  {
    mapper->SetSplatModeToImageAlignedSheets();
  }
  mapper->SetBlendMode(blends.at(blend));
  auto volume = vgtest::MakeVolume(mapper, vgtest::MarschnerLobbProperty(true));
  vtkNew<vtkRenderer> ren;
  ren->AddVolume(volume);
  vgtest::ObliqueCamera(ren, projection == "ortho");

  const int n = 160;
  vtkNew<vtkImageData> splatted;
  if (!mapper->RenderToImage(ren, volume, n, n, splatted))
  {
    return EXIT_FAILURE;
  }
  std::cout << "splats drawn " << mapper->GetLastSampleCount() << ", skipped "
            << mapper->GetLastSkippedSplatCount() << ", time "
            << mapper->GetLastRenderTimeInSeconds() << " s\n";

  vtkNew<vtkVGRayCastMapper> caster;
  caster->SetInputConnection(source->GetOutputPort());
  caster->SetBlendMode(blends.at(blend));
  volume->SetMapper(caster);
  vtkNew<vtkImageData> cast;
  caster->RenderToImage(ren, volume, n, n, cast);

  auto splat8 = vgtest::ToRGB8(splatted);
  const vgtest::Difference d = vgtest::Compare(splat8, vgtest::ToRGB8(cast));
  const double bound = bounds.at(blend);
  std::cout << "against vtkVGRayCastMapper: RMS " << d.RMS << "/255, mean " << d.Mean << ", max "
            << d.Max << " over " << d.Covered << " pixels (bound RMS " << bound << ")\n";
  bool ok = d.Covered > n * n / 10 && d.RMS < bound;
  if (!vgtest::MatchesBaseline(argc, argv, splat8))
  {
    std::cerr << "baseline comparison failed\n";
    ok = false;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
