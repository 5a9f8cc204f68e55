// vgDemo — the main job of `./vg demo`: renders an MRI head (by default the bundled
// /usr/share/mricron/templates/ch2.nii.gz) with vtkVGRayCastMapper and with VTK's
// vtkFixedPointVolumeRayCastMapper, same vtkVolumeProperty and camera, in one render window.
// Writes <out>/vg_raycast.png, <out>/vtk_fixedpoint.png and <out>/side_by_side.png and prints
// the time per frame of each (median of 5 after a warm-up) and their per-pixel difference.
//
// usage: vgDemo [volume.nii.gz] [outdir]
#include "vtkVGRayCastMapper.h"

#include "vgExampleUtilities.h"
#include "vgVTKMappers.h" // FixSampleDistance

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

/// A three-quarter view from the front (NIfTI: +y anterior, +z superior), 800 mm away.
void FrontCamera(vtkRenderer* renderer, vtkVolume* volume)
{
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
}

/// Both images, and the two side by side, as PNG files in outDir.
bool WriteImages(vtkImageData* ours, vtkImageData* theirs, const std::string& outDir)
{
  vtkNew<vtkImageAppend> sideBySide;
  sideBySide->SetAppendAxis(0);
  sideBySide->AddInputData(ours);
  sideBySide->AddInputData(theirs);
  sideBySide->Update();
  const bool written =
    Write(ours, outDir + "/vg_raycast.png") && Write(theirs, outDir + "/vtk_fixedpoint.png");
  return Write(sideBySide->GetOutput(), outDir + "/side_by_side.png") && written;
}
} // namespace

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

  const double sampleDistance = 0.5; // world units (mm): half the voxel spacing
  vtkNew<vtkVGRayCastMapper> ours;
  ours->SetInputConnection(reader->GetOutputPort());
  ours->SetSampleDistance(sampleDistance);
  vtkNew<vtkFixedPointVolumeRayCastMapper> theirs;
  theirs->SetInputConnection(reader->GetOutputPort());
  vgexample::FixSampleDistance(theirs, sampleDistance);

  vtkNew<vtkVolume> volume;
  volume->SetProperty(vgexample::HeadProperty());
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
  FrontCamera(renderer, volume);

  const int frames = 5;
  const double oursTime = vgexample::TimeFrames(window, frames)[frames / 2]; // median
  const double oursRayTime = ours->GetLastRenderTimeInSeconds();
  const vtkIdType oursSamples = ours->GetLastSampleCount();
  auto oursImage = vgexample::Capture(window);
  volume->SetMapper(theirs);
  const double theirsTime = vgexample::TimeFrames(window, frames)[frames / 2];
  auto theirsImage = vgexample::Capture(window);
  const vgexample::Difference d = vgexample::Compare(oursImage, theirsImage);
  const bool written = WriteImages(oursImage, theirsImage, outDir);

  std::printf("scene    %dx%d, composite, trilinear, sample distance %g mm, unshaded\n", size, size,
    sampleDistance);
  std::printf(
    "vtkVGRayCastMapper               %8.1f ms/frame (ray casting %.1f ms, %lld samples)\n",
    1e3 * oursTime, 1e3 * oursRayTime, static_cast<long long>(oursSamples));
  std::printf("vtkFixedPointVolumeRayCastMapper %8.1f ms/frame\n", 1e3 * theirsTime);
  std::printf("time ratio ours/VTK              %8.2f\n", oursTime / theirsTime);
  std::printf("difference over %lld covered pixels: mean %.2f/255, RMS %.2f/255, max %.0f/255\n",
    static_cast<long long>(d.Covered), d.Mean, d.RMS, d.Max);
  std::printf("wrote    %s/vg_raycast.png, %s/vtk_fixedpoint.png, %s/side_by_side.png\n",
    outDir.c_str(), outDir.c_str(), outDir.c_str());
  return (written && d.Covered > 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}
