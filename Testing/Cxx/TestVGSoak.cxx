// Guards against what only shows after many frames in one process: memory that grows with
// every frame, resize or release of graphics resources (a leak in the mappers' per-frame
// buffers, tables, display textures or caches), errors that appear late, and state that a long
// run of changes leaves stale (the last window image must equal what a fresh mapper shows for
// the same volume, property and camera).
//
// usage: TestVGSoak [FRAMES] (default 10000). Frames cycle through random camera moves and
// projections, transfer functions, blend modes and mapper settings; every 37th frame resizes
// the window (48 … 96 pixels a side), every 101st releases the graphics resources, and runs of
// frames go to the splatter instead of the ray caster. Resident memory (VmRSS) is read after
// the warm-up (a tenth of the frames, at least 200) and at the end.
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVGRayCastMapper.h"
#include "vtkVGSplatMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "vgTestCompare.h"
#include "vgTestScenes.h"
#include "vgTestUtilities.h"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

namespace
{

/// Resident memory of this process in KiB (VmRSS in /proc/self/status), -1 if unknown.
long ResidentKiB()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind("VmRSS:", 0) == 0)
    {
      return std::atol(line.c_str() + 6);
    }
  }
  return -1;
}

/// A random transfer function over [0, 1] (Marschner–Lobb's range): 2 … 5 nodes.
void RandomTransferFunction(std::mt19937& rng, vtkVolumeProperty* property)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  vtkColorTransferFunction* color = property->GetRGBTransferFunction();
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
  color->RemoveAllPoints();
  opacity->RemoveAllPoints();
  const int nodes = 2 + static_cast<int>(rng() % 4);
  for (int k = 0; k < nodes; ++k)
  {
    const double x = k / double(nodes - 1);
    color->AddRGBPoint(x, unit(rng), unit(rng), unit(rng));
    opacity->AddPoint(x, unit(rng) < 0.3 ? 0.0 : unit(rng));
  }
  property->SetScalarOpacityUnitDistance(0.05 + unit(rng));
  property->SetInterpolationType(rng() % 4 ? VTK_LINEAR_INTERPOLATION : VTK_NEAREST_INTERPOLATION);
  property->SetShade(rng() % 3 == 0);
  property->GetIsoSurfaceValues()->SetNumberOfContours(1);
  property->GetIsoSurfaceValues()->SetValue(0, 0.2 + 0.6 * unit(rng));
}

void RandomCamera(std::mt19937& rng, vtkRenderer* renderer)
{
  std::uniform_real_distribution<double> angle(-60.0, 60.0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->Azimuth(angle(rng));
  camera->Elevation(angle(rng) / 2);
  camera->OrthogonalizeViewUp();
  if (rng() % 8 == 0)
  {
    camera->SetParallelProjection(!camera->GetParallelProjection());
  }
  if (rng() % 4 == 0)
  {
    renderer->ResetCamera();
    camera->Zoom(0.7 + 0.8 * std::uniform_real_distribution<double>(0, 1)(rng));
  }
  renderer->ResetCameraClippingRange();
}

const int RayCastModes[] = { vtkVolumeMapper::COMPOSITE_BLEND,
  vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, vtkVolumeMapper::MINIMUM_INTENSITY_BLEND,
  vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, vtkVolumeMapper::ADDITIVE_BLEND,
  vtkVolumeMapper::ISOSURFACE_BLEND };
const int SplatModes[] = { vtkVolumeMapper::COMPOSITE_BLEND,
  vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, vtkVolumeMapper::AVERAGE_INTENSITY_BLEND,
  vtkVolumeMapper::ADDITIVE_BLEND };

void RandomRayCastSettings(std::mt19937& rng, vtkVGRayCastMapper* mapper)
{
  mapper->SetBlendMode(RayCastModes[rng() % 6]);
  mapper->SetSampleDistance(rng() % 2 ? 0.0 : 0.02 + 0.08 * (rng() % 100) / 100.0);
  mapper->SetEarlyRayTerminationOpacity(rng() % 2 ? 1.0 : 0.95);
  mapper->SetSpaceLeaping(rng() % 4 != 0);
  mapper->SetClassifyBeforeInterpolation(rng() % 4 == 0);
  mapper->SetExactExtremum(rng() % 2 == 0);
  if (rng() % 2)
  {
    mapper->SetOpacityModelToExact();
  }
  else
  {
    mapper->SetOpacityModelToTaylor();
  }
}

void RandomSplatSettings(std::mt19937& rng, vtkVGSplatMapper* mapper)
{
  mapper->SetBlendMode(SplatModes[rng() % 4]);
  switch (rng() % 3)
  {
    case 0:
      mapper->SetSplatModeToEWA();
      break;
    case 1:
      mapper->SetSplatModeToAxisAlignedSheets();
      break;
    default:
      mapper->SetSplatModeToImageAlignedSheets();
      break;
  }
  mapper->SetKernelRadius(1.5 + (rng() % 4) * 0.5);
}

/// Copies every setting this test changes from one mapper to a fresh one.
void CopySettings(vtkVGRayCastMapper* from, vtkVGRayCastMapper* to)
{
  to->SetBlendMode(from->GetBlendMode());
  to->SetSampleDistance(from->GetSampleDistance());
  to->SetEarlyRayTerminationOpacity(from->GetEarlyRayTerminationOpacity());
  to->SetSpaceLeaping(from->GetSpaceLeaping());
  to->SetClassifyBeforeInterpolation(from->GetClassifyBeforeInterpolation());
  to->SetExactExtremum(from->GetExactExtremum());
  to->SetOpacityModel(from->GetOpacityModel());
}

} // namespace

