// vgSpeed — the ray caster's speed against VTK's mappers, measured in one process and one run
// (these machines are shared: only ratios from the same run mean something). For each scene it
// renders the same vtkVolume, vtkVolumeProperty and camera with vtkVGRayCastMapper,
// vtkFixedPointVolumeRayCastMapper (auto-adjust off, same sample distance) and
// vtkGPUVolumeRayCastMapper (auto-adjust and jittering off), all in the one window, and prints
// the median and minimum of 7 frames after a warm-up, the ratio ours/VTK and the difference
// between the images. Scenes: ch2 (181×217×181 uchar MRI) composite unshaded, composite shaded
// and MIP; a 320³ float Marschner–Lobb volume composite and MIP; 512×512, perspective.
//
// usage: vgSpeed [--quick] [--no-gpu] [ch2.nii.gz]
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVGRayCastMapper.h"

#include "vgExampleUtilities.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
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
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace
{
struct Timing
{
  double Median = 0, Minimum = 0;
};

Timing TimeFrames(vtkRenderWindow* window, int frames)
{
  const std::vector<double> t = vgexample::TimeFrames(window, frames);
  return Timing{ t[t.size() / 2], t.front() };
}

// RMS per-channel difference (/255) over the pixels either image covers.
double RMS(vtkImageData* a, vtkImageData* b)
{
  auto* x = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* y = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  double sum2 = 0;
  vtkIdType n = 0;
  for (vtkIdType p = 0; p < x->GetNumberOfTuples(); ++p)
  {
    bool covered = false;
    for (int c = 0; c < 3; ++c)
    {
      covered = covered || x->GetValue(3 * p + c) > 2 || y->GetValue(3 * p + c) > 2;
    }
    if (!covered)
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      const double e = double(x->GetValue(3 * p + c)) - double(y->GetValue(3 * p + c));
      sum2 += e * e;
    }
    n += 3;
  }
  return n ? std::sqrt(sum2 / n) : 0.0;
}
}

