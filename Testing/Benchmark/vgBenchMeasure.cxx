#include "vgBenchMeasure.h"

#include "vgExampleUtilities.h" // TimeFrames

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkVGImageMetrics.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace vgbench
{
namespace
{
// Memory: Linux keeps the peak resident set (VmHWM); writing 5 to clear_refs resets it, so the
// peak of one configuration's frames can be read on its own.
double ReadStatusMB(const char* key)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind(key, 0) == 0)
    {
      return std::atof(line.c_str() + std::strlen(key)) / 1024.0;
    }
  }
  return 0;
}

void ResetPeakMemory()
{
  std::ofstream("/proc/self/clear_refs") << "5";
}
} // namespace

std::string Digest(vtkImageData* image)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    return "-";
  }
  const auto* bytes = static_cast<const unsigned char*>(scalars->GetVoidPointer(0));
  const std::size_t n = static_cast<std::size_t>(scalars->GetNumberOfValues()) *
    static_cast<std::size_t>(scalars->GetDataTypeSize());
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < n; ++i)
  {
    h = (h ^ bytes[i]) * 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(h));
  return text;
}

double Median(std::vector<double> x)
{
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}

std::string Format(const char* format, double v)
{
  char text[64];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}

std::string FileKey(std::string name)
{
  std::replace_if(
    name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); },
    '_');
  return name;
}

double SmallestSpacing(vtkImageData* image)
{
  const double* s = image->GetSpacing();
  return std::min({ std::abs(s[0]), std::abs(s[1]), std::abs(s[2]) });
}

void Time(Row& row, vtkRenderWindow* window, int frames)
{
  const double before = ReadStatusMB("VmRSS:");
  ResetPeakMemory();
  const std::vector<double> t = vgexample::TimeFrames(window, frames);
  row.PeakMB = std::max(0.0, ReadStatusMB("VmHWM:") - before);
  row.MedianMs = 1e3 * Median(t);
  row.MinMs = 1e3 * t.front();
  row.Frames = frames;
}

void Measure(Row& row, vtkVGImageMetrics* metrics, vtkImageData* reference, vtkImageData* image)
{
  metrics->Compare(reference, image);
  row.RMSE = metrics->GetRMSE();
  row.PSNR = metrics->GetPSNR();
  row.MaxAbs = metrics->GetMaxAbsError();
  row.Over1 = metrics->GetFractionOver1();
  row.Over4 = metrics->GetFractionOver4();
  row.SSIM = metrics->GetSSIM();
  row.WindowDigest = Digest(image);
}

void MeasureFloat(
  Row& row, vtkVGImageMetrics* metrics, vtkImageData* reference, vtkImageData* image)
{
  metrics->Compare(reference, image);
  row.FloatRMSE = metrics->GetRMSE();
  row.FloatPSNR = metrics->GetPSNR();
  row.FloatMaxAbs = metrics->GetMaxAbsError();
  row.FloatDigest = Digest(image);
}
} // namespace vgbench
