// Guards vtkVGClassifier's accuracy and its shared-core guarantee: for every VTK numeric scalar
// type, with the transfer functions' Clamping on and off and values beyond their nodes on both
// sides, the output equals the VTK functions evaluated at each voxel (to 0.5/255 for unsigned
// char output plus the table error, which is float rounding only for 8/16-bit data; to the
// reported table error for float output), and equals the core table's classification
// (vtkVGTransferTable, what the mappers use) bit for bit. Also: non-finite voxels are
// transparent and counted, 1 and 2 threads give identical bytes, the declared output type,
// geometry pass-through, re-execution when the property changes, gray colour functions.
#include "vtkVGClassifier.h"
#include "vtkVGTransferTable.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataObject.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSOADataArrayTemplate.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolumeProperty.h"

#include "vgTestScenes.h"
#include "vgTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

namespace
{
int failures = 0;
void Expect(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cout << "FAILED: " << what << "\n";
  }
  failures += ok ? 0 : 1;
}

double Clamp01(double v)
{
  return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
}

// The reference: the VTK functions evaluated at the voxel's value, clamped to [0, 1].
void Reference(vtkVolumeProperty* property, double s, double out[4])
{
  if (property->GetColorChannels(0) == 3)
  {
    property->GetRGBTransferFunction(0)->GetColor(s, out);
  }
  else
  {
    out[0] = out[1] = out[2] = property->GetGrayTransferFunction(0)->GetValue(s);
  }
  out[3] = property->GetScalarOpacity(0)->GetValue(s);
  for (int c = 0; c < 4; ++c)
  {
    out[c] = Clamp01(out[c]);
  }
}

const int Dims[3] = { 23, 17, 11 };

