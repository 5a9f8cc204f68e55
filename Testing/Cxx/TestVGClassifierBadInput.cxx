// Guards against crashes, hangs and silent garbage on bad input to vtkVGClassifier: every case
// must report a clear vtkErrorMacro (seen on the filter or its executive) and produce no RGBA
// array. Also: a bad output type is refused, and AbortExecute set from a progress observer
// stops the filter after the current slab, leaving the rest transparent; the next update runs
// in full. Runs under ASan and UBSan in CI.
#include "vgTestChecks.h"
#include "vtkVGClassifier.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolumeProperty.h"

#include "vgTestScenes.h"
#include "vgTestUtilities.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
vgtest::Checks Expect;

// The refusal contract: an error mentioning `part`, no RGBA output.
void ExpectRefused(vtkImageData* input, vtkVolumeProperty* property, const std::string& part,
  const std::string& what, const char* arrayName = nullptr, int association = 0)
{
  vtkNew<vtkVGClassifier> classifier;
  vtkNew<vgtest::MessageObserver> observer;
  vgtest::ObserveErrors(classifier, observer);
  classifier->SetInputData(input);
  classifier->SetVolumeProperty(property);
  if (arrayName)
  {
    classifier->SetInputArrayToProcess(0, 0, 0, association, arrayName);
  }
  classifier->Update();
  vtkImageData* out = classifier->GetOutput();
  const bool ok = observer->Errors > 0 && observer->ErrorContains(part) &&
    (!out || !out->GetPointData()->GetScalars());
  Expect(ok, what + " -> error \"" + part + "\", no RGBA");
  if (!ok)
  {
    std::cout << "  errors: " << observer->AllErrors << "\n";
  }
}

void TestAbort()
{
  // 128^3 voxels: 8 slabs of 16 slices (2^18 voxels each).
  auto image = vgtest::FloatCube(128, 0.5);
  vtkNew<vtkVGClassifier> classifier;
  classifier->SetInputData(image);
  classifier->SetVolumeProperty(vgtest::WhiteRampProperty(0, 0.5, 1, 0.5, 1.0, false));
  classifier->SetNumberOfThreads(2);
  struct State
  {
    vtkVGClassifier* Filter;
    int Events = 0;
    bool Abort = true;
  } state{ classifier };
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&state);
  progress->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      State* s = static_cast<State*>(clientData);
      // The executive reports 0 before and 1 after RequestData; the slabs report in between.
      const double amount = *static_cast<double*>(callData);
      if (amount > 0 && amount < 1)
      {
        ++s->Events;
        if (s->Abort)
        {
          s->Filter->AbortExecuteOn();
        }
      }
    });
  classifier->AddObserver(vtkCommand::ProgressEvent, progress);
  classifier->Update();
  vtkUnsignedCharArray* rgba =
    vtkUnsignedCharArray::SafeDownCast(classifier->GetOutput()->GetPointData()->GetScalars());
  const vtkIdType last = 128 * 128 * 128 - 1;
  std::cout << "  aborted run: " << state.Events << " slab report(s)\n";
  Expect(state.Events == 1, "AbortExecute from the first progress report stops after one slab");
  Expect(rgba && rgba->GetTypedComponent(0, 3) == 128 && rgba->GetTypedComponent(last, 3) == 0 &&
      rgba->GetTypedComponent(last, 0) == 0,
    "the first slab is classified, the slabs not reached are transparent");

  state.Abort = false;
  state.Events = 0;
  classifier->AbortExecuteOff();
  classifier->Modified();
  classifier->Update();
  rgba = vtkUnsignedCharArray::SafeDownCast(classifier->GetOutput()->GetPointData()->GetScalars());
  Expect(state.Events == 7 && rgba && rgba->GetTypedComponent(last, 3) == 128,
    "the next update runs in full, reporting progress after each slab (7 reports below 1)");
}
} // namespace

