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
 * applies. A crossing is a sign change of f - v between consecutive samples, refined below the
 * sample spacing (Illinois regula falsi to 1e-6 of a step). A feature thinner than a step has
 * no sign change; where v lies within the range of the trilinear cells at both ends of a step,
 * the step is searched again at quarter steps. Blocks whose range excludes every iso value are
 * crossed with only their first and last samples: no crossing lies inside them, and the pairs
 * at their ends keep every crossing next to them.
 */
template <typename Scalar_t>
inline RGBA RayCaster<Scalar_t>::Isosurface(
  const RaySegment& s, std::int64_t& samples, RayScratch& scratch) const
{
  AccumulatedRGBA pixel;
  const std::vector<double>& iso = this->Settings.IsoValues;
  if (iso.empty())
  {
    return pixel.ToFloat();
  }
  const double threshold = this->Settings.TerminationOpacity;
  bool havePrevious = false;
  double tPrevious = 0, fPrevious = 0;
  double cellMin = 0, cellMax = 0; // range of the previous sample's trilinear cell
  bool done = false;

  // Composites the crossings of one bracket [ta, tb] (fa, fb finite) in ray order.
  auto bracket = [&](double ta, double fa, double tb, double fb)
  {
    const bool rising = fb >= fa;
    const std::size_t n = iso.size();
    for (std::size_t q = 0; q < n && !done; ++q)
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
      CompositeFrontToBack(pixel, hit);
      done = pixel.A >= threshold;
    }
  };

  auto sampleAt = [&](std::int64_t k, bool searchThin)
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
      lo = hi = s.Cache.Corner[0];
      for (int q = 1; q < 8; ++q)
      {
        lo = s.Cache.Corner[q] < lo ? s.Cache.Corner[q] : lo;
        hi = s.Cache.Corner[q] > hi ? s.Cache.Corner[q] : hi;
      }
    }
    if (!std::isfinite(f))
    {
      havePrevious = false;
      return;
    }
    if (havePrevious)
    {
      const double bandLo = std::min(lo, cellMin), bandHi = std::max(hi, cellMax);
      bool thin = false;
      if (searchThin)
      {
        for (double v : iso)
        {
          thin = thin || ((fPrevious - v) * (f - v) > 0 && v >= bandLo && v <= bandHi);
        }
      }
      if (thin)
      {
        // Quarter steps through the bracket, each pair tested for a sign change.
        double ta = tPrevious, fa = fPrevious;
        for (int q = 1; q <= 4 && !done; ++q)
        {
          const double tb = q == 4 ? t : tPrevious + 0.25 * q * (t - tPrevious);
          const double fb = q == 4
            ? f
            : this->Volume.Sample(
                s.IndexRay.Origin + tb * s.IndexRay.Direction, this->Settings.Linear);
          ++samples;
          if (std::isfinite(fb))
          {
            bracket(ta, fa, tb, fb);
          }
          ta = tb;
          fa = fb;
        }
      }
      else
      {
        bracket(tPrevious, fPrevious, t, f);
      }
    }
    havePrevious = true;
    tPrevious = t;
    fPrevious = f;
    cellMin = lo;
    cellMax = hi;
  };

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
        sampleAt(k0, true);
        if (k1 - 1 > k0 && !done)
        {
          sampleAt(k1 - 1, false);
        }
        return !done;
      }
      for (std::int64_t k = k0; k < k1 && !done; ++k)
      {
        sampleAt(k, true);
      }
      return !done;
    });
  return pixel.ToFloat();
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
