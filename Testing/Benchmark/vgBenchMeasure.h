/**
 * @file vgBenchMeasure.h
 * @brief How vgBench measures one configuration: frame times and peak memory, the window's
 * error and RenderToImage's float error, measured the same way for every mapper, and the image
 * digests that prove two builds' images bit-identical.
 */
#ifndef vgBenchMeasure_h
#define vgBenchMeasure_h

#include "vgBenchResults.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkRenderWindow;
class vtkVGImageMetrics;

namespace vgbench
{
/// FNV-1a 64-bit hash of the point scalars' bytes, in hex ("-" without scalars; not
/// cryptographic: it only tells two runs' images apart).
std::string Digest(vtkImageData* image);

/// The median of x (the upper one of an even count; the bench's counts are odd).
double Median(std::vector<double> x);

/// printf of one number.
std::string Format(const char* format, double v);

/// `name` with every character but letters and digits replaced by '_' (for file names).
std::string FileKey(std::string name);

/// The smallest absolute spacing of the image: the unit of the sample distances swept.
double SmallestSpacing(vtkImageData* image);

/// Renders `frames` frames after a warm-up and sets the row's median and minimum frame time and
/// the peak memory above the resident set before them.
void Time(Row& row, vtkRenderWindow* window, int frames);

/// The window's error: `image` (an 8-bit capture) against the 8-bit reference.
void Measure(Row& row, vtkVGImageMetrics* metrics, vtkImageData* reference, vtkImageData* image);

/// The float error of our RenderToImage `image` against the float reference.
void MeasureFloat(
  Row& row, vtkVGImageMetrics* metrics, vtkImageData* reference, vtkImageData* image);
} // namespace vgbench

#endif
