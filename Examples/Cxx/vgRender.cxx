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

#include "vtkVGRayCastMapper.h"
#include "vtkVGSplatMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkInformation.h"
#include "vtkLogger.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLImageDataReader.h"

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
using vgrender::Options;

/**
 * @class vgCapturedOutputWindow
 * @brief Collects VTK's error and warning messages instead of printing them, so that the
 * program can report the first error as one line of its own.
 */
class vgCapturedOutputWindow : public vtkOutputWindow
{
public:
  static vgCapturedOutputWindow* New();
  vtkTypeMacro(vgCapturedOutputWindow, vtkOutputWindow);

  void DisplayErrorText(const char* text) override
  {
    this->Record(text, this->Errors);
  }
  void DisplayWarningText(const char* text) override
  {
    this->Record(text, this->Warnings);
  }
  void DisplayGenericWarningText(const char* text) override
  {
    this->Record(text, this->Warnings);
  }
  void DisplayText(const char*) override {}
  void DisplayDebugText(const char*) override {}

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

protected:
  vgCapturedOutputWindow() = default;

private:
  vgCapturedOutputWindow(const vgCapturedOutputWindow&) = delete;
  void operator=(const vgCapturedOutputWindow&) = delete;

  // VTK's text is "ERROR: In FILE, line N\nvtkClass (0x...): message\n\n": keep
  // "vtkClass: message" on one line.
  static void Record(const char* text, std::vector<std::string>& into)
  {
    std::string message = text ? text : "";
    if (message.compare(0, 3, "In ") == 0 || message.find(": In ") != std::string::npos)
    {
      const auto newline = message.find('\n');
      message = newline == std::string::npos ? message : message.substr(newline + 1);
    }
    const auto open = message.find(" (0x");
    const auto close = message.find("): ");
    if (open != std::string::npos && close != std::string::npos && open < close)
    {
      message = message.substr(0, open) + message.substr(close + 1);
    }
    into.push_back(vgrender::OneLine(message));
  }
};
vtkStandardNewMacro(vgCapturedOutputWindow);

vgCapturedOutputWindow* Captured()
{
  return static_cast<vgCapturedOutputWindow*>(vtkOutputWindow::GetInstance());
}

/// The first VTK error since `since` errors were recorded, or `fallback` if there is none.
std::string FirstErrorSince(size_t since, const std::string& fallback)
{
  const auto& errors = Captured()->Errors;
  return errors.size() > since ? errors[since] : fallback;
}

std::string Lowercase(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Size of a regular file in bytes, or -1.
double FileBytes(const std::string& fileName)
{
  struct stat info;
  return stat(fileName.c_str(), &info) == 0 && S_ISREG(info.st_mode)
    ? static_cast<double>(info.st_size)
    : -1.0;
}

/// The physical memory of this machine in bytes (0 if unknown).
double PhysicalMemoryBytes()
{
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGESIZE);
  return pages > 0 && pageSize > 0 ? static_cast<double>(pages) * static_cast<double>(pageSize)
                                   : 0.0;
}

/**
 * Where a header says its voxels are and how they are stored: the file holding them (empty
 * when unknown, e.g. a list of slice files) and how many file bytes one voxel byte needs at
 * least (1 raw; 1/1032, deflate's largest ratio, compressed; 0.5 for text, which needs at
 * least "v " per value of one byte).
 */
struct VoxelStorage
{
  std::string DataFile;
  double MinimumFileBytesPerByte = 1.0;
};