int TestVGSoak(int argc, char* argv[])
{
  const int frames = argc > 1 ? std::max(2, std::atoi(argv[1])) : 10000;
  const int warmup = std::min(frames - 1, std::max(200, frames / 10));

  auto source = vgtest::MarschnerLobbSource(20);
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetAmbient(0.3);
  property->SetDiffuse(0.6);
  property->SetSpecular(0.2);

  vtkNew<vtkVGRayCastMapper> rayCaster;
  vtkNew<vtkVGSplatMapper> splatter;
  rayCaster->SetInputConnection(source->GetOutputPort());
  splatter->SetInputConnection(source->GetOutputPort());
  rayCaster->SetNumberOfThreads(2);
  splatter->SetNumberOfThreads(2);
  vtkNew<vgtest::MessageObserver> messages;
  for (vtkObject* o : { static_cast<vtkObject*>(rayCaster), static_cast<vtkObject*>(splatter) })
  {
    o->AddObserver(vtkCommand::ErrorEvent, messages);
    o->AddObserver(vtkCommand::WarningEvent, messages);
  }
  auto volume = vgtest::MakeVolume(rayCaster, property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  auto window = vgtest::OffscreenWindow(renderer, 64, 64);
  window->AddObserver(vtkCommand::ErrorEvent, messages);
  renderer->AddObserver(vtkCommand::ErrorEvent, messages);

  std::mt19937 rng(23);
  RandomTransferFunction(rng, property);
  renderer->ResetCamera();
  long rssWarm = -1;
  bool splatting = false;
  for (int frame = 0; frame < frames; ++frame)
  {
    // Runs of a few frames per mapper: each switch exercises the other mapper's caches.
    if (frame % 17 == 0)
    {
      splatting = rng() % 4 == 0;
      volume->SetMapper(splatting ? static_cast<vtkVolumeMapper*>(splatter)
                                  : static_cast<vtkVolumeMapper*>(rayCaster));
    }
    switch (rng() % 4)
    {
      case 0:
        RandomTransferFunction(rng, property);
        break;
      case 1:
        if (splatting)
        {
          RandomSplatSettings(rng, splatter);
        }
        else
        {
          RandomRayCastSettings(rng, rayCaster);
        }
        break;
      default:
        RandomCamera(rng, renderer);
        break;
    }
    if (frame % 37 == 0)
    {
      window->SetSize(48 + static_cast<int>(rng() % 49), 48 + static_cast<int>(rng() % 49));
    }
    if (frame % 101 == 0)
    {
      rayCaster->ReleaseGraphicsResources(window);
      splatter->ReleaseGraphicsResources(window);
    }
    window->Render();
    if (frame == warmup)
    {
      rssWarm = ResidentKiB();
    }
  }
  // The last frame on the ray caster, so the fresh render below compares like with like.
  volume->SetMapper(rayCaster);
  RandomRayCastSettings(rng, rayCaster);
  window->Render();
  const long rssEnd = ResidentKiB();
  auto last = vgtest::Capture(window);

  // A fresh mapper, volume, renderer and window of the same size, for the same state.
  vtkNew<vtkVGRayCastMapper> fresh;
  fresh->SetInputConnection(source->GetOutputPort());
  CopySettings(rayCaster, fresh);
  vtkNew<vtkVolume> freshVolume;
  freshVolume->SetMapper(fresh);
  freshVolume->SetProperty(property);
  vtkNew<vtkRenderer> freshRenderer;
  freshRenderer->AddVolume(freshVolume);
  freshRenderer->GetActiveCamera()->DeepCopy(renderer->GetActiveCamera());
  const int* size = window->GetSize();
  auto freshWindow = vgtest::OffscreenWindow(freshRenderer, size[0], size[1]);
  freshWindow->Render();
  auto reference = vgtest::Capture(freshWindow);

  int worst = 0;
  vtkUnsignedCharArray* a = vtkUnsignedCharArray::SafeDownCast(last->GetPointData()->GetScalars());
  vtkUnsignedCharArray* b =
    vtkUnsignedCharArray::SafeDownCast(reference->GetPointData()->GetScalars());
  bool ok = a && b && a->GetNumberOfValues() == b->GetNumberOfValues();
  for (vtkIdType k = 0; ok && k < a->GetNumberOfValues(); ++k)
  {
    worst = std::max(worst, std::abs(int(a->GetValue(k)) - int(b->GetValue(k))));
  }
  // The bound on growth after the warm-up: 8 MiB. The frames' own buffers are at most a
  // 96 x 96 float image and its tables (well under 1 MiB); what the allocator and the OpenGL
  // driver keep for reuse moves by a few MiB; a leak of a kilobyte per frame over 10000 frames
  // passes it.
  const long growth = rssEnd - rssWarm;
  std::cout << "frames " << frames << ", VmRSS after warm-up (frame " << warmup << ") " << rssWarm
            << " KiB, at the end " << rssEnd << " KiB, growth " << growth << " KiB; errors "
            << messages->Errors << ", warnings " << messages->Warnings
            << "; last image vs fresh render: max difference " << worst << "/255\n";
  if (!ok)
  {
    std::cerr << "captures differ in size\n";
    return EXIT_FAILURE;
  }
  if (messages->Errors > 0)
  {
    std::cerr << "errors:\n" << messages->AllErrors;
    return EXIT_FAILURE;
  }
  if (rssWarm < 0 || growth > 8 * 1024)
  {
    std::cerr << "resident memory grew by " << growth << " KiB after the warm-up\n";
    return EXIT_FAILURE;
  }
  if (worst > 1)
  {
    std::cerr << "the last image differs from a fresh render by " << worst << "/255\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

int main(int argc, char* argv[])
{
  return TestVGSoak(argc, argv);
}
