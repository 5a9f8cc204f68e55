/**
 * @file vgRayContext.h
 * @brief One ray's sampling: the sample lattice along its interval, and the per-thread scratch
 * that carries what a ray learns (first hit, extremum seeds) between the caller and the kernel.
 */
#ifndef vgRayContext_h
#define vgRayContext_h

#include "vgTypes.h"

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace vg
{

/**
 * Where the samples of a ray lie. [Near, Far] is cut into Count = ceil(L / Δs) steps; step k
 * spans [Near + kΔs, min(Near + (k + 1)Δs, Far)] (the last one is partial) and is sampled at
 * the fraction Offset of its length. Offset 0.5, the midpoint rule, is what the integrating
 * modes (composite, additive, average) use: the error of the discretised integral is then
 * O(Δs²) for smooth fields instead of the O(Δs) of sampling each step at its start (vgBench's
 * convergence study measures both orders). Offset 0 puts the first sample on the entry point,
 * which the extremum and iso-surface searches want.
 */
struct SampleLattice
{
  double Near = 0, Far = 0, Step = 1;
  std::int64_t Count = 0;
  double Offset = 0;

  VG_ALWAYS_INLINE double Start(std::int64_t k) const
  {
    return this->Near + static_cast<double>(k) * this->Step;
  }
  /// Δs, or the remainder for the last step.
  VG_ALWAYS_INLINE double Length(std::int64_t k) const
  {
    return k + 1 < this->Count ? this->Step : this->Far - this->Start(k);
  }
  VG_ALWAYS_INLINE double T(std::int64_t k) const
  {
    return this->Start(k) + this->Offset * this->Length(k);
  }
  /**
   * The first step k, at most `limit`, whose full-step sample Start(k) + Offset·Step lies at or
   * beyond t (0 when all do; perStep is 1 / Step): where a walk that passed over everything
   * before t resumes. The quotient is within an ulp or two of the exact one; a sample that
   * rounding moves across t lies within a voxel of the block ranges' points, which they cover.
   */
  VG_ALWAYS_INLINE std::int64_t FirstAtOrBeyond(double t, double perStep, std::int64_t limit) const
  {
    const double x = (t - this->Near) * perStep - this->Offset;
    if (!(x > 0))
    {
      return 0;
    }
    if (!(x < static_cast<double>(limit)))
    {
      return limit;
    }
    const std::int64_t k = static_cast<std::int64_t>(x);
    return k + (static_cast<double>(k) < x ? 1 : 0); // ceil(x), at most limit
  }
};

/// Per-thread scratch space (back-to-front compositing keeps a ray's sample ranges).
struct RayScratch
{
  std::vector<std::pair<std::int64_t, std::int64_t>> Ranges;
  /// After Cast: the ray parameter (world distance from the ray origin) of the first sample
  /// that contributed (composite: first non-zero opacity; iso-surface: first hit; maximum /
  /// minimum intensity: the extreme sample), NaN if none.
  double HitT = std::numeric_limits<double>::quiet_NaN();
  /**
   * Before Cast, for maximum / minimum intensity (trilinear, uncropped): world points where
   * nearby rays found their extremes (NaN: none), typically the neighbouring pixels'. The
   * field is evaluated where this ray passes closest to each (the exact extreme), or at the
   * ray's sample nearest to that point (the sampled one, with blocks); those values are
   * attained on this ray, so its extreme is at least the best of them, and the blocks and
   * cells that cannot reach that bar are passed over from the first one. The bar is not a
   * candidate: the extreme and its position are those found without seeds, bit for bit.
   */
  Vec3 Seed[2]{ Vec3(std::numeric_limits<double>::quiet_NaN()),
    Vec3(std::numeric_limits<double>::quiet_NaN()) };
};

} // namespace vg

#endif