// Values spread over [lo, hi] (rounded for integer types), both ends and the nodes included.
template <typename T>
vtkSmartPointer<vtkImageData> MakeImage(double lo, double hi)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(Dims[0], Dims[1], Dims[2]);
  image->SetOrigin(-1.5, 2.0, 0.25);
  image->SetSpacing(0.5, 1.25, 2.0);
  vtkNew<vtkMatrix3x3> direction;
  direction->SetElement(0, 0, 0);
  direction->SetElement(0, 1, -1);
  direction->SetElement(1, 0, 1);
  direction->SetElement(1, 1, 0);
  image->SetDirectionMatrix(direction);
  vtkNew<vtkAOSDataArrayTemplate<T>> values;
  values->SetName("density");
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  std::mt19937_64 generator(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const bool integer = std::numeric_limits<T>::is_integer;
  const double special[] = { 0.0, 1.0, 0.1, 0.2, 0.3, 0.4, 0.42, 0.6, 0.7, 0.8, 0.9 };
  for (vtkIdType p = 0; p < values->GetNumberOfTuples(); ++p)
  {
    const double f = p < 11 ? special[p] : u(generator);
    double v = lo + f * (hi - lo);
    v = integer ? std::round(v) : v;
    v = std::min(std::max(v, lo), hi);
    values->SetValue(p, static_cast<T>(v));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

struct Run
{
  vtkSmartPointer<vtkImageData> Output;
  double TableError = 0;
  bool Exact = false;
  int Errors = 0;
  vtkIdType NonFinite = 0;
};

Run Classify(vtkImageData* image, vtkVolumeProperty* property, int outputType, int threads)
{
  vtkNew<vtkVGClassifier> classifier;
  vtkNew<vgtest::MessageObserver> observer;
  vgtest::ObserveErrors(classifier, observer);
  classifier->SetInputData(image);
  classifier->SetVolumeProperty(property);
  classifier->SetOutputScalarType(outputType);
  classifier->SetNumberOfThreads(threads);
  classifier->Update();
  Run run;
  run.Output = classifier->GetOutput();
  run.TableError = classifier->GetMaximumTableError();
  run.Exact = classifier->GetTableExactPerValue();
  run.Errors = observer->Errors;
  run.NonFinite = classifier->GetNumberOfNonFiniteVoxels();
  if (observer->Errors)
  {
    std::cout << "  errors: " << observer->AllErrors;
  }
  return run;
}

template <typename T>
void TestType(const std::string& name, double lo, double hi)
{
  auto image = MakeImage<T>(lo, hi);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  double range[2];
  scalars->GetFiniteRange(range, 0);
  for (bool clamping : { true, false })
  {
    auto property = vgtest::CurvedRampProperty(lo, hi, clamping, false);
    // The core's own classification, as a mapper would build it.
    vtkNew<vtkVGTransferTable> core;
    core->Update(property, scalars->GetDataType(), range);
    for (int type : { VTK_UNSIGNED_CHAR, VTK_FLOAT })
    {
      const std::string tag = name + (clamping ? " clamping on" : " clamping off") +
        (type == VTK_FLOAT ? ", float out" : ", uchar out");
      const Run run = Classify(image, property, type, 0);
      vtkDataArray* rgba = run.Output->GetPointData()->GetScalars();
      Expect(run.Errors == 0 && rgba && rgba->GetDataType() == type &&
          rgba->GetNumberOfComponents() == 4 &&
          rgba->GetNumberOfTuples() == image->GetNumberOfPoints(),
        tag + ": 4-component output of the requested type");
      if (!rgba || rgba->GetDataType() != type)
      {
        continue;
      }
      double worst = 0;
      bool sameAsCore = true;
      for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
      {
        const double s = scalars->GetComponent(p, 0);
        double want[4];
        Reference(property, s, want);
        const vg::StraightRGBA c = core->GetTable().ClassifyScalar(s);
        const double coreValues[4] = { c.R, c.G, c.B, c.A };
        for (int k = 0; k < 4; ++k)
        {
          if (type == VTK_UNSIGNED_CHAR)
          {
            const unsigned char got =
              vtkUnsignedCharArray::SafeDownCast(rgba)->GetTypedComponent(p, k);
            worst = std::max(worst, std::abs(got / 255.0 - want[k]));
            sameAsCore = sameAsCore && got == vg::UnitToByte(coreValues[k]);
          }
          else
          {
            const float got = vtkFloatArray::SafeDownCast(rgba)->GetTypedComponent(p, k);
            worst = std::max(worst, std::abs(got - want[k]));
            sameAsCore = sameAsCore && got == static_cast<float>(coreValues[k]);
          }
        }
      }
      // Unsigned char: rounding (0.5/255) plus the table error (float rounding only for exact
      // tables); float: the table error (5% slack for the curved segment, measured at its peak)
      // plus float rounding.
      const double bound = type == VTK_UNSIGNED_CHAR ? 0.5 / 255.0 + run.TableError + 1e-9
                                                     : 1.05 * run.TableError + 2e-7;
      std::cout << tag << ": " << (run.Exact ? "exact" : "adaptive") << " table, error "
                << run.TableError << "; max |output - VTK| = " << worst << " (bound " << bound
                << ")\n";
      Expect(worst <= bound, tag + ": output equals the VTK functions within the bound");
      Expect(sameAsCore, tag + ": output equals the core table's classification bit for bit");
      const bool integer8or16 =
        scalars->GetDataTypeSize() <= 2 && scalars->GetDataType() != VTK_FLOAT;
      if (integer8or16)
      {
        Expect(run.Exact && run.TableError <= 1e-7, tag + ": 8/16-bit data get an exact table");
        if (type == VTK_UNSIGNED_CHAR)
        {
          Expect(worst <= 0.5 / 255.0 + 1e-7, tag + ": within 0.5/255 of the VTK functions");
        }
      }
    }
  }
}

void TestNonFinite()
{
  for (int type : { VTK_FLOAT, VTK_DOUBLE })
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(6, 5, 4);
    image->AllocateScalars(type, 1);
    vtkDataArray* values = image->GetPointData()->GetScalars();
    for (vtkIdType p = 0; p < values->GetNumberOfTuples(); ++p)
    {
      values->SetComponent(p, 0, 0.5 + 0.01 * p);
    }
    const double specials[] = { std::numeric_limits<double>::quiet_NaN(),
      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() };
    const vtkIdType where[] = { 0, 17, 119 };
    for (int i = 0; i < 3; ++i)
    {
      values->SetComponent(where[i], 0, specials[i]);
    }
    values->SetComponent(60, 0, specials[0]);
    auto property = vgtest::CurvedRampProperty(0, 2, true, false);
    for (int out : { VTK_UNSIGNED_CHAR, VTK_FLOAT })
    {
      const Run run = Classify(image, property, out, 2);
      vtkDataArray* rgba = run.Output->GetPointData()->GetScalars();
      bool zero = true;
      for (vtkIdType p : { vtkIdType(0), vtkIdType(17), vtkIdType(60), vtkIdType(119) })
      {
        for (int k = 0; k < 4; ++k)
        {
          zero = zero && rgba->GetComponent(p, k) == 0.0;
        }
      }
      const std::string tag = std::string(type == VTK_FLOAT ? "float" : "double") +
        (out == VTK_FLOAT ? " → float" : " → uchar");
      Expect(run.Errors == 0 && zero, tag + ": NaN, +Inf and -Inf voxels are (0, 0, 0, 0)");
      Expect(run.NonFinite == 4, tag + ": 4 non-finite voxels counted");
      Expect(rgba->GetComponent(1, 3) > 0, tag + ": finite neighbours classified as usual");
    }
  }
}

void TestThreads()
{
  // Large enough for several slabs and many rows per thread; NaNs sprinkled in.
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(97, 83, 71);
  image->AllocateScalars(VTK_FLOAT, 1);
  vtkFloatArray* values = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  std::mt19937 generator(5);
  std::uniform_real_distribution<float> u(-10.0f, 110.0f);
  for (vtkIdType p = 0; p < values->GetNumberOfTuples(); ++p)
  {
    values->SetValue(p, p % 1013 == 0 ? std::numeric_limits<float>::quiet_NaN() : u(generator));
  }
  auto property = vgtest::CurvedRampProperty(0, 100, false, false);
  for (int out : { VTK_UNSIGNED_CHAR, VTK_FLOAT })
  {
    const Run one = Classify(image, property, out, 1);
    const Run two = Classify(image, property, out, 2);
    vtkDataArray* a = one.Output->GetPointData()->GetScalars();
    vtkDataArray* b = two.Output->GetPointData()->GetScalars();
    const std::size_t bytes =
      static_cast<std::size_t>(a->GetNumberOfValues()) * a->GetDataTypeSize();
    Expect(a->GetNumberOfValues() == b->GetNumberOfValues() &&
        std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0), bytes) == 0 &&
        one.NonFinite == two.NonFinite && one.NonFinite > 0,
      std::string("1 and 2 threads give identical bytes and counts, ") +
        (out == VTK_FLOAT ? "float" : "uchar") + " output");
  }
}

