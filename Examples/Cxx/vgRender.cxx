// vgRender — the command-line renderer behind `./vg render VOLUME -o out.png [options]`.
//
// Reads a NIfTI, MetaImage, VTK XML image or NRRD volume, classifies it with a built-in or a
// ParaView-preset transfer function and renders it with vtkVGRayCastMapper::RenderToImage (or
// vtkVGSplatMapper's with --technique splat; no OpenGL, no window) into a PNG, printing what it
// read, the time and the sample count.
// Every failure — a missing or unreadable file, a file that is not a volume, a malformed preset,
// a bad option — ends in one line on stderr and a non-zero exit (vgRenderOptions.h lists the
// codes); VTK's own error output is captured so that it never reaches the user as a dump.
// `vgRender --help` prints the options.
#include "vgRenderOptions.h"
#include "vgRenderPresets.h"
#include "vgRenderVolume.h"

#include "vtkVGRayCastMapper.h"
#include "vtkVGSplatMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iomanip>
#include <mutex>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace
{
using vgrender::Captured;
using vgrender::EndsWith;
using vgrender::FirstErrorSince;
using vgrender::Lowercase;
using vgrender::Options;
using vgrender::ReadVolume;

/// What the program needs of a mapper, whichever technique it is.
struct Technique
{
  vtkSmartPointer<vtkVolumeMapper> Mapper;
  std::function<int(vtkRenderer*, vtkVolume*, int, int, vtkImageData*)> RenderToImage;
  std::function<double()> RenderSeconds;
  std::function<vtkIdType()> SampleCount;
};

template <class MapperT>
Technique Wrap(const Options& options)
{
  auto mapper = vtkSmartPointer<MapperT>::New();
  mapper->SetNumberOfThreads(options.Threads);
  Technique t;
  t.Mapper = mapper;
  t.RenderToImage = [mapper](vtkRenderer* ren, vtkVolume* vol, int w, int h, vtkImageData* out)
  {
    return mapper->RenderToImage(ren, vol, w, h, out);
  };
  t.RenderSeconds = [mapper]()
  {
    return mapper->GetLastRenderTimeInSeconds();
  };
  t.SampleCount = [mapper]()
  {
    return mapper->GetLastSampleCount();
  };
  return t;
}

/// The one place a technique name (validated by the option parser) becomes a mapper.
Technique CreateTechnique(const Options& options)
{
  if (options.Technique == "splat")
  {
    return Wrap<vtkVGSplatMapper>(options); // splats take no sample distance
  }
  Technique technique = Wrap<vtkVGRayCastMapper>(options);
  auto* rayCaster = vtkVGRayCastMapper::SafeDownCast(technique.Mapper);
  rayCaster->SetSampleDistance(options.SampleDistanceWorld);
  rayCaster->SetExactExtremum(options.ExactExtremum);
  rayCaster->SetExtremumRefinement(options.Refinement);
  return technique;
}

int BlendMode(const std::string& mode)
{
  if (mode == "mip")
  {
    return vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
  }
  if (mode == "minip")
  {
    return vtkVolumeMapper::MINIMUM_INTENSITY_BLEND;
  }
  if (mode == "average")
  {
    return vtkVolumeMapper::AVERAGE_INTENSITY_BLEND;
  }
  if (mode == "additive")
  {
    return vtkVolumeMapper::ADDITIVE_BLEND;
  }
  if (mode == "iso")
  {
    return vtkVolumeMapper::ISOSURFACE_BLEND;
  }
  return vtkVolumeMapper::COMPOSITE_BLEND;
}

/**
 * The camera: looking at the volume's centre along -y with +z up (the front of a RAS-oriented
 * head), at the distance where the bounding sphere just fits the 30° view (parallel: a
 * parallel scale of the sphere's radius), the way vtkRenderer::ResetCamera places it; then the
 * azimuth and elevation turn it about the centre and the zoom narrows the view.
 */
void PlaceCamera(vtkRenderer* renderer, const double bounds[6], const Options& options)
{
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double radius = 0.5 *
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double viewAngleDegrees = 30.0;
  const double distance = radius / std::sin(0.5 * viewAngleDegrees * M_PI / 180.0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0], centre[1] + distance, centre[2]);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(viewAngleDegrees);
  camera->SetParallelProjection(options.Parallel);
  camera->SetParallelScale(radius);
  camera->Azimuth(options.AzimuthDegrees);
  camera->Elevation(options.ElevationDegrees);
  camera->OrthogonalizeViewUp();
  camera->Zoom(options.Zoom);
  renderer->ResetCameraClippingRange(const_cast<double*>(bounds));
}

/// Premultiplied float RGBA over the background, rounded to 8-bit RGB.
vtkSmartPointer<vtkImageData> OverBackground(vtkImageData* rgba, const double background[3])
{
  int dims[3];
  rgba->GetDimensions(dims);
  auto* in = vtkFloatArray::SafeDownCast(rgba->GetPointData()->GetScalars());
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(in->GetNumberOfTuples());
  for (vtkIdType p = 0; p < in->GetNumberOfTuples(); ++p)
  {
    const float* c = in->GetPointer(4 * p);
    for (int k = 0; k < 3; ++k)
    {
      const double v = c[k] + (1.0 - c[3]) * background[k];
      rgb->SetValue(3 * p + k, static_cast<unsigned char>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5));
    }
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], 1);
  image->GetPointData()->SetScalars(rgb);
  return image;
}