int main(int argc, char* argv[])
{
  bool quick = false, gpu = true;
  std::string ch2 = "/usr/share/mricron/templates/ch2.nii.gz";
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--quick"))
    {
      quick = true;
    }
    else if (!std::strcmp(argv[i], "--no-gpu"))
    {
      gpu = false;
    }
    else
    {
      ch2 = argv[i];
    }
  }
  const int frames = quick ? 3 : 7;
  const int size = 512;

  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(ch2.c_str());
  reader->Update();
  vtkNew<vtkVGMarschnerLobbSource> big;
  big->SetDimensions(quick ? 160 : 320, quick ? 160 : 320, quick ? 160 : 320);
  big->Update();

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(size, size);
  window->SetMultiSamples(0);
  window->OffScreenRenderingOn();
  window->AddRenderer(renderer);

  std::printf("vgSpeed: %dx%d, %u hardware threads, median (min) of %d frames after a warm-up, "
              "build without -march=native (baseline x86-64 code path)\n",
    size, size, std::thread::hardware_concurrency(), frames);
  std::printf("%-24s %-14s %12s %12s %10s %12s\n", "scene", "mapper", "median ms", "min ms",
    "ours/VTK", "RMS vs ours");

  struct Scene
  {
    const char* Name;
    vtkImageData* Data;
    bool Shade;
    int Blend;
    double SampleDistance;
  };
  const Scene scenes[] = {
    { "ch2 composite", reader->GetOutput(), false, vtkVolumeMapper::COMPOSITE_BLEND, 0.5 },
    { "ch2 composite shaded", reader->GetOutput(), true, vtkVolumeMapper::COMPOSITE_BLEND, 0.5 },
    { "ch2 MIP", reader->GetOutput(), false, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, 0.5 },
    { "ML320 composite", big->GetOutput(), false, vtkVolumeMapper::COMPOSITE_BLEND, 1.0 / 320 },
    { "ML320 MIP", big->GetOutput(), false, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, 1.0 / 320 },
  };
  for (const Scene& scene : scenes)
  {
    const bool head = scene.Data == reader->GetOutput();
    vtkNew<vtkColorTransferFunction> color;
    vtkNew<vtkPiecewiseFunction> opacity;
    if (head)
    {
      color->AddRGBPoint(0, 0, 0, 0);
      color->AddRGBPoint(60, 0.55, 0.25, 0.15);
      color->AddRGBPoint(100, 0.9, 0.6, 0.45);
      color->AddRGBPoint(160, 1.0, 0.9, 0.8);
      color->AddRGBPoint(255, 1, 1, 1);
      opacity->AddPoint(0, 0);
      opacity->AddPoint(45, 0);
      opacity->AddPoint(90, 0.08);
      opacity->AddPoint(150, 0.5);
      opacity->AddPoint(255, 0.8);
    }
    else
    {
      color->AddRGBPoint(0.0, 0.1, 0.2, 1.0);
      color->AddRGBPoint(0.5, 1.0, 1.0, 1.0);
      color->AddRGBPoint(1.0, 1.0, 0.2, 0.1);
      opacity->AddPoint(0.0, 0.0);
      opacity->AddPoint(0.45, 0.0);
      opacity->AddPoint(0.9, 0.4);
      opacity->AddPoint(1.0, 0.4);
    }
    vtkNew<vtkVolumeProperty> property;
    property->SetColor(color);
    property->SetScalarOpacity(opacity);
    property->SetScalarOpacityUnitDistance(head ? 1.0 : 0.05);
    property->SetInterpolationTypeToLinear();
    property->SetShade(scene.Shade);

    vtkNew<vtkVGRayCastMapper> ours;
    ours->SetInputData(scene.Data);
    vtkNew<vtkFixedPointVolumeRayCastMapper> fixed;
    fixed->SetInputData(scene.Data);
    fixed->AutoAdjustSampleDistancesOff();
    fixed->LockSampleDistanceToInputSpacingOff();
    fixed->SetImageSampleDistance(1.0);
    vtkNew<vtkGPUVolumeRayCastMapper> gpuMapper;
    gpuMapper->SetInputData(scene.Data);
    gpuMapper->AutoAdjustSampleDistancesOff();
    gpuMapper->LockSampleDistanceToInputSpacingOff();
    gpuMapper->UseJitteringOff();
    vtkVolumeMapper* mappers[3] = { ours, fixed, gpuMapper };
    for (vtkVolumeMapper* m : mappers)
    {
      m->SetBlendMode(scene.Blend);
    }
    ours->SetSampleDistance(scene.SampleDistance);
    fixed->SetSampleDistance(scene.SampleDistance);
    gpuMapper->SetSampleDistance(scene.SampleDistance);

    vtkNew<vtkVolume> volume;
    volume->SetProperty(property);
    renderer->RemoveAllViewProps();
    renderer->AddVolume(volume);
    volume->SetMapper(ours);
    double b[6];
    volume->GetBounds(b);
    const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
    const double extent = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(c);
    camera->SetPosition(c[0], c[1] + 4.2 * extent, c[2]);
    camera->SetViewUp(0, 0, 1);
    camera->Azimuth(30);
    camera->Elevation(10);
    camera->SetViewAngle(20);
    renderer->ResetCameraClippingRange();

    const Timing oursTime = TimeFrames(window, frames);
    auto oursImage = vgexample::Capture(window);
    std::printf("%-24s %-14s %12.1f %12.1f %10s %12s\n", scene.Name, "vtkVG", 1e3 * oursTime.Median,
      1e3 * oursTime.Minimum, "", "");
    for (int k = 1; k < (gpu ? 3 : 2); ++k)
    {
      volume->SetMapper(mappers[k]);
      const Timing t = TimeFrames(window, frames);
      auto image = vgexample::Capture(window);
      std::printf("%-24s %-14s %12.1f %12.1f %10.2f %12.2f\n", scene.Name,
        k == 1 ? "FixedPoint" : "GPU(llvmpipe)", 1e3 * t.Median, 1e3 * t.Minimum,
        oursTime.Median / t.Median, RMS(oursImage, image));
    }
    std::fflush(stdout);
  }
  return 0;
}
