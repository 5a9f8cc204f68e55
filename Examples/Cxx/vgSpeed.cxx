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
#include "vgVTKMappers.h" // FixSampleDistance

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

/// The scene's property: the head's (vgexample::HeadProperty) or the Marschner-Lobb one
/// (vgexample::MarschnerLobbProperty) with opacity per 0.05 world units (for 320³ in [-1, 1]³).
vtkSmartPointer<vtkVolumeProperty> SceneProperty(bool head, bool shade)
{
  vtkSmartPointer<vtkVolumeProperty> property =
    head ? vgexample::HeadProperty() : vgexample::MarschnerLobbProperty(true);
  if (!head)
  {
    property->SetScalarOpacityUnitDistance(0.05);
  }
  property->SetShade(shade);
  return property;
}

struct Scene
{
  std::string Name;
  vtkImageData* Data;
  bool Shade;
  int Blend;
  double SampleDistance;
};

/// Times our ray caster, then the fixed-point mapper (and the GPU one with `gpu`) on the scene
/// and prints each one's times, ratio to ours and RMS difference from our image.
void TimeScene(const Scene& scene, bool head, bool gpu, int frames, vtkRenderer* renderer,
  vtkRenderWindow* window)
{
  vtkNew<vtkVGRayCastMapper> ours;
  ours->SetInputData(scene.Data);
  ours->SetSampleDistance(scene.SampleDistance);
  vtkNew<vtkFixedPointVolumeRayCastMapper> fixed;
  fixed->SetInputData(scene.Data);
  vgexample::FixSampleDistance(fixed, scene.SampleDistance);
  vtkNew<vtkGPUVolumeRayCastMapper> gpuMapper;
  gpuMapper->SetInputData(scene.Data);
  vgexample::FixSampleDistance(gpuMapper, scene.SampleDistance);
  vtkVolumeMapper* mappers[3] = { ours, fixed, gpuMapper };
  for (vtkVolumeMapper* m : mappers)
  {
    m->SetBlendMode(scene.Blend);
  }
  vtkNew<vtkVolume> volume;
  volume->SetProperty(SceneProperty(head, scene.Shade));
  renderer->RemoveAllViewProps();
  renderer->AddVolume(volume);
  volume->SetMapper(ours);
  vgexample::BenchCamera(renderer, volume, false);

  const Timing oursTime = TimeFrames(window, frames);
  auto oursImage = vgexample::Capture(window);
  std::printf("%-24s %-14s %12.1f %12.1f %10s %12s\n", scene.Name.c_str(), "vtkVG",
    1e3 * oursTime.Median, 1e3 * oursTime.Minimum, "", "");
  for (int k = 1; k < (gpu ? 3 : 2); ++k)
  {
    volume->SetMapper(mappers[k]);
    const Timing t = TimeFrames(window, frames);
    auto image = vgexample::Capture(window);
    std::printf("%-24s %-14s %12.1f %12.1f %10.2f %12.2f\n", scene.Name.c_str(),
      k == 1 ? "FixedPoint" : "GPU(llvmpipe)", 1e3 * t.Median, 1e3 * t.Minimum,
      oursTime.Median / t.Median, vgexample::Compare(oursImage, image).RMS);
  }
  std::fflush(stdout);
}
} // namespace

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
  const int n = quick ? 160 : 320;
  big->SetDimensions(n, n, n);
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

  const Scene scenes[] = {
    { "ch2 composite", reader->GetOutput(), false, vtkVolumeMapper::COMPOSITE_BLEND, 0.5 },
    { "ch2 composite shaded", reader->GetOutput(), true, vtkVolumeMapper::COMPOSITE_BLEND, 0.5 },
    { "ch2 MIP", reader->GetOutput(), false, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, 0.5 },
    { "ML" + std::to_string(n) + " composite", big->GetOutput(), false,
      vtkVolumeMapper::COMPOSITE_BLEND, 1.0 / n },
    { "ML" + std::to_string(n) + " MIP", big->GetOutput(), false,
      vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, 1.0 / n },
  };
  for (const Scene& scene : scenes)
  {
    TimeScene(scene, scene.Data == reader->GetOutput(), gpu, frames, renderer, window);
  }
  return 0;
}
