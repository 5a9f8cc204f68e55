// Guards what a user sees: every window pixel a mapper draws must be the pixel its
// RenderToImage computes for the same camera, rounded to 8 bits and composited over what the
// window held, within 1/255 per channel. vtkRayCastImageDisplayHelper, which the mappers used
// to draw with, magnifies an N-pixel image by N/(N-1) about its centre and filters it linearly:
// off by tens of levels on every silhouette, which this test reports as a failure.
//
// For each mapper (ray caster, splatter, reference) and each camera (parallel, perspective) the
// same volume is drawn into viewports of even and odd sizes, the whole window and a viewport at
// an offset, over a black and a grey background, and with opaque geometry in the scene: a red
// polygon in front of part of the volume (it must hide it: the window shows pure red there) and
// a blue one behind all of it (the volume composites over it; the ray caster reads the depth
// buffer in this case, its intermixing path).
//
// usage: TestVGWindowDisplay
#include "vgTestChecks.h"
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVGRayCastMapper.h"
#include "vtkVGReferenceMapper.h"
#include "vtkVGSplatMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"

#include "vgTestCompare.h"
#include "vgTestScenes.h"
#include "vgTestUtilities.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
struct Case
{
  int Window[2];
  double Viewport[4];
  double Background[3];
  bool Geometry;
};

/// A flat-coloured (unlit) rectangle in the camera's view plane at `distance` from the focal
/// point towards the camera (negative: behind it), spanning [r0, r1] x [u0, u1] in the
/// camera's right and up directions.
vtkSmartPointer<vtkActor> ViewPlane(vtkCamera* camera, double distance, double r0, double r1,
  double u0, double u1, const double color[3])
{
  double f[3], d[3], u[3], r[3];
  camera->GetFocalPoint(f);
  camera->GetDirectionOfProjection(d);
  camera->GetViewUp(u);
  vtkMath::Cross(d, u, r);
  auto at = [&](double a, double b, double* p)
  {
    for (int k = 0; k < 3; ++k)
    {
      p[k] = f[k] - distance * d[k] + a * r[k] + b * u[k];
    }
  };
  double o[3], p1[3], p2[3];
  at(r0, u0, o);
  at(r1, u0, p1);
  at(r0, u1, p2);
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(o);
  plane->SetPoint1(p1);
  plane->SetPoint2(p2);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  actor->GetProperty()->LightingOff();
  return actor;
}

unsigned char Byte(double v)
{
  v = std::min(std::max(v, 0.0), 1.0);
  return static_cast<unsigned char>(v * 255.0 + 0.5);
}
} // namespace

