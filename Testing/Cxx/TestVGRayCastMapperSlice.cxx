// Guards the first end-to-end slice of vtkVGRayCastMapper: composite blend, nearest or trilinear
// reconstruction, orthographic or perspective camera, rendered through RenderToImage (no
// OpenGL) and compared with a committed baseline. It also guards the properties the slice
// promises on every frame: the image does not depend on the number of threads (bit for bit),
// front-to-back and back-to-front compositing agree to float rounding, and early termination
// at threshold τ changes no channel by more than 1 − τ.
//
// usage: TestVGRayCastMapperSlice ortho|persp nearest|linear -V baseline.png -T tempdir
#include "vgTestChecks.h"
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVGRayCastMapper.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "vgTestScenes.h"
#include "vgTestUtilities.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace
{
double MaxDifference(vtkImageData* a, vtkImageData* b)
{
  vtkFloatArray* x = vtkFloatArray::SafeDownCast(a->GetPointData()->GetScalars());
  vtkFloatArray* y = vtkFloatArray::SafeDownCast(b->GetPointData()->GetScalars());
  double worst = 0;
  for (vtkIdType v = 0; v < 4 * x->GetNumberOfTuples(); ++v)
  {
    worst = std::max(worst, std::abs(static_cast<double>(x->GetValue(v) - y->GetValue(v))));
  }
  return worst;
}
}

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " ortho|persp nearest|linear -V baseline -T dir\n";
    return EXIT_FAILURE;
  }
  const bool parallel = std::strcmp(argv[1], "ortho") == 0;
  const bool linear = std::strcmp(argv[2], "linear") == 0;
  vgtest::Checks expect;

  vtkNew<vtkVGMarschnerLobbSource> source;
  source->SetDimensions(41, 41, 41);
  vtkNew<vtkVGRayCastMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->SetSampleDistance(0.02);            // 0.4 voxel (spacing 0.05)
  mapper->SetEarlyRayTerminationOpacity(1.0); // the full integral: the reference for the checks
  auto volume = vgtest::MakeVolume(mapper, vgtest::MarschnerLobbProperty(linear));
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  source->Update();
  vgtest::ObliqueCamera(renderer, parallel);

  const int w = 200, h = 160;
  vtkNew<vtkImageData> image;
  mapper->SetNumberOfThreads(1);
  expect(mapper->RenderToImage(renderer, volume, w, h, image) == 1, "RenderToImage succeeds");
  const vtkIdType samples = mapper->GetLastSampleCount();
  expect(samples > w * h, "rays take samples (" + std::to_string(samples) + ")");
  expect(vgtest::MaxAbs(image) > 0.1, "the image is not blank");
  int dims[3];
  image->GetDimensions(dims);
  expect(dims[0] == w && dims[1] == h && dims[2] == 1, "output size is the requested size");

  vtkNew<vtkImageData> twoThreads;
  mapper->SetNumberOfThreads(2);
  mapper->RenderToImage(renderer, volume, w, h, twoThreads);
  expect(MaxDifference(image, twoThreads) == 0.0, "1 and 2 threads give bit-identical images");
  expect(mapper->GetLastSampleCount() == samples, "and the same sample count");

  // Space leaping is lossless: bit-identical images with it off, and fewer samples with it on.
  vtkNew<vtkImageData> noLeaping;
  mapper->SpaceLeapingOff();
  mapper->RenderToImage(renderer, volume, w, h, noLeaping);
  expect(MaxDifference(image, noLeaping) == 0.0, "space leaping on and off: bit-identical");
  expect(mapper->GetLastSampleCount() > samples,
    "space leaping skips samples (" + std::to_string(samples) + " < " +
      std::to_string(mapper->GetLastSampleCount()) + ")");
  mapper->SpaceLeapingOn();
  {
    // The same for pre-classification (classify the cell's voxels, then interpolate).
    vtkNew<vtkImageData> preOn, preOff;
    mapper->ClassifyBeforeInterpolationOn();
    mapper->RenderToImage(renderer, volume, w, h, preOn);
    mapper->SpaceLeapingOff();
    mapper->RenderToImage(renderer, volume, w, h, preOff);
    expect(MaxDifference(preOn, preOff) == 0.0,
      "pre-classification: space leaping on and off bit-identical");
    expect(vgtest::MaxAbs(preOn) > 0.1, "pre-classification renders");
    mapper->SpaceLeapingOn();
    mapper->ClassifyBeforeInterpolationOff();
  }

  vtkNew<vtkImageData> backToFront;
  mapper->SetCompositeOrderToBackToFront();
  mapper->RenderToImage(renderer, volume, w, h, backToFront);
  const double orderDifference = MaxDifference(image, backToFront);
  // Both orders evaluate the same sums in a different association; with ~200 samples per ray
  // in float the rounding stays far below 1e-5.
  expect(orderDifference < 1e-5,
    "front-to-back and back-to-front agree (max diff " + std::to_string(orderDifference) + ")");
  mapper->SetCompositeOrderToFrontToBack();

  vtkNew<vtkImageData> terminated;
  const double threshold = 0.9;
  mapper->SetEarlyRayTerminationOpacity(threshold);
  mapper->RenderToImage(renderer, volume, w, h, terminated);
  const double terminationError = MaxDifference(image, terminated);
  expect(terminationError <= 1.0 - threshold + 1e-6,
    "early termination at 0.9 changes no channel by more than 0.1 (max " +
      std::to_string(terminationError) + ")");
  expect(mapper->GetLastSampleCount() < samples,
    "early termination saves samples (" + std::to_string(mapper->GetLastSampleCount()) + " < " +
      std::to_string(samples) + ")");
  mapper->SetEarlyRayTerminationOpacity(1.0);

  {
    // The mapper keeps its specular table between frames: a new specular power must give what
    // a fresh mapper gives at that power (a stale table would keep the old highlights).
    vtkVolumeProperty* property = volume->GetProperty();
    property->ShadeOn();
    property->SetSpecular(0.6);
    property->SetSpecularPower(5);
    vtkNew<vtkImageData> soft, sharp, fresh;
    mapper->RenderToImage(renderer, volume, w, h, soft);
    property->SetSpecularPower(60);
    mapper->RenderToImage(renderer, volume, w, h, sharp);
    vtkNew<vtkVGRayCastMapper> other;
    other->SetInputConnection(source->GetOutputPort());
    other->SetSampleDistance(mapper->GetSampleDistance());
    other->SetEarlyRayTerminationOpacity(1.0);
    volume->SetMapper(other);
    other->RenderToImage(renderer, volume, w, h, fresh);
    volume->SetMapper(mapper);
    expect(MaxDifference(soft, sharp) > 1e-3, "the specular power changes the image");
    expect(MaxDifference(sharp, fresh) == 0.0,
      "after a specular-power change: bit-identical to a fresh mapper");
    property->ShadeOff();
  }

  expect(vgtest::MatchesBaseline(argc, argv, vgtest::ToRGB8(image)), "matches the baseline");
  return expect.Finish();
}
