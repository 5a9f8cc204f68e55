#include "vtkVGMarschnerLobbSource.h"
#include "vgSetters.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>

vtkStandardNewMacro(vtkVGMarschnerLobbSource);

// Non-finite values are refused, finite ones clamped (docs/input-policy.md).
vgSetFiniteMacro(vtkVGMarschnerLobbSource, Alpha);
vgSetFiniteMacro(vtkVGMarschnerLobbSource, Frequency);

//------------------------------------------------------------------------------
vtkVGMarschnerLobbSource::vtkVGMarschnerLobbSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
double vtkVGMarschnerLobbSource::Evaluate(
  double x, double y, double z, double alpha, double frequency)
{
  const double pi = vtkMath::Pi();
  const double r = std::sqrt(x * x + y * y);
  const double ripple = std::cos(2.0 * pi * frequency * std::cos(pi * r / 2.0));
  return (1.0 - std::sin(pi * z / 2.0) + alpha * (1.0 + ripple)) / (2.0 * (1.0 + alpha));
}

//------------------------------------------------------------------------------
int vtkVGMarschnerLobbSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const int* d = this->Dimensions;
  if (d[0] < 2 || d[1] < 2 || d[2] < 2)
  {
    vtkErrorMacro("Dimensions must be at least 2 along every axis, not " << d[0] << " x " << d[1]
                                                                         << " x " << d[2] << ".");
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6] = { 0, d[0] - 1, 0, d[1] - 1, 0, d[2] - 1 };
  double spacing[3] = { 2.0 / (d[0] - 1), 2.0 / (d[1] - 1), 2.0 / (d[2] - 1) };
  double origin[3] = { -1.0, -1.0, -1.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkVGMarschnerLobbSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  const int* d = this->Dimensions;
  if (d[0] < 2 || d[1] < 2 || d[2] < 2)
  {
    return 0; // reported in RequestInformation
  }
  output->SetExtent(0, d[0] - 1, 0, d[1] - 1, 0, d[2] - 1);
  output->SetSpacing(2.0 / (d[0] - 1), 2.0 / (d[1] - 1), 2.0 / (d[2] - 1));
  output->SetOrigin(-1.0, -1.0, -1.0);

  vtkNew<vtkFloatArray> values;
  values->SetName("MarschnerLobb");
  values->SetNumberOfTuples(static_cast<vtkIdType>(d[0]) * d[1] * d[2]);
  float* v = values->GetPointer(0);
  const double alpha = this->Alpha;
  const double frequency = this->Frequency;
  const vtkIdType sliceSize = static_cast<vtkIdType>(d[0]) * d[1];
  vtkSMPTools::For(0, d[2],
    [&](vtkIdType k0, vtkIdType k1)
    {
      for (vtkIdType k = k0; k < k1; ++k)
      {
        // Coordinates from the index directly (no accumulated increments): exact at the ends.
        const double z = -1.0 + 2.0 * static_cast<double>(k) / (d[2] - 1);
        for (int j = 0; j < d[1]; ++j)
        {
          const double y = -1.0 + 2.0 * j / (d[1] - 1);
          float* row = v + k * sliceSize + static_cast<vtkIdType>(j) * d[0];
          for (int i = 0; i < d[0]; ++i)
          {
            const double x = -1.0 + 2.0 * i / (d[0] - 1);
            row[i] = static_cast<float>(Evaluate(x, y, z, alpha, frequency));
          }
        }
      }
    });
  output->GetPointData()->SetScalars(values);
  return 1;
}

//------------------------------------------------------------------------------
void vtkVGMarschnerLobbSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "Alpha: " << this->Alpha << "\n";
  os << indent << "Frequency: " << this->Frequency << "\n";
}