int main(int, char*[])
{
  vgtest::Checks expect;

  auto source = vgtest::MarschnerLobbSource(41);

  vtkNew<vtkVGRayCastMapper> rayCaster;
  rayCaster->SetSampleDistance(0.02);
  vtkNew<vtkVGSplatMapper> splatter;
  vtkNew<vtkVGReferenceMapper> reference;
  reference->SetMaxRefinements(0); // the display is under test, not convergence: one pass
  vtkVolumeMapper* mappers[3] = { rayCaster, splatter, reference };
  const char* names[3] = { "vtkVGRayCastMapper", "vtkVGSplatMapper", "vtkVGReferenceMapper" };
  for (vtkVolumeMapper* m : mappers)
  {
    m->SetInputConnection(source->GetOutputPort());
  }

  vtkNew<vtkVolume> volume;
  vtkNew<vtkRenderer> renderer;
  auto renderToImage = [&](int mapper, const int size[2], vtkImageData* out)
  {
    switch (mapper)
    {
      case 0:
        return rayCaster->RenderToImage(renderer, volume, size[0], size[1], out) == 1;
      case 1:
        return splatter->RenderToImage(renderer, volume, size[0], size[1], out) == 1;
      default:
        return reference->RenderToImage(renderer, volume, size[0], size[1], out) == 1;
    }
  };
  volume->SetProperty(vgtest::MarschnerLobbProperty(true));
  // One window for the whole test (many windows exhaust the X server); resized per case.
  auto window = vgtest::OffscreenWindow(renderer, 96, 72);

  const Case cases[] = {
    { { 96, 72 }, { 0, 0, 1, 1 }, { 0, 0, 0 }, false },               // even, whole window
    { { 97, 73 }, { 0, 0, 1, 1 }, { 0, 0, 0 }, false },               // odd, whole window
    { { 131, 103 }, { 0.13, 0.21, 0.88, 0.94 }, { 0, 0, 0 }, false }, // a viewport at an offset
    { { 97, 73 }, { 0, 0, 1, 1 }, { 0.2, 0.35, 0.5 }, false },        // over a grey background
    { { 110, 81 }, { 0.05, 0.1, 0.95, 1 }, { 0, 0, 0 }, true },       // with opaque geometry
  };
  const double red[3] = { 1, 0, 0 }, blue[3] = { 0, 0, 0.6 };

  for (int mi = 0; mi < 3; ++mi)
  {
    volume->SetMapper(mappers[mi]);
    for (int parallel = 1; parallel >= 0; --parallel)
    {
      for (const Case& c : cases)
      {
        std::ostringstream label;
        label << names[mi] << (parallel ? " parallel" : " perspective") << ", window "
              << c.Window[0] << " x " << c.Window[1] << ", viewport " << c.Viewport[0] << " "
              << c.Viewport[1] << " " << c.Viewport[2] << " " << c.Viewport[3]
              << (c.Background[0] > 0 ? ", grey background" : "")
              << (c.Geometry ? ", opaque geometry in front and behind" : "");
        window->SetSize(c.Window[0], c.Window[1]);
        renderer->SetViewport(c.Viewport[0], c.Viewport[1], c.Viewport[2], c.Viewport[3]);
        renderer->SetBackground(c.Background[0], c.Background[1], c.Background[2]);
        renderer->RemoveAllViewProps();
        renderer->AddVolume(volume);
        vgtest::ObliqueCamera(renderer, parallel != 0);
        if (c.Geometry)
        {
          vtkCamera* camera = renderer->GetActiveCamera();
          renderer->AddActor(ViewPlane(camera, 2.5, -4, -0.4, -4, 4, red));
          renderer->AddActor(ViewPlane(camera, -2.5, -6, 6, -6, 6, blue));
          renderer->ResetCameraClippingRange();
        }

        // What the window holds without the volume: the background and the geometry.
        volume->VisibilityOff();
        window->Render();
        auto under = vgtest::Capture(window);
        volume->VisibilityOn();
        window->Render();
        auto shown = vgtest::Capture(window);

        int size[2], origin[2];
        renderer->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
        vtkNew<vtkImageData> computed;
        if (!renderToImage(mi, size, computed))
        {
          expect(false, label.str() + ": RenderToImage succeeds");
          continue;
        }
        auto* rgba = vtkFloatArray::SafeDownCast(computed->GetPointData()->GetScalars());
        auto* window8 = vtkUnsignedCharArray::SafeDownCast(shown->GetPointData()->GetScalars());
        auto* under8 = vtkUnsignedCharArray::SafeDownCast(under->GetPointData()->GetScalars());
        // Every viewport pixel: the computed pixel over what the window held, in 8 bits (the
        // framebuffer blends the 8-bit texel with the 8-bit window: s + (1 - a) d), except
        // where opaque geometry lies in front of the volume (the red polygon), which hides it.
        double worst = 0;
        vtkIdType covered = 0, hidden = 0, worstPixel = -1;
        for (int j = 0; j < size[1]; ++j)
        {
          for (int i = 0; i < size[0]; ++i)
          {
            const vtkIdType p = static_cast<vtkIdType>(j) * size[0] + i;
            const vtkIdType w = static_cast<vtkIdType>(origin[1] + j) * c.Window[0] + origin[0] + i;
            const bool inFront = c.Geometry && under8->GetTypedComponent(w, 0) == 255 &&
              under8->GetTypedComponent(w, 2) == 0;
            const unsigned char alpha = Byte(rgba->GetTypedComponent(p, 3));
            covered += alpha > 0 ? 1 : 0;
            hidden += inFront && alpha > 0 ? 1 : 0;
            for (int k = 0; k < 3; ++k)
            {
              const double d = under8->GetTypedComponent(w, k);
              const double expected =
                inFront ? d : Byte(rgba->GetTypedComponent(p, k)) + (1.0 - alpha / 255.0) * d;
              const double e = std::abs(window8->GetTypedComponent(w, k) - expected);
              if (e > worst)
              {
                worst = e;
                worstPixel = p;
              }
            }
          }
        }
        std::ostringstream what;
        what << label.str() << ": every viewport pixel is the computed one (worst " << worst
             << "/255";
        if (worstPixel >= 0 && worst > 1.0)
        {
          what << " at pixel " << worstPixel % size[0] << ", " << worstPixel / size[0];
        }
        what << ", " << covered << " covered pixels)";
        expect(worst <= 1.0 && covered > size[0] * size[1] / 8, what.str());
        if (c.Geometry)
        {
          expect(hidden > 100, label.str() + ": the red polygon hides part of the volume");
        }
      }
    }
  }
  return expect.Finish();
}