int main()
{
  ExpectRefused(vgtest::FloatCube(4, 0.5), nullptr, "No vtkVolumeProperty", "no property");
  ExpectRefused(vgtest::FloatCube(4, 0.5), vtkSmartPointer<vtkVolumeProperty>::New(),
    "transfer function", "property without transfer functions (placeholders)");
  {
    auto property = vtkSmartPointer<vtkVolumeProperty>::New();
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(0, 1, 1, 1);
    property->SetColor(color);
    ExpectRefused(
      vgtest::FloatCube(4, 0.5), property, "scalar opacity", "colour but no opacity function");
  }
  {
    auto property = vgtest::WhiteRampProperty(0, 0.5, 1, 0.5, 1.0, false);
    vtkNew<vtkPiecewiseFunction> empty;
    property->SetScalarOpacity(empty);
    ExpectRefused(vgtest::FloatCube(4, 0.5), property, "no points", "empty opacity function");
  }
  {
    auto property = vgtest::WhiteRampProperty(0, 0.5, 1, 0.5, 1.0, false);
    property->SetScalarOpacityUnitDistance(-1);
    ExpectRefused(
      vgtest::FloatCube(4, 0.5), property, "ScalarOpacityUnitDistance", "negative unit distance");
  }
  {
    auto property = vgtest::WhiteRampProperty(0, 0.5, 1, 0.5, 1.0, false);
    vtkNew<vtkPiecewiseFunction> empty;
    property->SetGradientOpacity(empty);
    ExpectRefused(vgtest::FloatCube(4, 0.5), property, "gradient opacity function has no points",
      "empty gradient opacity function");
  }
  {
    vtkNew<vtkImageData> empty;
    ExpectRefused(empty, vgtest::WhiteRampProperty(0, 0.5, 1, 0.5, 1.0, false), "empty",
      "empty image (no points)");
  }
  {
    vtkNew<vtkImageData> noScalars;
    noScalars->SetDimensions(4, 4, 4);
    ExpectRefused(noScalars, vgtest::WhiteRampProperty(0, 0.5, 1, 0.5, 1.0, false), "no scalars",
      "image without scalars");
  }
  {
    vtkNew<vtkImageData> rgb;
    rgb->SetDimensions(4, 4, 4);
    rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    ExpectRefused(rgb, vgtest::WhiteRampProperty(0, 0.5, 1, 0.5, 1.0, false), "3 components",
      "3-component scalars");
  }
  {
    auto image = vgtest::FloatCube(4, 0.5);
    vtkNew<vtkStringArray> names;
    names->SetName("names");
    names->SetNumberOfValues(image->GetNumberOfPoints());
    image->GetPointData()->AddArray(names);
    ExpectRefused(image, vgtest::WhiteRampProperty(0, 0.5, 1, 0.5, 1.0, false), "vtkStringArray",
      "a string array to process", "names", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  }
  {
    auto image = vgtest::FloatCube(4, 0.5);
    vtkNew<vtkFloatArray> cells;
    cells->SetName("cellValues");
    cells->SetNumberOfTuples(image->GetNumberOfCells());
    cells->FillValue(0.5f);
    image->GetCellData()->AddArray(cells);
    ExpectRefused(image, vgtest::WhiteRampProperty(0, 0.5, 1, 0.5, 1.0, false), "not a point array",
      "a cell array to process", "cellValues", vtkDataObject::FIELD_ASSOCIATION_CELLS);
  }
  {
    vtkNew<vtkVGClassifier> classifier;
    vtkNew<vgtest::MessageObserver> observer;
    classifier->AddObserver(vtkCommand::ErrorEvent, observer);
    classifier->SetOutputScalarType(VTK_INT);
    Expect(observer->ErrorContains("OutputScalarType") &&
        classifier->GetOutputScalarType() == VTK_UNSIGNED_CHAR,
      "output type int refused, unsigned char kept");
  }
  {
    // A refused execution after a good one leaves no stale RGBA behind.
    vtkNew<vtkVGClassifier> classifier;
    vtkNew<vgtest::MessageObserver> observer;
    vgtest::ObserveErrors(classifier, observer);
    auto property = vgtest::WhiteRampProperty(0, 0.5, 1, 0.5, 1.0, false);
    classifier->SetInputData(vgtest::FloatCube(4, 0.5));
    classifier->SetVolumeProperty(property);
    classifier->Update();
    const bool first =
      observer->Errors == 0 && classifier->GetOutput()->GetPointData()->GetScalars();
    property->SetScalarOpacityUnitDistance(0);
    classifier->Update();
    Expect(first && observer->Errors > 0 && !classifier->GetOutput()->GetPointData()->GetScalars(),
      "a good run, then a refused one: the refused one leaves no RGBA");
  }
  TestAbort();
  return Expect.Finish();
}
