#include "vgRenderVolume.h"

#include "vtkDataArray.h"
#include "vtkImageReader2.h"
#include "vtkInformation.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLImageDataReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace vgrender
{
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

namespace
{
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
} // namespace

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
} // namespace vgrender
