/**
 * @file vgTestUtilities.h
 * @brief Small helpers shared by the C++ tests: a scene builder, conversion of the mappers'
 * float premultiplied RGBA to 8-bit RGB, image comparison against committed baselines with
 * vtkTesting, and an observer that records vtkErrorMacro messages.
 */
#ifndef vgTestUtilities_h
#define vgTestUtilities_h

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkTesting.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace vgtest
{

/// Premultiplied float RGBA (the mappers' RenderToImage output) composited over black, rounded
/// to 8-bit RGB: what a window with a black background shows.
inline vtkSmartPointer<vtkImageData> ToRGB8(vtkImageData* rgba)
{
  auto out = vtkSmartPointer<vtkImageData>::New();
  int dims[3];
  rgba->GetDimensions(dims);
  out->SetDimensions(dims);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(rgba->GetNumberOfPoints());
  vtkFloatArray* in = vtkFloatArray::SafeDownCast(rgba->GetPointData()->GetScalars());
  for (vtkIdType p = 0; p < rgba->GetNumberOfPoints(); ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      const float v = std::min(std::max(in->GetTypedComponent(p, c), 0.0f), 1.0f);
      rgb->SetTypedComponent(p, c, static_cast<unsigned char>(v * 255.0f + 0.5f));
    }
  }
  out->GetPointData()->SetScalars(rgb);
  return out;
}

/**
 * Compares an 8-bit RGB image with the baseline given by "-V file" in argv (vtkTesting's
 * convention; "-T dir" receives the test and difference images). Only PASSED counts: a missing
 * baseline or a missing -V fails instead of passing as NOT_RUN.
 */
inline bool MatchesBaseline(int argc, char* argv[], vtkImageData* rgb8, double threshold = 0.05)
{
  vtkNew<vtkTesting> testing;
  for (int i = 1; i < argc; ++i)
  {
    testing->AddArgument(argv[i]);
  }
  if (!testing->IsValidImageSpecified())
  {
    std::cerr << "No baseline image given (-V): the comparison cannot run.\n";
    return false;
  }
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(rgb8);
  const int result = testing->RegressionTest(producer, threshold);
  return result == vtkTesting::PASSED;
}

/// Records the error and warning messages an object emits.
class MessageObserver : public vtkCommand
{
public:
  static MessageObserver* New()
  {
    return new MessageObserver;
  }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    if (event == vtkCommand::ErrorEvent)
    {
      ++this->Errors;
      this->AllErrors += text;
      this->AllErrors += "\n";
    }
    else
    {
      ++this->Warnings;
      this->AllWarnings += text;
      this->AllWarnings += "\n";
    }
  }
  void Reset()
  {
    this->Errors = this->Warnings = 0;
    this->AllErrors.clear();
    this->AllWarnings.clear();
  }
  /// True when some error message contains `part`.
  bool ErrorContains(const std::string& part) const
  {
    return this->AllErrors.find(part) != std::string::npos;
  }
  /// True when some warning contains `part`.
  bool WarningContains(const std::string& part) const
  {
    return this->AllWarnings.find(part) != std::string::npos;
  }
  int Errors = 0;
  int Warnings = 0;
  std::string AllErrors;
  std::string AllWarnings;
};

/// Records the error events of a filter and of its executive (where pipeline errors go).
inline void ObserveErrors(vtkAlgorithm* algorithm, MessageObserver* observer)
{
  algorithm->AddObserver(vtkCommand::ErrorEvent, observer);
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
}

/// Largest |value| over all components of a float image: 0 for a blank (transparent) frame.
inline double MaxAbs(vtkImageData* image)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  double m = 0;
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      m = std::max(m, std::abs(a->GetComponent(t, c)));
    }
  }
  return m;
}

/// True when every component of every pixel is finite and in [0, 1] (and, for 4 components,
/// each premultiplied colour channel at most its alpha, up to rounding).
inline bool FiniteUnitPremultiplied(vtkImageData* image)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
  {
    const int n = a->GetNumberOfComponents();
    const double alpha = n == 4 ? a->GetComponent(t, 3) : 1.0;
    for (int c = 0; c < n; ++c)
    {
      const double v = a->GetComponent(t, c);
      if (!(std::isfinite(v) && v >= 0.0 && v <= 1.0 && (c == 3 || v <= alpha + 1e-6)))
      {
        return false;
      }
    }
  }
  return true;
}

/// An n³ double volume whose values are all denormal: 1e-311 plus up to 2e-311 in a ramp
/// along x (a span whose reciprocal overflows).
inline vtkSmartPointer<vtkImageData> DenormalCube(int n)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(VTK_DOUBLE, 1);
  vtkDataArray* values = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    values->SetComponent(i, 0, 1e-311 + 2e-311 * static_cast<double>(i % n) / (n - 1));
  }
  return image;
}

} // namespace vgtest

#endif
