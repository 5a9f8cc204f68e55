/**
 * @file vgExampleUtilities.h
 * @brief What the example programs share: grabbing the render window, timing frames, comparing
 * two captures, the head's transfer function and the benchmarks' camera.
 */
#ifndef vgExampleUtilities_h
#define vgExampleUtilities_h

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vgexample
{

/// The window's back buffer as RGB, deep-copied (the grab filter is reused by VTK otherwise).
inline vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

/// What Compare measures.
struct Difference
{
  double Mean = 0, RMS = 0, Max = 0, FractionOver8 = 0;
  vtkIdType Covered = 0;
};

/// Per-channel difference (in 8-bit levels) of two RGB8 images of one size over the pixels
/// either image covers (a channel above 2 in either): mean, RMS and maximum over those pixels'
/// channels, and the fraction of them with a channel off by more than 8.
inline Difference Compare(vtkImageData* a, vtkImageData* b)
{
  vtkUnsignedCharArray* x = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  vtkUnsignedCharArray* y = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  const int nx = x->GetNumberOfComponents(), ny = y->GetNumberOfComponents();
  Difference d;
  double sum = 0, sum2 = 0;
  vtkIdType over = 0;
  for (vtkIdType p = 0; p < x->GetNumberOfTuples(); ++p)
  {
    bool covered = false;
    for (int c = 0; c < 3; ++c)
    {
      covered = covered || x->GetValue(nx * p + c) > 2 || y->GetValue(ny * p + c) > 2;
    }
    if (!covered)
    {
      continue;
    }
    ++d.Covered;
    double worst = 0;
    for (int c = 0; c < 3; ++c)
    {
      const double e = std::abs(double(x->GetValue(nx * p + c)) - double(y->GetValue(ny * p + c)));
      sum += e;
      sum2 += e * e;
      worst = std::max(worst, e);
    }
    d.Max = std::max(d.Max, worst);
    over += worst > 8 ? 1 : 0;
  }
  const double n = 3.0 * std::max<vtkIdType>(d.Covered, 1);
  d.Mean = sum / n;
  d.RMS = std::sqrt(sum2 / n);
  d.FractionOver8 = static_cast<double>(over) / std::max<vtkIdType>(d.Covered, 1);
  return d;
}

/// The demo's and vgSpeed's property for the ch2 head (T1 MRI, 0 … 255): air and noise
/// transparent, soft tissue faint and warm, bright tissue opaque; unit distance 1 mm, trilinear,
/// unshaded.
inline vtkSmartPointer<vtkVolumeProperty> HeadProperty()
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(60, 0.55, 0.25, 0.15);
  color->AddRGBPoint(100, 0.9, 0.6, 0.45);
  color->AddRGBPoint(160, 1.0, 0.9, 0.8);
  color->AddRGBPoint(255, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(45, 0.0);
  opacity->AddPoint(90, 0.08);
  opacity->AddPoint(150, 0.5);
  opacity->AddPoint(255, 0.8);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(1.0);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  return property;
}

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

/// The benchmarks' camera (vgBench, vgSpeed): 4.2 times the volume's largest extent from its
/// centre, azimuth 30° and elevation 10° from the +y axis with +z up; perspective with a 20°
/// view angle, or parallel with a scale of 0.78 extents (the volume fills most of the view).
inline void BenchCamera(vtkRenderer* renderer, vtkVolume* volume, bool parallel)
{
  double b[6];
  volume->GetBounds(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double extent = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0], c[1] + 4.2 * extent, c[2]);
  camera->SetViewUp(0, 0, 1);
  camera->Azimuth(30);
  camera->Elevation(10);
  camera->OrthogonalizeViewUp();
  camera->SetViewAngle(20);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(0.78 * extent);
  renderer->ResetCameraClippingRange();
}

/// Wall times of `frames` renders after one warm-up render (tables, blocks, textures), sorted.
inline std::vector<double> TimeFrames(vtkRenderWindow* window, int frames)
{
  window->Render();
  std::vector<double> times;
  for (int f = 0; f < frames; ++f)
  {
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    window->Render();
    timer->StopTimer();
    times.push_back(timer->GetElapsedTime());
  }
  std::sort(times.begin(), times.end());
  return times;
}

} // namespace vgexample

#endif
