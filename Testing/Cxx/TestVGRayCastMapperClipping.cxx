// Guards clipping planes, cropping and intermixing with opaque geometry against closed forms.
// A constant box (opacity a per unit length) seen along its axis composites to
// 1 - (1 - a)^L over the chord L that remains: clipping planes and the cropping sub-volume cut
// the chord exactly (per ray), general cropping regions per sample (error below a·Δs), and an
// opaque polygon through the box in the same window must stop the rays at its depth, the
// volume in front blending over the polygon's colour.
#include "vgTestChecks.h"
#include "vgTestScenes.h"
#include "vtkVGRayCastMapper.h"

#include "vgTestCompare.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
vgtest::Checks Expect;
const double a = 0.1;
double Composite(double chord)
{
  return 1.0 - std::pow(1.0 - a, chord);
}
}

int main()
{
  // 11³ voxels of spacing 1: the box is [0, 10]³.
  vtkNew<vtkImageData> box;
  box->SetDimensions(11, 11, 11);
  box->AllocateScalars(VTK_FLOAT, 1);
  vtkFloatArray::SafeDownCast(box->GetPointData()->GetScalars())->FillValue(0.5f);
  vtkNew<vtkColorTransferFunction> white;
  white->AddRGBPoint(0, 1, 1, 1);
  white->AddRGBPoint(1, 1, 1, 1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, a);
  opacity->AddPoint(1, a);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(white);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();

  vtkNew<vtkVGRayCastMapper> mapper;
  mapper->SetInputData(box);
  mapper->SetSampleDistance(0.3);
  mapper->SetEarlyRayTerminationOpacity(1.0);
  auto volume = vgtest::MakeVolume(mapper, property);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  renderer->AddVolume(volume);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(5, 5, 5);
  camera->SetPosition(5, 5, 40);
  camera->SetViewUp(0, 1, 0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(8);
  camera->SetClippingRange(1, 100);

  auto centreAlpha = [&]()
  {
    vtkNew<vtkImageData> out;
    mapper->RenderToImage(renderer, volume, 21, 21, out);
    return static_cast<double>(
      vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars())->GetComponent(220, 3));
  };
  Expect(std::abs(centreAlpha() - Composite(10)) < 2e-6, "no clipping: the full chord of 10");

  // Clipping planes: keep z >= 4 (chord 6), then also z <= 8.5 (chord 4.5).
  vtkNew<vtkPlane> above;
  above->SetOrigin(0, 0, 4);
  above->SetNormal(0, 0, 1);
  mapper->AddClippingPlane(above);
  double got = centreAlpha();
  Expect(std::abs(got - Composite(6)) < 2e-6,
    "clipping plane z >= 4: alpha " + std::to_string(got) + " == " + std::to_string(Composite(6)));
  vtkNew<vtkPlane> below;
  below->SetOrigin(0, 0, 8.5);
  below->SetNormal(0, 0, -1);
  mapper->AddClippingPlane(below);
  got = centreAlpha();
  Expect(std::abs(got - Composite(4.5)) < 2e-6,
    "two clipping planes 4 <= z <= 8.5: alpha " + std::to_string(got) +
      " == " + std::to_string(Composite(4.5)));
  mapper->RemoveAllClippingPlanes();

  // Cropping sub-volume z in [2, 7] (x, y uncropped): chord 5, exactly.
  mapper->CroppingOn();
  mapper->SetCroppingRegionPlanes(-1, 11, -1, 11, 2, 7);
  mapper->SetCroppingRegionFlagsToSubVolume();
  got = centreAlpha();
  Expect(std::abs(got - Composite(5)) < 2e-6,
    "cropping sub-volume 2 <= z <= 7: alpha " + std::to_string(got) +
      " == " + std::to_string(Composite(5)));
  // Inverted: everything but the sub-volume, per sample: z in [0, 2) and (7, 10], chord 5.
  mapper->SetCroppingRegionFlags(0x7ffdfff); // every region but the centre one (bit 13)
  mapper->SetSampleDistance(0.001);
  got = centreAlpha();
  Expect(std::abs(got - Composite(5)) < 2e-4,
    "inverted cropping (per sample, ds 0.001): alpha " + std::to_string(got) +
      " == " + std::to_string(Composite(5)));
  mapper->CroppingOff();
  mapper->SetSampleDistance(0.3);

  // Camera inside the box, near plane inside it too: the centre ray starts on the near plane
  // (z = 5 - 0.5) and leaves at z = 0, chord 4.5; orthographic and perspective.
  for (bool parallel : { true, false })
  {
    camera->SetPosition(5, 5, 5);
    camera->SetFocalPoint(5, 5, 0);
    camera->SetParallelProjection(parallel);
    camera->SetClippingRange(0.5, 100);
    got = centreAlpha();
    Expect(std::abs(got - Composite(4.5)) < 2e-6,
      std::string(parallel ? "ortho" : "persp") + " camera inside, near plane at 0.5: alpha " +
        std::to_string(got) + " == " + std::to_string(Composite(4.5)));
  }
  camera->SetFocalPoint(5, 5, 5);
  camera->SetPosition(5, 5, 40);
  camera->ParallelProjectionOn();
  camera->SetClippingRange(1, 100);

  // Intermixing: an opaque, unlit blue square at z = 5 across the box, drawn in the window.
  vtkNew<vtkPlaneSource> square;
  square->SetOrigin(-2, -2, 5);
  square->SetPoint1(12, -2, 5);
  square->SetPoint2(-2, 12, 5);
  vtkNew<vtkPolyDataMapper> squareMapper;
  squareMapper->SetInputConnection(square->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(squareMapper);
  actor->GetProperty()->SetColor(0, 0, 1);
  actor->GetProperty()->LightingOff();
  renderer->AddActor(actor);
  auto window = vgtest::OffscreenWindow(renderer, 21, 21);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  const double front = Composite(5); // only the half in front of the square
  const double red = rgb->GetComponent(220, 0), blue = rgb->GetComponent(220, 2);
  Expect(std::abs(red - 255 * front) <= 1.5,
    "volume in front of the square: red " + std::to_string(red) +
      " == 255 (1-(1-a)^5) = " + std::to_string(255 * front));
  Expect(std::abs(blue - 255 * (front + (1 - front))) <= 1.5,
    "square seen through it: blue " + std::to_string(blue) + " == 255");
  Expect(std::abs(red - 255 * Composite(10)) > 20, "the half behind the square is not drawn");

  return Expect.Finish();
}