void TestPipeline()
{
  auto image = MakeImage<unsigned char>(0, 255);
  auto property = vgtest::CurvedRampProperty(0, 255, true, false);
  vtkNew<vtkVGClassifier> classifier;
  classifier->SetInputData(image);
  classifier->SetVolumeProperty(property);
  classifier->SetOutputScalarTypeToFloat();
  classifier->UpdateInformation();
  vtkInformation* info = classifier->GetOutputInformation(0);
  vtkInformation* scalarInfo = vtkDataObject::GetActiveFieldInformation(
    info, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  Expect(scalarInfo && scalarInfo->Get(vtkDataObject::FIELD_ARRAY_TYPE()) == VTK_FLOAT &&
      scalarInfo->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()) == 4,
    "RequestInformation declares float, 4 components");
  classifier->Update();
  vtkImageData* out = classifier->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  Expect(dims[0] == Dims[0] && dims[1] == Dims[1] && dims[2] == Dims[2] &&
      out->GetOrigin()[0] == -1.5 && out->GetSpacing()[1] == 1.25 &&
      out->GetDirectionMatrix()->GetElement(0, 1) == -1,
    "extent, origin, spacing and direction pass through");
  Expect(out->GetPointData()->GetScalars() &&
      std::string(out->GetPointData()->GetScalars()->GetName()) == "RGBA",
    "the output array is named RGBA");
  const double before = out->GetPointData()->GetScalars()->GetComponent(5, 3);
  const vtkMTimeType filterTime = classifier->GetMTime();
  property->GetScalarOpacity(0)->AddPoint(
    image->GetPointData()->GetScalars()->GetComponent(5, 0), 0.0);
  Expect(classifier->GetMTime() > filterTime, "GetMTime includes the property's");
  classifier->Update();
  const double after = classifier->GetOutput()->GetPointData()->GetScalars()->GetComponent(5, 3);
  Expect(before > 0 && after == 0, "an edited opacity function re-executes the filter");

  // Re-execution writes into the previous array only when nothing else holds it.
  vtkDataArray* current = classifier->GetOutput()->GetPointData()->GetScalars();
  classifier->Modified();
  classifier->Update();
  Expect(classifier->GetOutput()->GetPointData()->GetScalars() == current,
    "an array nobody else holds is reused by the next execution");
  vtkSmartPointer<vtkDataArray> held = classifier->GetOutput()->GetPointData()->GetScalars();
  property->GetScalarOpacity(0)->AddPoint(
    image->GetPointData()->GetScalars()->GetComponent(5, 0), 0.5);
  classifier->Update();
  vtkDataArray* fresh = classifier->GetOutput()->GetPointData()->GetScalars();
  Expect(fresh != held && held->GetComponent(5, 3) == 0 && fresh->GetComponent(5, 3) > 0,
    "an array held elsewhere is left alone: the new execution allocates its own");

  // Gray colour function: R = G = B.
  auto gray = vgtest::CurvedRampProperty(0, 255, true, true);
  const Run run = Classify(image, gray, VTK_UNSIGNED_CHAR, 0);
  vtkDataArray* rgba = run.Output->GetPointData()->GetScalars();
  bool equal = run.Errors == 0;
  double worst = 0;
  for (vtkIdType p = 0; p < rgba->GetNumberOfTuples(); ++p)
  {
    equal = equal && rgba->GetComponent(p, 0) == rgba->GetComponent(p, 1) &&
      rgba->GetComponent(p, 1) == rgba->GetComponent(p, 2);
    double want[4];
    Reference(gray, image->GetPointData()->GetScalars()->GetComponent(p, 0), want);
    worst = std::max(worst, std::abs(rgba->GetComponent(p, 0) / 255.0 - want[0]));
  }
  Expect(equal && worst <= 0.5 / 255.0 + 1e-7, "gray colour function: R = G = B, within 0.5/255");

  // An array layout outside the dispatch list (struct-of-arrays) takes the generic path and
  // gives the same bytes.
  {
    auto floats = MakeImage<float>(-10, 300);
    auto soaImage = vtkSmartPointer<vtkImageData>::New();
    soaImage->CopyStructure(floats);
    vtkNew<vtkSOADataArrayTemplate<float>> soa;
    soa->SetNumberOfTuples(floats->GetNumberOfPoints());
    for (vtkIdType p = 0; p < soa->GetNumberOfTuples(); ++p)
    {
      soa->SetValue(
        p, static_cast<float>(floats->GetPointData()->GetScalars()->GetComponent(p, 0)));
    }
    soaImage->GetPointData()->SetScalars(soa);
    auto tf = vgtest::CurvedRampProperty(-10, 300, true, false);
    const Run aos = Classify(floats, tf, VTK_UNSIGNED_CHAR, 2);
    const Run generic = Classify(soaImage, tf, VTK_UNSIGNED_CHAR, 2);
    vtkDataArray* a = aos.Output->GetPointData()->GetScalars();
    vtkDataArray* b = generic.Output->GetPointData()->GetScalars();
    Expect(generic.Errors == 0 && b && a->GetNumberOfValues() == b->GetNumberOfValues() &&
        std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0), a->GetNumberOfValues()) == 0,
      "a vtkSOADataArrayTemplate input gives the same output as the AOS array");
  }

  std::ostringstream print;
  classifier->Print(print);
  const std::string text = print.str();
  Expect(text.find("VolumeProperty") != std::string::npos &&
      text.find("OutputScalarType: float") != std::string::npos &&
      text.find("NumberOfThreads") != std::string::npos &&
      text.find("NumberOfNonFiniteVoxels") != std::string::npos &&
      text.find("MaximumTableError") != std::string::npos,
    "PrintSelf prints every setting");
}

