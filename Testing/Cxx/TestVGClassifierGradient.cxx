// Guards vtkVGClassifier's gradient-magnitude opacity against a hand-computed case: a linear
// field s = a x + b y + c z + d on an anisotropic grid has the exact gradient (a, b, c) in world
// units inside the image, and (VTK's vtkImageGradient with HandleBoundaries) half of each
// component on the faces perpendicular to it. The output opacity must be the scalar opacity
// times the gradient opacity function of that magnitude; the property's DisableGradientOpacity
// and an unset gradient function turn it off; a voxel next to a NaN gets A = 0 with its colour
// kept; 1 and 2 threads agree; a streamed sub-extent equals the same voxels of the whole.
#include "vgTestChecks.h"
#include "vtkVGClassifier.h"

#include "vtkColorTransferFunction.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

#include "vgTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <string>
#include <type_traits>

namespace
{
vgtest::Checks Expect;

const int Dims[3] = { 9, 6, 5 };
const double Spacing[3] = { 0.5, 2.0, 1.0 };
const double Origin[3] = { 1.0, -2.0, 3.0 };
// s = A x + B y + C z + D (world coordinates).
const double A = 0.4, B = 0.1, C = -0.3, D = 5.0;

double Field(int i, int j, int k)
{
  const double x = Origin[0] + i * Spacing[0];
  const double y = Origin[1] + j * Spacing[1];
  const double z = Origin[2] + k * Spacing[2];
  return A * x + B * y + C * z + D;
}

// The hand-computed gradient magnitude: exact inside, half a component on a boundary face.
double Magnitude(int i, int j, int k)
{
  const double gx = (i == 0 || i == Dims[0] - 1) ? A / 2 : A;
  const double gy = (j == 0 || j == Dims[1] - 1) ? B / 2 : B;
  const double gz = (k == 0 || k == Dims[2] - 1) ? C / 2 : C;
  return std::sqrt(gx * gx + gy * gy + gz * gz);
}

template <typename ArrayT>
vtkSmartPointer<vtkImageData> MakeImage(double scale)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(Dims[0], Dims[1], Dims[2]);
  image->SetSpacing(Spacing[0], Spacing[1], Spacing[2]);
  image->SetOrigin(Origin[0], Origin[1], Origin[2]);
  vtkNew<ArrayT> values;
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  for (int k = 0; k < Dims[2]; ++k)
  {
    for (int j = 0; j < Dims[1]; ++j)
    {
      for (int i = 0; i < Dims[0]; ++i)
      {
        const double v = scale * Field(i, j, k);
        using T = typename ArrayT::ValueType;
        values->SetValue(i + Dims[0] * (j + Dims[1] * k),
          static_cast<T>(std::is_integral<T>::value ? std::round(v) : v));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

vtkSmartPointer<vtkVolumeProperty> MakeProperty(double scale)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0 * scale, 0.2, 0.4, 0.6);
  color->AddRGBPoint(10 * scale, 1.0, 0.8, 0.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0 * scale, 0.2);
  opacity->AddPoint(10 * scale, 0.9);
  vtkNew<vtkPiecewiseFunction> gradient;
  // Magnitudes (scalar units per world unit) from 0.08 to 0.51 here; a kink at 0.3.
  gradient->AddPoint(0.0 * scale, 0.1);
  gradient->AddPoint(0.3 * scale, 0.5);
  gradient->AddPoint(0.6 * scale, 1.0);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetGradientOpacity(gradient);
  return property;
}

struct Result
{
  vtkSmartPointer<vtkImageData> Output;
  bool UsedGradient = false;
  int Errors = 0;
};

Result Classify(
  vtkImageData* image, vtkVolumeProperty* property, int threads, const int* extent = nullptr)
{
  vtkNew<vtkVGClassifier> classifier;
  vtkNew<vgtest::MessageObserver> observer;
  vgtest::ObserveErrors(classifier, observer);
  classifier->SetInputData(image);
  classifier->SetVolumeProperty(property);
  classifier->SetOutputScalarTypeToFloat();
  classifier->SetNumberOfThreads(threads);
  if (extent)
  {
    classifier->UpdateExtent(extent);
  }
  else
  {
    classifier->Update();
  }
  Result r;
  r.Output = classifier->GetOutput();
  r.UsedGradient = classifier->GetUsedGradientOpacity();
  r.Errors = observer->Errors;
  if (observer->Errors)
  {
    std::cout << "  errors: " << observer->AllErrors;
  }
  return r;
}

// Largest |output - expected| over the volume; expected A = opacity(s) * g(|grad s|).
double CompareWithHandComputed(
  vtkImageData* out, vtkVolumeProperty* property, double scale, bool gradientOn)
{
  vtkFloatArray* rgba = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
  if (!rgba)
  {
    return 1e9;
  }
  double worst = 0;
  for (int k = 0; k < Dims[2]; ++k)
  {
    for (int j = 0; j < Dims[1]; ++j)
    {
      for (int i = 0; i < Dims[0]; ++i)
      {
        const double s = scale * Field(i, j, k);
        double rgb[3];
        property->GetRGBTransferFunction(0)->GetColor(s, rgb);
        double a = property->GetScalarOpacity(0)->GetValue(s);
        if (gradientOn)
        {
          a *= property->GetStoredGradientOpacity(0)->GetValue(scale * Magnitude(i, j, k));
        }
        const vtkIdType p = i + Dims[0] * (j + Dims[1] * static_cast<vtkIdType>(k));
        const double want[4] = { rgb[0], rgb[1], rgb[2], a };
        for (int c = 0; c < 4; ++c)
        {
          worst = std::max(worst, std::abs(rgba->GetTypedComponent(p, c) - want[c]));
        }
      }
    }
  }
  return worst;
}
} // namespace

namespace
{
/// Float data: the hand-computed gradient opacity, the same for 1 and 2 threads and for a
/// streamed piece, and left out when disabled, absent or a placeholder.
void FloatData()
{
  auto image = MakeImage<vtkFloatArray>(1.0);
  auto property = MakeProperty(1.0);
  const Result r = Classify(image, property, 0);
  const double worst = CompareWithHandComputed(r.Output, property, 1.0, true);
  std::cout << "  float data: max |output - hand-computed| = " << worst << "\n";
  Expect(r.Errors == 0 && r.UsedGradient && worst <= 1e-6,
    "float data: A = scalar opacity x gradient opacity(|grad|), spacing respected");

  const Result one = Classify(image, property, 1);
  const Result two = Classify(image, property, 2);
  vtkFloatArray* a = vtkFloatArray::SafeDownCast(one.Output->GetPointData()->GetScalars());
  vtkFloatArray* b = vtkFloatArray::SafeDownCast(two.Output->GetPointData()->GetScalars());
  Expect(std::memcmp(
           a->GetPointer(0), b->GetPointer(0), 4 * sizeof(float) * a->GetNumberOfTuples()) == 0,
    "gradient opacity: 1 and 2 threads identical");

  // A streamed piece: the same voxels as the whole (the input request grows by one voxel).
  const int piece[6] = { 3, 5, 1, 4, 0, 2 };
  const Result part = Classify(image, property, 0, piece);
  int got[6];
  part.Output->GetExtent(got);
  bool same = part.Errors == 0 && std::equal(got, got + 6, piece);
  vtkFloatArray* partRGBA = vtkFloatArray::SafeDownCast(part.Output->GetPointData()->GetScalars());
  for (int k = piece[4]; same && k <= piece[5]; ++k)
  {
    for (int j = piece[2]; j <= piece[3]; ++j)
    {
      for (int i = piece[0]; i <= piece[1]; ++i)
      {
        const vtkIdType whole = i + Dims[0] * (j + Dims[1] * static_cast<vtkIdType>(k));
        const vtkIdType local = (i - piece[0]) +
          (piece[1] - piece[0] + 1) * ((j - piece[2]) + (piece[3] - piece[2] + 1) * (k - piece[4]));
        for (int c = 0; c < 4; ++c)
        {
          same = same && partRGBA->GetTypedComponent(local, c) == a->GetTypedComponent(whole, c);
        }
      }
    }
  }
  Expect(same, "a streamed sub-extent equals the same voxels of the whole volume");

  property->DisableGradientOpacityOn();
  const Result off = Classify(image, property, 0);
  Expect(!off.UsedGradient && CompareWithHandComputed(off.Output, property, 1.0, false) <= 1e-6,
    "DisableGradientOpacity on: scalar opacity only");
  auto plain = MakeProperty(1.0);
  plain->SetGradientOpacity(nullptr);
  const Result none = Classify(image, plain, 0);
  Expect(!none.UsedGradient && CompareWithHandComputed(none.Output, plain, 1.0, false) <= 1e-6,
    "no gradient opacity function: scalar opacity only");
  // The placeholder vtkVolumeProperty creates when a mapper asks for a gradient opacity none
  // was set ((0, 1), (255, 1)): 1 at every magnitude, so not applied and no gradient computed.
  auto asked = MakeProperty(1.0);
  asked->SetGradientOpacity(nullptr);
  asked->GetGradientOpacity(0);
  const Result placeholder = Classify(image, asked, 0);
  Expect(asked->HasGradientOpacity(0) && !placeholder.UsedGradient &&
      CompareWithHandComputed(placeholder.Output, asked, 1.0, false) <= 1e-6,
    "placeholder gradient opacity (1 everywhere): scalar opacity only, no gradients");
}

void IntegerData()
{
  // Integer data: gradients in the data's own units (x100).
  auto image = MakeImage<vtkShortArray>(100.0);
  // Rounding to short changes the field by up to 0.5 per voxel: compare with the stored values.
  vtkShortArray* values = vtkShortArray::SafeDownCast(image->GetPointData()->GetScalars());
  bool exactField = true;
  for (vtkIdType p = 0; p < values->GetNumberOfTuples(); ++p)
  {
    exactField = exactField &&
      std::abs(values->GetValue(p) -
        100.0 *
          Field(p % Dims[0], (p / Dims[0]) % Dims[1], static_cast<int>(p / (Dims[0] * Dims[1])))) <
        1e-6;
  }
  auto property = MakeProperty(100.0);
  const Result r = Classify(image, property, 2);
  const double worst = CompareWithHandComputed(r.Output, property, 100.0, true);
  std::cout << "  short data: max |output - hand-computed| = " << worst << "\n";
  Expect(exactField && r.Errors == 0 && r.UsedGradient && worst <= 1e-6,
    "short data: gradient opacity in the data's units");
}

void NaNVoxel()
{
  // A NaN voxel: itself (0,0,0,0); its 6 face neighbours have no gradient: A = 0, colour kept.
  auto image = MakeImage<vtkFloatArray>(1.0);
  vtkFloatArray* values = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int n[3] = { 4, 3, 2 };
  auto index = [](int i, int j, int k)
  {
    return i + Dims[0] * (j + Dims[1] * static_cast<vtkIdType>(k));
  };
  values->SetValue(index(n[0], n[1], n[2]), std::numeric_limits<float>::quiet_NaN());
  auto property = MakeProperty(1.0);
  vtkNew<vtkVGClassifier> classifier;
  classifier->SetInputData(image);
  classifier->SetVolumeProperty(property);
  classifier->SetOutputScalarTypeToFloat();
  classifier->Update();
  vtkFloatArray* rgba =
    vtkFloatArray::SafeDownCast(classifier->GetOutput()->GetPointData()->GetScalars());
  bool ok = classifier->GetNumberOfNonFiniteVoxels() == 1;
  for (int c = 0; c < 4; ++c)
  {
    ok = ok && rgba->GetTypedComponent(index(n[0], n[1], n[2]), c) == 0.0f;
  }
  const int faces[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
    { 0, 0, -1 } };
  for (const auto& f : faces)
  {
    const vtkIdType p = index(n[0] + f[0], n[1] + f[1], n[2] + f[2]);
    double rgb[3];
    property->GetRGBTransferFunction(0)->GetColor(values->GetValue(p), rgb);
    ok = ok && rgba->GetTypedComponent(p, 3) == 0.0f &&
      std::abs(rgba->GetTypedComponent(p, 0) - rgb[0]) < 1e-6;
  }
  const vtkIdType diagonal = index(n[0] + 1, n[1] + 1, n[2]);
  ok = ok && rgba->GetTypedComponent(diagonal, 3) > 0.0f;
  Expect(
    ok, "NaN voxel transparent and counted; face neighbours A = 0 with colour; others as usual");
}

} // namespace

int main()
{
  FloatData();
  IntegerData();
  NaNVoxel();
  return Expect.Finish();
}