/**
 * While it lives, prints the elapsed time to stderr once a second after the first, when stderr
 * is a terminal (the mapper's tile loop reports no progress of its own).
 */
class ProgressTicker
{
public:
  ProgressTicker()
  {
    if (!isatty(STDERR_FILENO))
    {
      return;
    }
    this->Thread = std::thread(
      [this]()
      {
        std::unique_lock<std::mutex> lock(this->Mutex);
        for (int seconds = 1; !this->Done; ++seconds)
        {
          if (this->Wake.wait_for(lock, std::chrono::seconds(1), [this] { return this->Done; }))
          {
            break;
          }
          std::fprintf(stderr, "\rrendering... %d s", seconds);
          this->Printed = true;
        }
        if (this->Printed)
        {
          std::fprintf(stderr, "\r\033[K");
        }
      });
  }
  ~ProgressTicker()
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Done = true;
    }
    this->Wake.notify_all();
    if (this->Thread.joinable())
    {
      this->Thread.join();
    }
  }

private:
  std::thread Thread;
  std::mutex Mutex;
  std::condition_variable Wake;
  bool Done = false;
  bool Printed = false;
};

int Fail(int code, const std::string& message)
{
  std::fprintf(stderr, "vg render: error: %s\n", message.c_str());
  return code;
}

/// The preset to render with: --preset (or the first of --tf's file, or "mri") among the
/// built-in presets or those of --tf. Returns null after a message; `filePresets` keeps --tf's.
const vgrender::Preset* ChoosePreset(
  const Options& options, std::vector<vgrender::Preset>& filePresets, int& exitCode)
{
  std::string error;
  const std::vector<vgrender::Preset>* presets = &vgrender::BuiltInPresets();
  if (!options.TransferFunctionFile.empty())
  {
    if (!vgrender::ReadPresets(options.TransferFunctionFile, filePresets, error))
    {
      exitCode = Fail(vgrender::ExitBadInput, error);
      return nullptr;
    }
    presets = &filePresets;
  }
  const std::string presetName = !options.Preset.empty() ? options.Preset
    : options.TransferFunctionFile.empty()               ? "mri"
                                                         : presets->front().Name;
  const vgrender::Preset* preset = vgrender::FindPreset(*presets, presetName, error);
  if (!preset)
  {
    exitCode = Fail(
      options.TransferFunctionFile.empty() ? vgrender::ExitUsage : vgrender::ExitBadInput, error);
  }
  return preset;
}

/// The volume property of the preset placed on the data `range` (or at its own positions, as
/// --tf-range says), opacity per smallest voxel spacing, shading and the iso value as asked.
vtkSmartPointer<vtkVolumeProperty> MakeProperty(const Options& options,
  const vgrender::Preset& preset, const double range[2], const double spacing[3])
{
  const vgrender::Preset::RangeType presetRange = options.TransferFunctionRange == "data"
    ? vgrender::Preset::DataRange
    : options.TransferFunctionRange == "preset" ? vgrender::Preset::PresetRange
                                                : preset.DefaultRange;
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  vgrender::ApplyPreset(preset, presetRange, range, color, opacity);
  std::printf("transfer  %s (%s), %s\n", preset.Name.c_str(),
    options.TransferFunctionFile.empty() ? "built-in" : options.TransferFunctionFile.c_str(),
    presetRange == vgrender::Preset::DataRange ? "positions rescaled onto the data range"
                                               : "positions used as scalar values");
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  // Opacities are per voxel: the unit distance is the smallest spacing.
  property->SetScalarOpacityUnitDistance(std::min({ spacing[0], spacing[1], spacing[2] }));
  property->SetInterpolationTypeToLinear();
  property->SetShade(options.Shade || options.Mode == "iso");
  if (options.Mode == "iso")
  {
    property->GetIsoSurfaceValues()->SetValue(0, options.IsoValue);
    if (!(opacity->GetValue(options.IsoValue) > 0.0))
    {
      std::fprintf(stderr,
        "vg render: warning: the transfer function's opacity at the iso value %g is 0: the "
        "surface is invisible\n",
        options.IsoValue);
    }
  }
  return property;
}

