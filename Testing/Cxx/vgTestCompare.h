/**
 * @file vgTestCompare.h
 * @brief Image comparison for the cross-check tests: per-channel difference statistics of two
 * 8-bit RGB images over the pixels either covers, window capture, the display helper's known
 * resampling, and the cross-check scene (ObliqueWindowScene).
 */
#ifndef vgTestCompare_h
#define vgTestCompare_h

#include "vgExampleUtilities.h" // Capture
#include "vgTestScenes.h"       // ObliqueCamera

#include "vtkAbstractVolumeMapper.h"

#include "vtkFixedPointRayCastImage.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>

namespace vgtest
{
/// The per-channel difference of two RGB8 images over the pixels either covers (one
/// definition, shared with the example programs).
using vgexample::Compare;
using vgexample::Difference;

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

/// A volume in a renderer of an offscreen window (OffscreenWindow), seen by ObliqueCamera: the
/// cross-check tests' scene, to which each test gives the mappers it compares.
struct WindowScene
{
  vtkSmartPointer<vtkVolume> Volume;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window;

  /// The window's capture (RGB) of one frame with `mapper` on the volume.
  vtkSmartPointer<vtkImageData> Show(vtkAbstractVolumeMapper* mapper) const
  {
    this->Volume->SetMapper(mapper);
    this->Window->Render();
    return vgexample::Capture(this->Window);
  }
};

inline WindowScene ObliqueWindowScene(vtkVolumeProperty* property, int w, int h, bool parallel)
{
  WindowScene scene;
  scene.Volume = vtkSmartPointer<vtkVolume>::New();
  scene.Volume->SetProperty(property);
  scene.Renderer = vtkSmartPointer<vtkRenderer>::New();
  scene.Renderer->AddVolume(scene.Volume);
  scene.Window = OffscreenWindow(scene.Renderer, w, h);
  ObliqueCamera(scene.Renderer, parallel);
  return scene;
}

/// The window's back buffer as RGB, as the example programs grab it (one definition).
using vgexample::Capture;
}

#endif
