// Guards against popping: as the camera turns past the diagonal where the major axis nearest
// the view direction changes, axis-aligned sheets (Westover) re-slice the volume along another
// axis and the image jumps; image-aligned sheets (Mueller–Crawfis) slice along the view and
// must not. A rotation in 1° steps across the x/z switch (azimuth 45°) is rendered in both
// modes; popping is the frame-to-frame change at the switch divided by the median change of
// the other steps (1 means the switch step is like any other). The test also requires the
// axis-aligned ratio to show the jump, so it would notice if it could no longer see popping.
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVGSplatMapper.h"

#include "vgTestScenes.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace
{
// RMS difference of two RGBA float images over the RGB channels.
double Change(vtkImageData* a, vtkImageData* b)
{
  auto* pa = vtkFloatArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkFloatArray::SafeDownCast(b->GetPointData()->GetScalars());
  double sum = 0;
  const vtkIdType n = pa->GetNumberOfTuples();
  for (vtkIdType p = 0; p < n; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double d = pa->GetTypedComponent(p, c) - pb->GetTypedComponent(p, c);
      sum += d * d;
    }
  }
  return std::sqrt(sum / (3.0 * n));
}

// Frame-to-frame changes over azimuth 39° … 51° (view along -z turned about y).
struct Rotation
{
  std::vector<double> Changes; // Changes[k]: frame k to k + 1
  double SwitchChange = 0;     // the step from 44.5° to 45.5°
  double Ratio = 0;
};

Rotation Rotate(int splatMode)
{
  vtkNew<vtkVGMarschnerLobbSource> source;
  source->SetDimensions(25, 25, 25);
  vtkNew<vtkVGSplatMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->SetSplatMode(splatMode);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  // Nearly opaque layers: sheet order matters most where each sheet hides the next.
  auto property = vgtest::MarschnerLobbProperty(true);
  property->SetScalarOpacityUnitDistance(0.01);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> ren;
  vtkCamera* camera = ren->GetActiveCamera();
  Rotation r;
  vtkSmartPointer<vtkImageData> previous;
  // Angles offset by half a degree so that no frame sits exactly on the diagonal.
  for (double azimuth = 38.5; azimuth <= 51.5; azimuth += 1.0)
  {
    const double a = azimuth * M_PI / 180.0;
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(6 * std::sin(a), 0, 6 * std::cos(a));
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(30);
    ren->ResetCameraClippingRange();
    auto image = vtkSmartPointer<vtkImageData>::New();
    mapper->RenderToImage(ren, volume, 96, 96, image);
    if (previous)
    {
      const double change = Change(previous, image);
      if (azimuth > 45.0 && azimuth - 1.0 < 45.0)
      {
        r.SwitchChange = change;
      }
      else
      {
        r.Changes.push_back(change);
      }
    }
    previous = image;
  }
  std::vector<double> sorted = r.Changes;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  r.Ratio = median > 0 ? r.SwitchChange / median : 0.0;
  return r;
}
} // namespace

int main()
{
  const Rotation axis = Rotate(vtkVGSplatMapper::AXIS_ALIGNED_SHEETS);
  const Rotation image = Rotate(vtkVGSplatMapper::IMAGE_ALIGNED_SHEETS);
  const Rotation ewa = Rotate(vtkVGSplatMapper::EWA);
  std::cout << "switch change / median change: axis-aligned " << axis.Ratio << " ("
            << axis.SwitchChange * 255 << "/255), image-aligned " << image.Ratio << " ("
            << image.SwitchChange * 255 << "/255), EWA " << ewa.Ratio << "\n";
  int failures = 0;
  // Measured: axis-aligned 2.72 (a 6.7/255 RMS jump), image-aligned 0.99 (2.5/255, like every
  // other 1° step), EWA 1.09. A ratio of 2 means the switch step changes the image twice as much
  // as a typical step: axis-aligned must show that, image-aligned and EWA must stay below 1.5.
  if (!(axis.Ratio > 2.0))
  {
    std::cout << "FAILED: axis-aligned sheets should pop at the major-axis switch\n";
    ++failures;
  }
  if (!(image.Ratio < 1.5))
  {
    std::cout << "FAILED: image-aligned sheets pop at the major-axis switch\n";
    ++failures;
  }
  if (!(ewa.Ratio < 1.5))
  {
    std::cout << "FAILED: EWA pops at the major-axis switch\n";
    ++failures;
  }
  std::cout << (failures ? "FAILED" : "PASSED") << "\n";
  return failures ? 1 : 0;
}
