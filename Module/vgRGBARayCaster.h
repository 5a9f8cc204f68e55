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
#include "vgTypes.h"
#include "vgVolumeSampler.h" // ClampedCell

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
    , Table(alphaTable)
    , ColorScale(colorScale)
    , Settings(settings)
    , Geometry(geometry)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Last[a] = dims[a] - 1;
      this->LastCell[a] = dims[a] > 1 ? dims[a] - 2 : 0;
    }
    this->Stride[0] = 4;
    this->Stride[1] = 4 * dims[0];
    this->Stride[2] = 4 * dims[0] * dims[1];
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
    std::int64_t base = 0;
    double w[3];
    std::int64_t step[3];
    for (int a = 0; a < 3; ++a)
    {
      if (!this->Settings.Linear)
      {
        base += ClampedCell(p[a] + 0.5, this->Last[a]) * this->Stride[a];
        continue;
      }
      const std::int64_t i = ClampedCell(p[a], this->LastCell[a]);
      const double f = p[a] - static_cast<double>(i);
      w[a] = this->Last[a] == 0 ? 0.0 : (f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f));
      step[a] = this->Last[a] == 0 ? 0 : this->Stride[a];
      base += i * this->Stride[a];
    }
    const T* d = this->Data + base;
    if (!this->Settings.Linear)
    {
      for (int c = 0; c < 4; ++c)
      {
        v[c] = static_cast<double>(d[c]);
      }
      return;
    }
    for (int c = 0; c < 4; ++c)
    {
      auto at = [&](int dx, int dy, int dz)
      {
        return static_cast<double>(d[c + dx * step[0] + dy * step[1] + dz * step[2]]);
      };
      const double c00 = at(0, 0, 0) + w[0] * (at(1, 0, 0) - at(0, 0, 0));
      const double c10 = at(0, 1, 0) + w[0] * (at(1, 1, 0) - at(0, 1, 0));
      const double c01 = at(0, 0, 1) + w[0] * (at(1, 0, 1) - at(0, 0, 1));
      const double c11 = at(0, 1, 1) + w[0] * (at(1, 1, 1) - at(0, 1, 1));
      const double c0 = c00 + w[1] * (c10 - c00);
      const double c1 = c01 + w[1] * (c11 - c01);
      v[c] = c0 + w[2] * (c1 - c0);
    }
  }

  const T* Data;
  std::int64_t Last[3], LastCell[3], Stride[3];
  const TransferTable& Table;
  double ColorScale;
  const RayCastSettings& Settings;
  const RayCastGeometry& Geometry;
};

} // namespace vg

#endif
