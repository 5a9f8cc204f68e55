/**
 * @file vgRGBARayCaster.h
 * @brief The ray caster for dependent RGBA volumes (already classified voxels, composite mode).
 */
#ifndef vgRGBARayCaster_h
#define vgRGBARayCaster_h

#include "vgCompositing.h"
#include "vgRayCastSettings.h"
#include "vgRayContext.h"
#include "vgRayGeometry.h"
#include "vgTransferTable.h"
#include "vgTrilinear.h"
#include "vgTypes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace vg
{

/**
 * Dependent 4-component volumes (IndependentComponents off: RGBA voxels, as vtkVGClassifier
 * writes them), composite mode. Each sample interpolates the 4 components (nearest or
 * trilinear); its colour is components 0–2 times ColorScale (1/255 for unsigned char, 1 for
 * float, clamped to [0, 1]) and its opacity the scalar-opacity table applied to component 3,
 * step-corrected, as VTK's mappers treat such data. Front-to-back with early termination, or
 * back-to-front; cropping and clipping as for scalars. No shading and no space leaping here.
 */
template <typename T>
class RGBARayCaster
{
public:
  RGBARayCaster(const T* data, const std::int64_t dims[3], const TransferTable& alphaTable,
    double colorScale, const RayCastSettings& settings, const RayCastGeometry& geometry)
    : Data(data)
    , Cells(dims, 4)
    , Table(alphaTable)
    , ColorScale(colorScale)
    , Settings(settings)
    , Geometry(geometry)
  {
  }

  RGBA Cast(
    const Ray& worldRay, const Interval& clip, std::int64_t& samples, RayScratch& scratch) const
  {
    Ray ray;
    const Interval inside = RayInterval(this->Geometry, worldRay, clip, ray);
    scratch.HitT = std::numeric_limits<double>::quiet_NaN();
    AccumulatedRGBA pixel;
    if (inside.IsEmpty())
    {
      return pixel.ToFloat();
    }
    const double ds = this->Settings.SampleDistance;
    const double steps = std::ceil(inside.Length() / ds);
    const std::int64_t n = steps > 0 ? static_cast<std::int64_t>(steps) : 0;
    const SampleLattice lattice{ inside.Near, inside.Far, ds, n, 0.5 }; // composite: midpoints
    auto sample = [&](std::int64_t k, RGBA& rgba)
    {
      const double t = lattice.T(k);
      const Vec3 p = ray.Origin + t * ray.Direction;
      if (this->Geometry.Cropped(p))
      {
        return false;
      }
      double v[4];
      this->Interpolate(p, v);
      double c;
      if (!std::isfinite(v[0] + v[1] + v[2]) || !this->Table.Coordinate(v[3], c))
      {
        return false;
      }
      const double length = lattice.Length(k);
      const double alpha = length < ds
        ? this->Table
            .PartialStepColor(c, length / this->Settings.UnitDistance, this->Settings.ExactOpacity)
            .A
        : this->Table.StepColor(c).A;
      auto unit = [this](double x)
      {
        const double y = x * this->ColorScale;
        return y < 0 ? 0.0 : (y > 1 ? 1.0 : y);
      };
      rgba = RGBA{ static_cast<float>(alpha * unit(v[0])), static_cast<float>(alpha * unit(v[1])),
        static_cast<float>(alpha * unit(v[2])), static_cast<float>(alpha) };
      return true;
    };
    if (this->Settings.FrontToBack)
    {
      for (std::int64_t k = 0; k < n; ++k)
      {
        ++samples;
        RGBA rgba;
        if (sample(k, rgba) && rgba.A > 0.0f)
        {
          if (pixel.A == 0.0)
          {
            scratch.HitT = lattice.T(k);
          }
          CompositeFrontToBack(pixel, rgba);
          if (pixel.A >= this->Settings.TerminationOpacity)
          {
            break;
          }
        }
      }
    }
    else
    {
      for (std::int64_t k = n - 1; k >= 0; --k)
      {
        ++samples;
        RGBA rgba;
        if (sample(k, rgba) && rgba.A > 0.0f)
        {
          CompositeBackToFront(pixel, rgba);
          scratch.HitT = lattice.T(k);
        }
      }
    }
    return pixel.ToFloat();
  }

private:
  /// The 4 components at p: the nearest voxel's, or trilinear in each component.
  void Interpolate(const Vec3& p, double v[4]) const
  {
    if (!this->Settings.Linear)
    {
      const T* d = this->Data + this->Cells.NearestOffset(p);
      for (int c = 0; c < 4; ++c)
      {
        v[c] = static_cast<double>(d[c]);
      }
      return;
    }
    double w[3];
    const T* d = this->Data + this->Cells.CellBase(p, w);
    const std::int64_t* offset = this->Cells.GetCornerOffsets();
    for (int c = 0; c < 4; ++c)
    {
      double corner[8];
      for (int k = 0; k < 8; ++k)
      {
        corner[k] = static_cast<double>(d[c + offset[k]]);
      }
      v[c] = Trilinear(corner, w);
    }
  }

  const T* Data;
  CellLattice Cells; ///< 4 components per voxel
  const TransferTable& Table;
  double ColorScale;
  const RayCastSettings& Settings;
  const RayCastGeometry& Geometry;
};

} // namespace vg

#endif
