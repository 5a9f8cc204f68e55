/**
 * @file vgTestCompare.h
 * @brief Image comparison for the cross-check tests: per-channel difference statistics of two
 * 8-bit RGB images over the pixels either covers, window capture, and the display helper's
 * known resampling.
 */
#ifndef vgTestCompare_h
#define vgTestCompare_h

#include "vgExampleUtilities.h" // Capture

#include "vtkFixedPointRayCastImage.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>

namespace vgtest
{
struct Difference
{
  double Mean = 0, RMS = 0, Max = 0, FractionOver8 = 0;
  vtkIdType Covered = 0;
};

// Per-channel difference of two RGB8 images over the pixels that either image covers.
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

// What vtkRayCastImageDisplayHelper shows of an image when it draws the rectangle `drawn`
// (x0, y0, x1, y1; the whole image when null) of N x M pixels: its quad spans the rectangle
// while its texture coordinates run from the first to the last texel centre, so the
// rectangle's pixel p samples its texel position (p + 0.5)(N - 1)/N (a scale of (N-1)/N about
// the rectangle's centre: no shift in the middle, half a pixel at the borders), linearly
// filtered; pixels outside it keep their (transparent) values. vtkFixedPointVolumeRayCastMapper
// draws its images through that helper, over the rectangle FixedPointDrawn gives; the
// cross-check tests pass our image through the same model to compare the two renderings, not
// VTK's display with ours (our mappers show their pixels unchanged). The benchmark does not use
// it: there VTK's display error is VTK's error, as a user sees it.
inline vtkSmartPointer<vtkImageData> AsDisplayed(vtkImageData* rgb8, const int* drawn = nullptr)
{
  int dims[3];
  rgb8->GetDimensions(dims);
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(rgb8);
  vtkUnsignedCharArray* in = vtkUnsignedCharArray::SafeDownCast(rgb8->GetPointData()->GetScalars());
  vtkUnsignedCharArray* o = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetScalars());
  const int nc = in->GetNumberOfComponents();
  const int r0 = drawn ? drawn[0] : 0, r1 = drawn ? drawn[1] : 0;
  const int n[2] = { drawn ? drawn[2] - drawn[0] + 1 : dims[0],
    drawn ? drawn[3] - drawn[1] + 1 : dims[1] };
  for (int j = 0; j < n[1]; ++j)
  {
    const double sy = (j + 0.5) * (n[1] - 1) / n[1];
    const int y0 = std::max(std::min(static_cast<int>(sy), n[1] - 2), 0);
    const double wy = n[1] > 1 ? sy - y0 : 0.0;
    for (int i = 0; i < n[0]; ++i)
    {
      const double sx = (i + 0.5) * (n[0] - 1) / n[0];
      const int x0 = std::max(std::min(static_cast<int>(sx), n[0] - 2), 0);
      const double wx = n[0] > 1 ? sx - x0 : 0.0;
      for (int c = 0; c < nc; ++c)
      {
        auto at = [&](int x, int y)
        {
          x = std::min(x, n[0] - 1);
          y = std::min(y, n[1] - 1);
          return double(in->GetValue(nc * ((x + r0) + dims[0] * (y + r1)) + c));
        };
        const double v = (1 - wy) * ((1 - wx) * at(x0, y0) + wx * at(x0 + 1, y0)) +
          wy * ((1 - wx) * at(x0, y0 + 1) + wx * at(x0 + 1, y0 + 1));
        o->SetValue(nc * ((i + r0) + dims[0] * (j + r1)) + c, static_cast<unsigned char>(v + 0.5));
      }
    }
  }
  return out;
}

/// The viewport pixels (x0, y0, x1, y1) of vtkFixedPointVolumeRayCastMapper's last image (its
/// in-use image at its origin; image sample distance 1), which its display helper resampled.
inline void FixedPointDrawn(vtkFixedPointVolumeRayCastMapper* mapper, int drawn[4])
{
  vtkFixedPointRayCastImage* image = mapper->GetRayCastImage();
  const int* origin = image->GetImageOrigin();
  const int* inUse = image->GetImageInUseSize();
  drawn[0] = origin[0];
  drawn[1] = origin[1];
  drawn[2] = origin[0] + inUse[0] - 1;
  drawn[3] = origin[1] + inUse[1] - 1;
}

/// An offscreen window of w x h pixels without multisampling (so captures compare pixel for
/// pixel), showing `renderer` with a black background.
inline vtkSmartPointer<vtkRenderWindow> OffscreenWindow(vtkRenderer* renderer, int w, int h)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  renderer->SetBackground(0, 0, 0);
  window->SetSize(w, h);
  window->SetMultiSamples(0);
  window->OffScreenRenderingOn();
  window->AddRenderer(renderer);
  return window;
}

/// The window's back buffer as RGB, as the example programs grab it (one definition).
using vgexample::Capture;
}

#endif