std::string Trim(const std::string& s)
{
  const auto first = s.find_first_not_of(" \t\r");
  const auto last = s.find_last_not_of(" \t\r");
  return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

/// Reads the text header of a MetaImage or NRRD file (at most its first 64 KiB) for
/// VoxelStorage; a NIfTI file is one header and its voxels, deflated when it ends in .gz.
VoxelStorage StorageOf(const std::string& fileName, const std::string& format)
{
  constexpr double deflateRatio = 1.0 / 1032.0;
  VoxelStorage storage;
  storage.DataFile = fileName;
  if (format == "NIfTI")
  {
    storage.MinimumFileBytesPerByte = EndsWith(Lowercase(fileName), ".gz") ? deflateRatio : 1.0;
    return storage;
  }
  FILE* file = std::fopen(fileName.c_str(), "rb");
  if (!file)
  {
    return storage;
  }
  std::string header(65536, '\0');
  header.resize(std::fread(&header[0], 1, header.size(), file));
  std::fclose(file);
  const std::string directory =
    fileName.find('/') == std::string::npos ? "" : fileName.substr(0, fileName.rfind('/') + 1);
  size_t start = 0;
  while (start < header.size())
  {
    size_t end = header.find('\n', start);
    end = end == std::string::npos ? header.size() : end;
    const std::string line = header.substr(start, end - start);
    start = end + 1;
    const auto separator = line.find(format == "MetaImage" ? '=' : ':');
    if (format == "NRRD" && Trim(line).empty())
    {
      break; // the end of a NRRD header
    }
    if (separator == std::string::npos)
    {
      continue;
    }
    const std::string key = Lowercase(Trim(line.substr(0, separator)));
    std::string value = Trim(line.substr(separator + 1));
    if (format == "NRRD" && !value.empty() && value[0] == '=')
    {
      continue; // "key:=value" is a key/value pair, not a field
    }
    const std::string lower = Lowercase(value);
    if (format == "MetaImage" && key == "compresseddata" && lower == "true")
    {
      storage.MinimumFileBytesPerByte = deflateRatio;
    }
    else if (format == "MetaImage" && key == "elementdatafile")
    {
      const bool local = lower == "local";
      const bool several = lower.find("list") == 0 || value.find('%') != std::string::npos ||
        value.find(' ') != std::string::npos;
      storage.DataFile = local ? fileName
        : several              ? std::string()
                               : (value[0] == '/' ? value : directory + value);
      break; // the last field of a MetaImage header
    }
    else if (format == "NRRD" && key == "encoding")
    {
      storage.MinimumFileBytesPerByte = lower == "raw"                              ? 1.0
        : (lower == "ascii" || lower == "text" || lower == "txt" || lower == "hex") ? 0.5
                                                                                    : deflateRatio;
    }
    else if (format == "NRRD" && (key == "data file" || key == "datafile"))
    {
      const bool several = lower.find("list") == 0 || value.find('%') != std::string::npos ||
        value.find(' ') != std::string::npos;
      storage.DataFile = several ? std::string() : (value[0] == '/' ? value : directory + value);
    }
  }
  return storage;
}

/**
 * The header's claim checked before anything is allocated: `reader` has read its header
 * (UpdateInformation). Refuses an empty or negative size, voxels that need more bytes than the
 * machine has, and voxels that need more than their file can hold (see VoxelStorage). Returns
 * false with `error` set.
 */
bool CheckClaimedSize(vtkImageReader2* reader, const std::string& fileName,
  const std::string& format, std::string& error)
{
  int extent[6];
  reader->GetDataExtent(extent);
  vtkInformation* info = reader->GetOutputInformation(0);
  if (info && info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  }
  double dims[3];
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = static_cast<double>(extent[2 * a + 1]) - static_cast<double>(extent[2 * a]) + 1.0;
  }
  std::ostringstream claim;
  claim << "the header claims " << dims[0] << " x " << dims[1] << " x " << dims[2] << " voxels";
  if (!(dims[0] >= 1 && dims[1] >= 1 && dims[2] >= 1))
  {
    error = "'" + fileName + "': " + claim.str() + "; every dimension must be positive";
    return false;
  }
  const int components = std::max(reader->GetNumberOfScalarComponents(), 1);
  const int typeSize = vtkDataArray::GetDataTypeSize(reader->GetDataScalarType());
  const double bytes =
    dims[0] * dims[1] * dims[2] * components * static_cast<double>(std::max(typeSize, 1));
  claim << " of " << components * std::max(typeSize, 1) << " bytes (" << std::setprecision(3)
        << bytes / 1e9 << " GB)";
  const double memory = PhysicalMemoryBytes();
  if (memory > 0 && bytes > memory)
  {
    error = "'" + fileName + "': " + claim.str() + ", more than this machine's memory (" +
      std::to_string(static_cast<long long>(memory / 1e9)) + " GB)";
    return false;
  }
  const VoxelStorage storage = StorageOf(fileName, format);
  const double fileBytes = storage.DataFile.empty() ? -1.0 : FileBytes(storage.DataFile);
  if (fileBytes >= 0 && bytes * storage.MinimumFileBytesPerByte > fileBytes)
  {
    std::ostringstream text;
    text << "'" << fileName << "': " << claim.str() << ", more than "
         << (storage.DataFile == fileName ? "the file" : "'" + storage.DataFile + "'") << " ("
         << static_cast<long long>(fileBytes) << " bytes"
         << (storage.MinimumFileBytesPerByte < 1 ? ", compressed or text" : "") << ") can hold";
    error = text.str();
    return false;
  }
  return true;
}

