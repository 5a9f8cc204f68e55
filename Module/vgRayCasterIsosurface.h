/**
 * @file vgRayCasterIsosurface.h
 * @brief RayCaster, the iso-surface: the first crossing of any iso value along the
 * ray, refined to rounding, shaded.
 *
 * Part of RayCaster (vgRayCasterCore.h); include vgRayCaster.h.
 */
#ifndef vgRayCasterIsosurface_h
#define vgRayCasterIsosurface_h

#include "vgRayCasterCore.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace vg
{

/**
 * Iso-surfaces (the property's iso values, VTK's ISOSURFACE): every crossing of an iso value v
 * along the ray is composited front to back with the colour of v and the transfer function's
 * own opacity at v, shaded with the gradient at the hit when shading is on; early termination
 * applies. A crossing is a sign change of f - v between consecutive samples (IsoStep), refined
 * below the sample spacing (RefineCrossing). A feature thinner than a step has no sign change;
 * where v lies within the range of the trilinear cells at both ends of a step, the step is
 * searched again at quarter steps. Blocks whose range excludes every iso value are crossed with
 * only their first and last samples: no crossing lies inside them, and the pairs at their ends
 * keep every crossing next to them.
 */
template <typename Scalar_t>
inline RGBA RayCaster<Scalar_t>::Isosurface(
  const RaySegment& s, std::int64_t& samples, RayScratch& scratch) const
{
  IsoWalk walk;
  const std::vector<double>& iso = this->Settings.IsoValues;
  if (iso.empty())
  {
    return walk.Pixel.ToFloat();
  }
  this->WalkRanges(
    s,
    [&](std::int64_t id)
    {
      const double mn = this->Blocks->GetMin(id), mx = this->Blocks->GetMax(id);
      for (double v : iso)
      {
        if (v >= mn && v <= mx)
        {
          return false;
        }
      }
      return true;
    },
    [&](std::int64_t k0, std::int64_t k1, bool skippable)
    {
      if (skippable)
      {
        // No crossing inside: only the end samples, and no thin-feature search between them.
        this->IsoStep(s, k0, true, walk, samples, scratch);
        if (k1 - 1 > k0 && !walk.Done)
        {
          this->IsoStep(s, k1 - 1, false, walk, samples, scratch);
        }
        return !walk.Done;
      }
      for (std::int64_t k = k0; k < k1 && !walk.Done; ++k)
      {
        this->IsoStep(s, k, true, walk, samples, scratch);
      }
      return !walk.Done;
    });
  return walk.Pixel.ToFloat();
}

/**
 * Sample k of the iso-surface walk, and the step from the previous sample to it: its crossings
 * composited (IsoCrossings), over quarter steps where searchThin finds an iso value that lies
 * within the range of the trilinear cells at both ends without a sign change between them. A
 * non-finite (or cropped) sample ends the bracket: the next one starts a new one.
 */
template <typename Scalar_t>
inline void RayCaster<Scalar_t>::IsoStep(const RaySegment& s, std::int64_t k, bool searchThin,
  IsoWalk& walk, std::int64_t& samples, RayScratch& scratch) const
{
  ++samples;
  const double t = this->SampleT(s, k);
  const Vec3 p = s.IndexRay.Origin + t * s.IndexRay.Direction;
  const double f = this->Geometry.Cropped(p)
    ? std::numeric_limits<double>::quiet_NaN()
    : this->Volume.Sample(p, this->Settings.Linear, s.Cache);
  double lo = f, hi = f;
  if (this->Settings.Linear)
  {
    s.Cache.UpdateRange(); // the range of the cell the sample was read from
    lo = s.Cache.Min;
    hi = s.Cache.Max;
  }
  if (!std::isfinite(f))
  {
    walk.HavePrevious = false;
    return;
  }
  if (walk.HavePrevious)
  {
    const double bandLo = std::min(lo, walk.CellMin), bandHi = std::max(hi, walk.CellMax);
    bool thin = false;
    if (searchThin)
    {
      for (double v : this->Settings.IsoValues)
      {
        thin = thin || ((walk.F - v) * (f - v) > 0 && v >= bandLo && v <= bandHi);
      }
    }
    if (thin)
    {
      // Quarter steps through the bracket, each pair tested for a sign change.
      double ta = walk.T, fa = walk.F;
      for (int q = 1; q <= 4 && !walk.Done; ++q)
      {
        const double tb = q == 4 ? t : walk.T + 0.25 * q * (t - walk.T);
        const double fb = q == 4
          ? f
          : this->Volume.Sample(
              s.IndexRay.Origin + tb * s.IndexRay.Direction, this->Settings.Linear);
        ++samples;
        if (std::isfinite(fb))
        {
          this->IsoCrossings(s, ta, fa, tb, fb, walk, scratch);
        }
        ta = tb;
        fa = fb;
      }
    }
    else
    {
      this->IsoCrossings(s, walk.T, walk.F, t, f, walk, scratch);
    }
  }
  walk.HavePrevious = true;
  walk.T = t;
  walk.F = f;
  walk.CellMin = lo;
  walk.CellMax = hi;
}

/// Composites the crossings of every iso value in the bracket [ta, tb] (fa, fb finite), in ray
/// order (values ascending on a rising bracket), until the pixel reaches the termination
/// opacity (walk.Done).
template <typename Scalar_t>
inline void RayCaster<Scalar_t>::IsoCrossings(const RaySegment& s, double ta, double fa, double tb,
  double fb, IsoWalk& walk, RayScratch& scratch) const
{
  const std::vector<double>& iso = this->Settings.IsoValues;
  const bool rising = fb >= fa;
  const std::size_t n = iso.size();
  for (std::size_t q = 0; q < n && !walk.Done; ++q)
  {
    const double v = iso[rising ? q : n - 1 - q];
    // A value hit exactly at a sample counts once, in the pair it ends; a pair that starts
    // on v (or runs along it) adds nothing.
    const double ga = fa - v, gb = fb - v;
    if (!((ga < 0 && gb > 0) || (ga > 0 && gb < 0) || (gb == 0 && ga != 0)))
    {
      continue;
    }
    const double t = this->RefineCrossing(s, ta, fa, tb, fb, v);
    double c;
    if (!this->Table.Coordinate(v, c))
    {
      continue;
    }
    RGBA hit = this->Table.UnitColor(c);
    if (hit.A > 0.0f && this->NeedsGradient)
    {
      const Vec3 p = s.IndexRay.Origin + t * s.IndexRay.Direction;
      this->ApplyGradientTerms(hit, p, v, s);
    }
    if (std::isnan(scratch.HitT))
    {
      scratch.HitT = t;
    }
    CompositeFrontToBack(walk.Pixel, hit);
    walk.Done = walk.Pixel.A >= this->Settings.TerminationOpacity;
  }
}

/// The t in [ta, tb] where the reconstructed field crosses v (fa - v and fb - v of opposite
/// signs or zero): Illinois-modified regula falsi, to 1e-6 of the bracket or 40 iterations.
template <typename Scalar_t>
inline double RayCaster<Scalar_t>::RefineCrossing(
  const RaySegment& s, double ta, double fa, double tb, double fb, double v) const
{
  double ga = fa - v, gb = fb - v;
  if (ga == 0)
  {
    return ta;
  }
  if (gb == 0)
  {
    return tb;
  }
  const double tolerance = 1e-6 * (tb - ta);
  int side = 0;
  double t = 0.5 * (ta + tb);
  for (int iteration = 0; iteration < 40 && tb - ta > tolerance; ++iteration)
  {
    t = (ta * gb - tb * ga) / (gb - ga);
    if (!(t > ta && t < tb))
    {
      t = 0.5 * (ta + tb);
    }
    const double g =
      this->Volume.Sample(s.IndexRay.Origin + t * s.IndexRay.Direction, this->Settings.Linear) - v;
    if (g == 0 || !std::isfinite(g))
    {
      return t;
    }
    if ((g < 0) == (ga < 0))
    {
      ta = t;
      ga = g;
      if (side == -1)
      {
        gb *= 0.5;
      }
      side = -1;
    }
    else
    {
      tb = t;
      gb = g;
      if (side == 1)
      {
        ga *= 0.5;
      }
      side = 1;
    }
  }
  return t;
}

} // namespace vg

#endif
