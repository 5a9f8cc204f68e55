/**
 * @file vgTestScenes.h
 * @brief The scenes the C++ tests share, so a test names a scene instead of rebuilding it.
 */
#ifndef vgTestScenes_h
#define vgTestScenes_h

#include "vtkVGMarschnerLobbSource.h"

#include "vgExampleUtilities.h" // MarschnerLobbProperty

#include "vtkAbstractVolumeMapper.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

namespace vgtest
{

/// The Marschner–Lobb signal sampled on n³ points, already updated.
inline vtkSmartPointer<vtkVGMarschnerLobbSource> MarschnerLobbSource(int n)
{
  auto source = vtkSmartPointer<vtkVGMarschnerLobbSource>::New();
  source->SetDimensions(n, n, n);
  source->Update();
  return source;
}

/// A vtkVolume of `mapper` and `property`, the start of every test scene.
inline vtkSmartPointer<vtkVolume> MakeVolume(
  vtkAbstractVolumeMapper* mapper, vtkVolumeProperty* property)
{
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  return volume;
}

/// A white transfer function whose opacity ramps linearly from a0 at x0 to a1 at x1.
inline vtkSmartPointer<vtkVolumeProperty> WhiteRampProperty(
  double x0, double a0, double x1, double a1, double unitDistance = 1.0, bool linear = true)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(x0, 1, 1, 1);
  color->AddRGBPoint(x1, 1, 1, 1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(x0, a0);
  opacity->AddPoint(x1, a1);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(unitDistance);
  property->SetInterpolationType(linear ? VTK_LINEAR_INTERPOLATION : VTK_NEAREST_INTERPOLATION);
  return property;
}

/// The transfer functions of the table and classifier tests over the data range [lo, hi], with
/// what makes a table hard: nodes at fractions 0.1 … 0.9 of the range (so the data reach past
/// the functions on both sides), the same outermost nodes for both functions (so that with
/// `clamping` off their jumps sit at the table's ends), a curved colour segment (midpoint 0.3,
/// sharpness 0.4) and an opacity ramp over 1 % of the range. With `gray`, the colour is a
/// one-component ramp from 0.9 down to 0.1 instead.
inline vtkSmartPointer<vtkVolumeProperty> CurvedRampProperty(
  double lo, double hi, bool clamping, bool gray = false)
{
  auto at = [&](double f)
  {
    return lo + f * (hi - lo);
  };
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  if (gray)
  {
    vtkNew<vtkPiecewiseFunction> ramp;
    ramp->AddPoint(at(0.1), 0.9);
    ramp->AddPoint(at(0.9), 0.1);
    ramp->SetClamping(clamping);
    property->SetColor(ramp);
  }
  else
  {
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(at(0.1), 0.0, 0.0, 0.2);
    color->AddRGBPoint(at(0.3), 1.0, 0.3, 0.0, 0.3, 0.4);
    color->AddRGBPoint(at(0.6), 0.2, 1.0, 0.5);
    color->AddRGBPoint(at(0.9), 1.0, 1.0, 1.0);
    color->SetClamping(clamping);
    property->SetColor(color);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(at(0.1), 0.05);
  opacity->AddPoint(at(0.4), 0.1);
  opacity->AddPoint(at(0.41), 0.8);
  opacity->AddPoint(at(0.7), 0.3, 0.5, 0.5);
  opacity->AddPoint(at(0.9), 0.6);
  opacity->SetClamping(clamping);
  property->SetScalarOpacity(opacity);
  return property;
}

/// An n³ float volume holding `value` everywhere.
inline vtkSmartPointer<vtkImageData> FloatCube(int n, double value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(VTK_FLOAT, 1);
  vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars())->FillValue(value);
  return image;
}

/// The Marschner–Lobb property the examples use too (vgExampleUtilities.h).
using vgexample::MarschnerLobbProperty;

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

/**
 * A camera on the +z side of `bounds`, `above` world units beyond their top face, looking down
 * −z at their centre, y up; parallel scale 0.6 of their height; clipping range [nearZ, farZ].
 */
inline void LookDownZ(
  vtkRenderer* ren, const double bounds[6], double above, bool parallel, double nearZ, double farZ)
{
  const double cx = 0.5 * (bounds[0] + bounds[1]), cy = 0.5 * (bounds[2] + bounds[3]);
  vtkCamera* camera = ren->GetActiveCamera();
  camera->SetFocalPoint(cx, cy, 0.5 * (bounds[4] + bounds[5]));
  camera->SetPosition(cx, cy, bounds[5] + above);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(0.6 * (bounds[3] - bounds[2]));
  camera->SetClippingRange(nearZ, farZ);
}

} // namespace vgtest

#endif
