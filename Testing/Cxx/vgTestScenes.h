/**
 * @file vgTestScenes.h
 * @brief The scenes the C++ tests share, so a test names a scene instead of rebuilding it.
 */
#ifndef vgTestScenes_h
#define vgTestScenes_h

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

namespace vgtest
{

/// Marschner–Lobb (values in [0,1]): a blue → white → red ramp, opacity rising over [0.3, 0.9].
/// Opacity per unit distance 0.1 world units (a tenth of the [-1,1] box), so rays accumulate
/// over many samples without saturating at once.
inline vtkSmartPointer<vtkVolumeProperty> MarschnerLobbProperty(bool linear)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.1, 0.2, 1.0);
  color->AddRGBPoint(0.5, 1.0, 1.0, 1.0);
  color->AddRGBPoint(1.0, 1.0, 0.2, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.3, 0.0);
  opacity->AddPoint(0.9, 0.35);
  opacity->AddPoint(1.0, 0.35);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.1);
  property->SetInterpolationType(linear ? VTK_LINEAR_INTERPOLATION : VTK_NEAREST_INTERPOLATION);
  property->ShadeOff();
  return property;
}

/// A camera looking at the [-1,1]³ box from an oblique direction, clipping range reset.
inline void ObliqueCamera(vtkRenderer* ren, bool parallel)
{
  vtkCamera* camera = ren->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, 0, 6);
  camera->SetViewUp(0, 1, 0);
  camera->Azimuth(35);
  camera->Elevation(25);
  camera->OrthogonalizeViewUp();
  camera->SetViewAngle(30);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(1.6);
  ren->ResetCameraClippingRange();
}

} // namespace vgtest

#endif
