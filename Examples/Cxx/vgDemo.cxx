// vgDemo — the main job of `./vg demo`: renders an MRI head (by default the bundled
// /usr/share/mricron/templates/ch2.nii.gz) with vtkVGRayCastMapper and with VTK's
// vtkFixedPointVolumeRayCastMapper, same vtkVolumeProperty and camera, in one render window.
// Writes <out>/vg_raycast.png, <out>/vtk_fixedpoint.png and <out>/side_by_side.png and prints
// the time per frame of each (median of 5 after a warm-up) and their per-pixel difference.
//
// usage: vgDemo [volume.nii.gz] [outdir]
#include "vtkVGRayCastMapper.h"

#include "vgExampleUtilities.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkImageAppend.h"
#include "vtkImageData.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace
{
bool Write(vtkImageData* image, const std::string& path)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  writer->Write();
  return writer->GetErrorCode() == 0;
}
}

int main(int argc, char* argv[])
{
  const std::string file = argc > 1 ? argv[1] : "/usr/share/mricron/templates/ch2.nii.gz";
  const std::string outDir = argc > 2 ? argv[2] : "out";
  mkdir(outDir.c_str(), 0755);

  struct stat info;
  if (stat(file.c_str(), &info) != 0)
  {
    std::fprintf(
      stderr, "vgDemo: cannot read %s (install mricron-data: ./vg setup)\n", file.c_str());
    return EXIT_FAILURE;
  }
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* head = reader->GetOutput();
  int dims[3];
  head->GetDimensions(dims);
  double range[2];
  head->GetScalarRange(range);
  std::printf("volume   %s: %d x %d x %d %s, range [%g, %g]\n", file.c_str(), dims[0], dims[1],
    dims[2], head->GetScalarTypeAsString(), range[0], range[1]);

  // T1 MRI: air and noise transparent, soft tissue faint and warm, bright tissue opaque.
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(60, 0.55, 0.25, 0.15);
  color->AddRGBPoint(100, 0.9, 0.6, 0.45);
  color->AddRGBPoint(160, 1.0, 0.9, 0.8);
  color->AddRGBPoint(255, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(45, 0.0);
  opacity->AddPoint(90, 0.08);
  opacity->AddPoint(150, 0.5);
  opacity->AddPoint(255, 0.8);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(1.0);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();

  const double sampleDistance = 0.5; // world units (mm): half the voxel spacing
  vtkNew<vtkVGRayCastMapper> ours;
  ours->SetInputConnection(reader->GetOutputPort());
  ours->SetSampleDistance(sampleDistance);
  vtkNew<vtkFixedPointVolumeRayCastMapper> theirs;
  theirs->SetInputConnection(reader->GetOutputPort());
  theirs->SetSampleDistance(sampleDistance);
  theirs->AutoAdjustSampleDistancesOff();
  theirs->LockSampleDistanceToInputSpacingOff();
  theirs->SetImageSampleDistance(1.0);

  vtkNew<vtkVolume> volume;
  volume->SetProperty(property);
  volume->SetMapper(ours);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  renderer->AddVolume(volume);
  const int size = 512;
  vtkNew<vtkRenderWindow> window;
  window->SetSize(size, size);
  window->SetMultiSamples(0);
  window->OffScreenRenderingOn();
  window->AddRenderer(renderer);

  // A three-quarter view from the front (NIfTI: +y anterior, +z superior).
  double bounds[6];
  volume->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0], centre[1] + 800, centre[2]);
  camera->SetViewUp(0, 0, 1);
  camera->Azimuth(30);
  camera->Elevation(10);
  camera->SetViewAngle(20);
  renderer->ResetCameraClippingRange();

  const int frames = 5;
  const double oursTime = vgexample::TimeFrames(window, frames)[frames / 2]; // median
  const double oursRayTime = ours->GetLastRenderTimeInSeconds();
  const vtkIdType oursSamples = ours->GetLastSampleCount();
  auto oursImage = vgexample::Capture(window);
  volume->SetMapper(theirs);
  const double theirsTime = vgexample::TimeFrames(window, frames)[frames / 2];
  auto theirsImage = vgexample::Capture(window);

  // Per-channel difference over the pixels either image covers.
  auto* a = vtkUnsignedCharArray::SafeDownCast(oursImage->GetPointData()->GetScalars());
  auto* b = vtkUnsignedCharArray::SafeDownCast(theirsImage->GetPointData()->GetScalars());
  double sum = 0, sum2 = 0, worst = 0;
  vtkIdType covered = 0;
  for (vtkIdType p = 0; p < a->GetNumberOfTuples(); ++p)
  {
    if (std::max({ a->GetValue(3 * p), a->GetValue(3 * p + 1), a->GetValue(3 * p + 2),
          b->GetValue(3 * p), b->GetValue(3 * p + 1), b->GetValue(3 * p + 2) }) <= 2)
    {
      continue;
    }
    ++covered;
    for (int c = 0; c < 3; ++c)
    {
      const double e = std::abs(double(a->GetValue(3 * p + c)) - double(b->GetValue(3 * p + c)));
      sum += e;
      sum2 += e * e;
      worst = std::max(worst, e);
    }
  }
  const double n = 3.0 * std::max<vtkIdType>(covered, 1);
  const double rms = std::sqrt(sum2 / n);

  const bool written = Write(oursImage, outDir + "/vg_raycast.png") &&
    Write(theirsImage, outDir + "/vtk_fixedpoint.png");
  vtkNew<vtkImageAppend> sideBySide;
  sideBySide->SetAppendAxis(0);
  sideBySide->AddInputData(oursImage);
  sideBySide->AddInputData(theirsImage);
  sideBySide->Update();
  const bool writtenBoth = Write(sideBySide->GetOutput(), outDir + "/side_by_side.png");

  std::printf("scene    %dx%d, composite, trilinear, sample distance %g mm, unshaded\n", size, size,
    sampleDistance);
  std::printf(
    "vtkVGRayCastMapper               %8.1f ms/frame (ray casting %.1f ms, %lld samples)\n",
    1e3 * oursTime, 1e3 * oursRayTime, static_cast<long long>(oursSamples));
  std::printf("vtkFixedPointVolumeRayCastMapper %8.1f ms/frame\n", 1e3 * theirsTime);
  std::printf("time ratio ours/VTK              %8.2f\n", oursTime / theirsTime);
  std::printf("difference over %lld covered pixels: mean %.2f/255, RMS %.2f/255, max %.0f/255\n",
    static_cast<long long>(covered), sum / n, rms, worst);
  std::printf("wrote    %s/vg_raycast.png, %s/vtk_fixedpoint.png, %s/side_by_side.png\n",
    outDir.c_str(), outDir.c_str(), outDir.c_str());
  return (written && writtenBoth && covered > 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}