/// The format name of .vti files in the messages.
const char* const VTIFormat = "VTK XML image (.vti)";

/// The reader and format name of fileName's extension (case-insensitive), after the reader's
/// CanReadFile accepted the file; false with `error` set otherwise.
bool OpenReader(const std::string& fileName, vtkSmartPointer<vtkImageReader2>& imageReader,
  vtkSmartPointer<vtkAlgorithm>& reader, std::string& format, std::string& error)
{
  struct stat info;
  if (stat(fileName.c_str(), &info) != 0)
  {
    error = "cannot open '" + fileName + "': no such file";
    return false;
  }
  if (!S_ISREG(info.st_mode))
  {
    error = "'" + fileName + "' is not a regular file";
    return false;
  }
  const std::string name = Lowercase(fileName);
  auto is = [&](const char* a, const char* b)
  {
    return EndsWith(name, a) || EndsWith(name, b);
  };
  bool canRead = false;
  if (is(".nii", ".nii.gz") || is(".mha", ".mhd") || is(".nrrd", ".nhdr"))
  {
    if (is(".nii", ".nii.gz"))
    {
      imageReader = vtkSmartPointer<vtkNIFTIImageReader>::New();
      format = "NIfTI";
    }
    else if (is(".mha", ".mhd"))
    {
      imageReader = vtkSmartPointer<vtkMetaImageReader>::New();
      format = "MetaImage";
    }
    else
    {
      imageReader = vtkSmartPointer<vtkNrrdReader>::New();
      format = "NRRD";
    }
    canRead = imageReader->CanReadFile(fileName.c_str()) != 0;
    imageReader->SetFileName(fileName.c_str());
    reader = imageReader;
  }
  else if (EndsWith(name, ".vti"))
  {
    auto r = vtkSmartPointer<vtkXMLImageDataReader>::New();
    canRead = r->CanReadFile(fileName.c_str()) != 0;
    r->SetFileName(fileName.c_str());
    reader = r;
    format = VTIFormat;
  }
  else
  {
    error = "'" + fileName +
      "': unknown volume format (expected .nii, .nii.gz, .mha, .mhd, .vti, .nrrd or .nhdr)";
    return false;
  }
  if (!canRead)
  {
    error = "'" + fileName + "' is not a readable " + format + " file";
    return false;
  }
  return true;
}