/// Renders the volume with the technique into `rgba` and prints what it took; false after a
/// message when the mapper refused.
bool RenderVolume(const Options& options, Technique& technique, vtkImageData* image,
  vtkVolumeProperty* property, vtkImageData* rgba)
{
  technique.Mapper->SetInputData(image);
  technique.Mapper->SetBlendMode(BlendMode(options.Mode));
  vtkNew<vtkVolume> volume;
  volume->SetMapper(technique.Mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  PlaceCamera(renderer, volume->GetBounds(), options);
  std::printf("render    %d x %d, %s, %s%s, %s\n", options.Width, options.Height,
    options.Technique.c_str(), options.Mode.c_str(), property->GetShade() ? " shaded" : "",
    options.Parallel ? "parallel projection" : "perspective");
  std::fflush(stdout);
  const size_t errorsBefore = Captured()->Errors.size();
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  int rendered = 0;
  {
    ProgressTicker ticker;
    rendered = technique.RenderToImage(renderer, volume, options.Width, options.Height, rgba);
  }
  timer->StopTimer();
  if (!rendered)
  {
    Fail(vgrender::ExitBadInput,
      "rendering failed: " + FirstErrorSince(errorsBefore, "the mapper gave no reason"));
    return false;
  }
  const vtkIdType samples = technique.SampleCount();
  const double seconds = technique.RenderSeconds();
  const bool splat = options.Technique == "splat";
  const char* unit = splat ? "splats" : "samples";
  std::printf("done      %.3f s (%s %.3f s), %lld %s, %.1f M %s/s\n", timer->GetElapsedTime(),
    splat ? "splatting" : "ray casting", seconds, static_cast<long long>(samples), unit,
    seconds > 0 ? 1e-6 * samples / seconds : 0.0, unit);
  return true;
}

/// Writes the image over the background as --output's PNG; false after a message.
bool WritePNG(const Options& options, vtkImageData* rgba)
{
  // Opened here first: vtkPNGWriter leaks its libpng structures when it cannot open the file,
  // and the system's reason is clearer than its message.
  if (FILE* probe = std::fopen(options.Output.c_str(), "wb"))
  {
    std::fclose(probe);
  }
  else
  {
    Fail(vgrender::ExitBadInput, "cannot write '" + options.Output + "': " + std::strerror(errno));
    return false;
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(OverBackground(rgba, options.Background));
  writer->SetFileName(options.Output.c_str());
  const size_t writeErrorsBefore = Captured()->Errors.size();
  writer->Write();
  if (writer->GetErrorCode() != 0 || Captured()->Errors.size() > writeErrorsBefore)
  {
    Fail(vgrender::ExitBadInput,
      "cannot write '" + options.Output +
        "': " + FirstErrorSince(writeErrorsBefore, "the PNG writer failed"));
    return false;
  }
  std::printf("wrote     %s\n", options.Output.c_str());
  return true;
}

int Run(const Options& options)
{
  if (!EndsWith(Lowercase(options.Output), ".png"))
  {
    return Fail(vgrender::ExitUsage, "-o must name a .png file, not '" + options.Output + "'");
  }
  Technique technique = CreateTechnique(options);
  // The transfer function first: a bad preset should not wait for a large volume to load.
  std::vector<vgrender::Preset> filePresets;
  int exitCode = vgrender::ExitSuccess;
  const vgrender::Preset* preset = ChoosePreset(options, filePresets, exitCode);
  if (!preset)
  {
    return exitCode;
  }
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  vtkSmartPointer<vtkImageData> image;
  std::string error;
  if (!ReadVolume(options.Input, image, error))
  {
    return Fail(vgrender::ExitBadInput, error);
  }
  timer->StopTimer();
  int dims[3];
  image->GetDimensions(dims);
  double range[2];
  image->GetPointData()->GetScalars()->GetFiniteRange(range, 0);
  const double* spacing = image->GetSpacing();
  std::printf("volume    %s: %d x %d x %d %s, spacing %g x %g x %g, range [%g, %g] (%.2f s)\n",
    options.Input.c_str(), dims[0], dims[1], dims[2], image->GetScalarTypeAsString(), spacing[0],
    spacing[1], spacing[2], range[0], range[1], timer->GetElapsedTime());
  auto property = MakeProperty(options, *preset, range, spacing);
  vtkNew<vtkImageData> rgba;
  if (!RenderVolume(options, technique, image, property, rgba) || !WritePNG(options, rgba))
  {
    return vgrender::ExitBadInput;
  }
  for (const std::string& warning : Captured()->Warnings)
  {
    std::fprintf(stderr, "vg render: warning: %s\n", warning.c_str());
  }
  return vgrender::ExitSuccess;
}

int Main(int argc, char* argv[])
{
  Options options;
  std::string error;
  if (!vgrender::ParseOptions(argc, argv, options, error))
  {
    return Fail(vgrender::ExitUsage, error);
  }
  if (options.Help)
  {
    std::fputs(vgrender::Usage(), stdout);
    return vgrender::ExitSuccess;
  }
  return Run(options);
}
} // namespace

int main(int argc, char* argv[])
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<vgrender::vgCapturedOutputWindow> output;
  vtkOutputWindow::SetInstance(output);
  // Whatever escapes a reader or a mapper (std::bad_alloc from a size no check foresaw) is one
  // error line too, never an abort.
  try
  {
    return Main(argc, argv);
  }
  catch (const std::bad_alloc&)
  {
    return Fail(vgrender::ExitBadInput, "out of memory");
  }
  catch (const std::exception& e)
  {
    return Fail(vgrender::ExitBadInput, std::string("unexpected failure: ") + e.what());
  }
  catch (...)
  {
    return Fail(vgrender::ExitBadInput, "unexpected failure");
  }
}
