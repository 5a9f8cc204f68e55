// Guards dependent RGBA input (IndependentComponents off, what vtkVGClassifier writes): the
// classifier → mapper pipeline must show what the mapper shows for the scalars themselves.
// With nearest interpolation both classify the same voxel; the RGBA path only adds the
// classifier's rounding to 8 bits (0.5/255 in colour and opacity), so the images agree to a
// few levels. A wrong channel order, a colour not taken from components 0–2, an opacity not
// taken through the opacity function from component 3, or a missing step correction each
// moves most pixels by far more. Also: RGBA input in a mode other than COMPOSITE is refused, and
// its property is checked as every other path's (NaN nodes, unit distance, missing opacity).
#include "vgTestChecks.h"
#include "vtkVGClassifier.h"
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVGRayCastMapper.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "vgTestScenes.h"
#include "vgTestUtilities.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>

int main()
{
  vgtest::Checks expect;

  vtkNew<vtkVGMarschnerLobbSource> source;
  source->SetDimensions(41, 41, 41);
  auto scalarProperty = vgtest::MarschnerLobbProperty(false); // nearest
  vtkNew<vtkVGClassifier> classifier;
  classifier->SetInputConnection(source->GetOutputPort());
  classifier->SetVolumeProperty(scalarProperty);
  classifier->SetOutputScalarTypeToUnsignedChar();
  classifier->Update();

  // The RGBA property: the opacity function maps component 3 (0 … 255) back to [0, 1].
  vtkNew<vtkPiecewiseFunction> identity;
  identity->AddPoint(0, 0.0);
  identity->AddPoint(255, 1.0);
  vtkNew<vtkVolumeProperty> rgbaProperty;
  rgbaProperty->SetScalarOpacity(identity);
  rgbaProperty->SetScalarOpacityUnitDistance(scalarProperty->GetScalarOpacityUnitDistance());
  rgbaProperty->SetInterpolationTypeToNearest();
  rgbaProperty->IndependentComponentsOff();

  vtkNew<vtkVGRayCastMapper> scalarMapper, rgbaMapper;
  scalarMapper->SetInputConnection(source->GetOutputPort());
  rgbaMapper->SetInputConnection(classifier->GetOutputPort());
  for (vtkVGRayCastMapper* m : { scalarMapper.Get(), rgbaMapper.Get() })
  {
    m->SetSampleDistance(0.02);
    m->SetEarlyRayTerminationOpacity(1.0);
  }
  vtkNew<vtkVolume> scalarVolume, rgbaVolume;
  scalarVolume->SetMapper(scalarMapper);
  scalarVolume->SetProperty(scalarProperty);
  rgbaVolume->SetMapper(rgbaMapper);
  rgbaVolume->SetProperty(rgbaProperty);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(scalarVolume);
  vgtest::ObliqueCamera(renderer, false);

  vtkNew<vtkImageData> fromScalars, fromRGBA;
  expect(scalarMapper->RenderToImage(renderer, scalarVolume, 160, 128, fromScalars) == 1,
    "scalars render");
  expect(rgbaMapper->RenderToImage(renderer, rgbaVolume, 160, 128, fromRGBA) == 1, "RGBA renders");
  auto* a = vtkFloatArray::SafeDownCast(fromScalars->GetPointData()->GetScalars());
  auto* b = vtkFloatArray::SafeDownCast(fromRGBA->GetPointData()->GetScalars());
  double worst = 0, sum = 0;
  for (vtkIdType v = 0; v < a->GetNumberOfValues(); ++v)
  {
    const double e = std::abs(double(a->GetValue(v)) - double(b->GetValue(v)));
    worst = std::max(worst, e);
    sum += e;
  }
  std::cout << "classifier -> mapper vs mapper on scalars: max " << 255 * worst << "/255, mean "
            << 255 * sum / a->GetNumberOfValues() << "/255\n";
  expect(vgtest::MaxAbs(fromRGBA) > 0.1, "the RGBA image is not blank");
  // Measured max 0.98/255 (mean 0.045/255): 8-bit rounding of colour and opacity.
  expect(255 * worst <= 2.0, "images agree to 2/255");

  rgbaMapper->SetBlendModeToMaximumIntensity();
  vtkNew<vgtest::MessageObserver> observer;
  rgbaMapper->AddObserver(vtkCommand::ErrorEvent, observer);
  vtkNew<vtkImageData> refused;
  expect(rgbaMapper->RenderToImage(renderer, rgbaVolume, 16, 16, refused) == 0 &&
      observer->ErrorContains("COMPOSITE mode only"),
    "RGBA input in MIP mode is refused");

  // The RGBA path checks its property as every other path does (it skipped the check, so a
  // NaN opacity node reached the table and an infinite unit distance got through): a NaN node,
  // an infinite or zero unit distance, and a never-set opacity function are refused with a
  // message and a blank image; the colour function, which RGBA input does not use, may be unset.
  rgbaMapper->SetBlendModeToComposite();
  auto refusedWith = [&](vtkVolumeProperty* property, const std::string& part)
  {
    rgbaVolume->SetProperty(property);
    observer->Reset();
    vtkNew<vtkImageData> out;
    const int ok = rgbaMapper->RenderToImage(renderer, rgbaVolume, 16, 16, out);
    return ok == 0 && observer->ErrorContains(part) && vgtest::MaxAbs(out) == 0;
  };
  {
    vtkNew<vtkPiecewiseFunction> nanNode;
    nanNode->AddPoint(0, 0.0);
    nanNode->AddPoint(128, std::nan(""));
    nanNode->AddPoint(255, 1.0);
    vtkNew<vtkVolumeProperty> property;
    property->DeepCopy(rgbaProperty);
    property->SetScalarOpacity(nanNode);
    expect(refusedWith(property, "non-finite node"), "RGBA input, a NaN opacity node: refused");
  }
  for (double unit : { std::numeric_limits<double>::infinity(), 0.0 })
  {
    vtkNew<vtkVolumeProperty> property;
    property->DeepCopy(rgbaProperty);
    property->SetScalarOpacityUnitDistance(unit);
    expect(refusedWith(property, "ScalarOpacityUnitDistance must be positive"),
      "RGBA input, unit distance " + std::to_string(unit) + ": refused");
  }
  {
    vtkNew<vtkVolumeProperty> property;
    property->SetScalarOpacityUnitDistance(1.0);
    property->IndependentComponentsOff();
    expect(refusedWith(property, "no scalar opacity transfer function"),
      "RGBA input, no opacity function set: refused");
  }
  rgbaVolume->SetProperty(rgbaProperty);
  observer->Reset();
  vtkNew<vtkImageData> again;
  expect(rgbaMapper->RenderToImage(renderer, rgbaVolume, 16, 16, again) == 1 &&
      observer->Errors == 0 && vgtest::MaxAbs(again) > 0,
    "RGBA input without a colour function renders (the colour is the data's)");

  return expect.Finish();
}