/// Runs the reader: its header first and the size it claims (CheckClaimedSize) where it has
/// one, then the voxels. Any error or warning while reading is a failed read.
bool RunReader(vtkImageReader2* imageReader, vtkAlgorithm* reader, const std::string& fileName,
  const std::string& format, vtkSmartPointer<vtkImageData>& volume, std::string& error)
{
  // vtkImageReader2's readers (NRRD, MetaImage) report a short read of the voxels only as a
  // warning and hand out a volume with unread slices; so any warning while reading is a failed
  // read here, never a silently wrong picture.
  const size_t errorsBefore = Captured()->Errors.size();
  const size_t warningsBefore = Captured()->Warnings.size();
  if (imageReader)
  {
    imageReader->UpdateInformation();
    if (Captured()->Errors.size() > errorsBefore || imageReader->GetErrorCode() != 0)
    {
      error = "'" + fileName + "': " + FirstErrorSince(errorsBefore, "cannot read the header");
      return false;
    }
    if (!CheckClaimedSize(imageReader, fileName, format, error))
    {
      return false;
    }
  }
  reader->Update();
  volume = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  if (Captured()->Errors.size() > errorsBefore || reader->GetErrorCode() != 0 || !volume)
  {
    error = "'" + fileName + "': " + FirstErrorSince(errorsBefore, "the reader failed");
    if (format == VTIFormat && error.find("vtkXMLDataParser") != std::string::npos)
    {
      // Debian 12's expat (reparse-deferral backport) stops VTK 9.2's parser at an appended
      // data block; VTK 9.3.1 fixed it.
      error += " (an appended-data .vti trips a VTK 9.2 / expat bug: save it with inline "
               "binary data, vtkXMLImageDataWriter::SetDataModeToBinary)";
    }
    return false;
  }
  if (Captured()->Warnings.size() > warningsBefore)
  {
    error = "'" + fileName + "': " + Captured()->Warnings[warningsBefore];
    return false;
  }
  return true;
}

/// What vg render renders: point scalars, at least 2 samples per axis, one component, some
/// finite value, a positive spacing.
bool CheckVolume(vtkImageData* volume, const std::string& fileName, std::string& error)
{
  int dims[3];
  volume->GetDimensions(dims);
  vtkDataArray* scalars = volume->GetPointData()->GetScalars();
  if (!scalars || volume->GetNumberOfPoints() == 0)
  {
    error = "'" + fileName + "' holds no point scalars";
    return false;
  }
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    error = "'" + fileName + "' is " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
      " x " + std::to_string(dims[2]) + ": a volume needs at least 2 samples along each axis";
    return false;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    error = "'" + fileName + "' has " + std::to_string(scalars->GetNumberOfComponents()) +
      " components per voxel; vg render renders single-component scalars";
    return false;
  }
  // The transfer functions are placed on the finite range: NaN and ±Inf voxels render empty.
  double range[2];
  scalars->GetFiniteRange(range, 0);
  if (!(range[0] <= range[1]) || !std::isfinite(range[0]) || !std::isfinite(range[1]))
  {
    error = "'" + fileName + "' has no finite scalar values";
    return false;
  }
  const double* spacing = volume->GetSpacing();
  if (!(spacing[0] > 0 && spacing[1] > 0 && spacing[2] > 0))
  {
    error = "'" + fileName + "' has a non-positive voxel spacing";
    return false;
  }
  return true;
}

/**
 * Reads `fileName` with the reader its extension names, after that reader's CanReadFile
 * accepts it and the size its header claims fits the file and the machine (CheckClaimedSize),
 * and checks that the result is a volume of single-component scalars.
 */
bool ReadVolume(
  const std::string& fileName, vtkSmartPointer<vtkImageData>& volume, std::string& error)
{
  vtkSmartPointer<vtkImageReader2> imageReader;
  vtkSmartPointer<vtkAlgorithm> reader;
  std::string format;
  return OpenReader(fileName, imageReader, reader, format, error) &&
    RunReader(imageReader, reader, fileName, format, volume, error) &&
    CheckVolume(volume, fileName, error);
}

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
  vtkNew<vgCapturedOutputWindow> output;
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