// The transfer-function setters (what ParaView's VG Classify drives): they must classify exactly
// as a property holding the same functions, switch back and forth with SetVolumeProperty()
// without losing a function, follow edits of the functions, and refuse a removed function.
void TestFunctionSetters()
{
  auto image = MakeImage<unsigned char>(0, 255);
  auto property = vgtest::CurvedRampProperty(0, 255, true, false);
  const Run reference = Classify(image, property, VTK_UNSIGNED_CHAR, 0);
  vtkDataArray* want = reference.Output->GetPointData()->GetScalars();

  vtkNew<vtkVGClassifier> classifier;
  vtkNew<vgtest::MessageObserver> observer;
  vgtest::ObserveErrors(classifier, observer);
  Expect(classifier->GetColorTransferFunction() == nullptr &&
      classifier->GetScalarOpacityFunction() == nullptr,
    "the function getters create nothing");
  classifier->SetInputData(image);
  classifier->SetColorTransferFunction(property->GetRGBTransferFunction(0));
  classifier->SetScalarOpacityFunction(property->GetScalarOpacity(0));
  Expect(classifier->GetColorTransferFunction() == property->GetRGBTransferFunction(0) &&
      classifier->GetScalarOpacityFunction() == property->GetScalarOpacity(0),
    "the getters return the functions set");
  vtkVolumeProperty* owned = classifier->GetVolumeProperty();
  Expect(owned && owned != property, "the setters fill a property of the filter's own");
  classifier->Update();
  auto same = [&](vtkDataArray* a, vtkDataArray* b)
  {
    return a && b && a->GetNumberOfValues() == b->GetNumberOfValues() &&
      std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0), a->GetNumberOfValues()) == 0;
  };
  Expect(observer->Errors == 0 && same(classifier->GetOutput()->GetPointData()->GetScalars(), want),
    "functions set one by one classify byte for byte as the property holding them");

  // An edit of the function reaches the output (the owned property's MTime includes it).
  vtkNew<vtkPiecewiseFunction> zero;
  zero->AddPoint(0, 0);
  zero->AddPoint(255, 0);
  classifier->SetScalarOpacityFunction(zero);
  classifier->Update();
  Expect(classifier->GetOutput()->GetPointData()->GetScalars()->GetRange(3)[1] == 0,
    "a new opacity function re-executes the filter");
  const vtkMTimeType before = classifier->GetMTime();
  zero->AddPoint(128, 1.0);
  Expect(classifier->GetMTime() > before, "GetMTime follows edits of the function set");

  // SetVolumeProperty() takes over; the setters switch back with both functions kept.
  classifier->SetVolumeProperty(property);
  Expect(classifier->GetVolumeProperty() == property.Get(), "SetVolumeProperty() replaces it");
  classifier->SetScalarOpacityFunction(property->GetScalarOpacity(0));
  Expect(classifier->GetVolumeProperty() == owned &&
      owned->GetRGBTransferFunction(0) == property->GetRGBTransferFunction(0),
    "a setter switches back to the owned property, which kept the colour function");
  classifier->Update();
  Expect(
    same(classifier->GetOutput()->GetPointData()->GetScalars(), want), "and classifies as before");

  // A removed function is an error, not a placeholder ramp.
  observer->Reset();
  classifier->SetColorTransferFunction(nullptr);
  classifier->Update();
  Expect(observer->Errors > 0 && classifier->GetOutput()->GetPointData()->GetScalars() == nullptr,
    "a removed colour function is refused with an error and no output");

  std::ostringstream print;
  classifier->Print(print);
  Expect(print.str().find("ColorTransferFunction") != std::string::npos &&
      print.str().find("ScalarOpacityFunction") != std::string::npos &&
      print.str().find("(owned)") != std::string::npos,
    "PrintSelf prints the functions and whether the property is the filter's own");
}
} // namespace

int main()
{
  TestType<char>("char", std::numeric_limits<char>::min(), std::numeric_limits<char>::max());
  TestType<signed char>("signed char", -128, 127);
  TestType<unsigned char>("unsigned char", 0, 255);
  TestType<short>("short", -2000, 2500);
  TestType<unsigned short>("unsigned short", 0, 65535);
  TestType<int>("int", -100000, 150000);
  TestType<unsigned int>("unsigned int", 0, 300000);
  TestType<long>("long", -5e6, 5e6);
  TestType<unsigned long>("unsigned long", 0, 70000);
  TestType<long long>("long long", -1e9, 1e9);
  TestType<unsigned long long>("unsigned long long", 0, 1e12);
  TestType<float>("float", -50.5, 349.25);
  TestType<double>("double", -1e3, 2e3);
  TestNonFinite();
  TestThreads();
  TestPipeline();
  TestFunctionSetters();
  std::cout << (failures ? "FAILED" : "passed") << "\n";
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
