/**
 * @file vgRayCasterIntegrate.h
 * @brief RayCaster, the integrating modes besides compositing: average intensity and
 * additive (X-ray), with compensated sums.
 *
 * Part of RayCaster (vgRayCasterCore.h); include vgRayCaster.h.
 */
#ifndef vgRayCasterIntegrate_h
#define vgRayCasterIntegrate_h

#include "vgRayCasterCore.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace vg
{

/// The scalar normalised to [0, 1] over the data range (1 for a zero range).
template <typename Scalar_t>
VG_ALWAYS_INLINE double RayCaster<Scalar_t>::Normalised(double v) const
{
  return this->NormalisedScale > 0 ? (v - this->Settings.ScalarRange[0]) * this->NormalisedScale
                                   : 1.0;
}

/**
 * Average intensity, VTK's definition: over the finite samples whose value lies in
 * AverageRange, the mean of a(s)·ŝ (the transfer function's own opacity times the normalised
 * scalar), shown as an opaque grey. No sample in range: transparent. The sum is compensated
 * (Neumaier), so the mean of 10⁵+ samples keeps full double precision.
 */
template <typename Scalar_t>
inline RGBA RayCaster<Scalar_t>::Average(const RaySegment& s, std::int64_t& samples) const
{
  const double lo = this->Settings.AverageRange[0], hi = this->Settings.AverageRange[1];
  double sum = 0, compensation = 0;
  std::int64_t count = 0;
  this->Walk(
    s,
    [&](std::int64_t id)
    {
      return this->Blocks->GetMax(id) < lo || this->Blocks->GetMin(id) > hi ||
        !(this->Blocks->GetMin(id) <= this->Blocks->GetMax(id));
    },
    [&](std::int64_t k0, std::int64_t k1)
    {
      for (std::int64_t k = k0; k < k1; ++k)
      {
        ++samples;
        const double v = this->Scalar(s, k);
        double c;
        if (v >= lo && v <= hi && this->Table.Coordinate(v, c))
        {
          NeumaierAdd(sum, compensation, this->Table.UnitColor(c).A * this->Normalised(v));
          ++count;
        }
      }
      return true;
    });
  if (count == 0)
  {
    return RGBA{ 0.f, 0.f, 0.f, 0.f };
  }
  const double mean = (sum + compensation) / static_cast<double>(count);
  const float grey = static_cast<float>(mean < 0 ? 0 : (mean > 1 ? 1 : mean));
  return RGBA{ grey, grey, grey, 1.0f };
}

/**
 * Additive (X-ray), VTK's definition: the line integral Σ_k a(s_k)·(ℓ_k / u)·ŝ_k of the
 * transfer function's own opacity per unit distance times the normalised scalar, ℓ_k the
 * segment length (the last one fractional), shown as an opaque grey clamped to [0, 1] only at
 * the end. Independent of the sample distance for constant fields; compensated summation keeps
 * 10⁵+ terms accurate. Zero-opacity blocks add nothing and are skipped.
 */
template <typename Scalar_t>
inline RGBA RayCaster<Scalar_t>::Additive(const RaySegment& s, std::int64_t& samples) const
{
  double sum = 0, compensation = 0;
  const double perUnit = 1.0 / this->Settings.UnitDistance;
  this->WalkNonEmpty(s,
    [&](std::int64_t k0, std::int64_t k1)
    {
      for (std::int64_t k = k0; k < k1; ++k)
      {
        ++samples;
        const double v = this->Scalar(s, k);
        double c;
        if (!this->Table.Coordinate(v, c))
        {
          continue;
        }
        const double length = s.Lattice.Length(k);
        // Every term is >= 0. One with a zero factor adds nothing even where ℓ/u overflows
        // (0·∞ would be NaN), so only positive terms are added.
        const double term = this->Table.UnitColor(c).A * (length * perUnit) * this->Normalised(v);
        if (term > 0)
        {
          NeumaierAdd(sum, compensation, term);
        }
      }
      return true;
    });
  // A sum of positive terms is NaN only when it overflowed (∞ - ∞ in the compensation): it
  // is as bright as it gets.
  const double total = sum + compensation;
  const float grey =
    static_cast<float>(std::isnan(total) || total > 1 ? 1 : (total < 0 ? 0 : total));
  return RGBA{ grey, grey, grey, 1.0f };
}

/// Neumaier's compensated addition: sum + compensation carries the exact running sum to
/// within one rounding, independent of the number of terms.
template <typename Scalar_t>
inline void RayCaster<Scalar_t>::NeumaierAdd(double& sum, double& compensation, double value)
{
  const double t = sum + value;
  if (std::abs(sum) >= std::abs(value))
  {
    compensation += (sum - t) + value;
  }
  else
  {
    compensation += (value - t) + sum;
  }
  sum = t;
}

} // namespace vg

#endif
