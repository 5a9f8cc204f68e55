/**
 * @file vgRayCaster.h
 * @brief The ray-casting kernel: one ray through a scalar volume, for every blend mode.
 *
 * A ray asks first which of its sample ranges can contribute (vgBlockGrid's empty-space
 * skipping), then samples, classifies and composites only those, and stops when the pixel is
 * opaque. Everything fixed for a frame (geometry, table, settings) is built outside and passed
 * in; the kernel holds no per-ray state.
 *
 * Samples lie on the ray's own lattice t_k = t_entry + k Δs (Δs the world sample distance),
 * k = 0 … n-1, n = ceil((t_exit - t_entry) / Δs); segment k is [t_k, min(t_k + Δs, t_exit)] and
 * is represented by its start sample (a left Riemann sum, error O(Δs) for smooth fields; exact
 * for constant fields). Skipping never moves a sample off that lattice.
 */
#ifndef vgRayCaster_h
#define vgRayCaster_h

#include "vgBlockGrid.h"
#include "vgCompositing.h"
#include "vgRayBox.h"
#include "vgTransferTable.h"
#include "vgTypes.h"
#include "vgVolumeSampler.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace vg
{

/// VTK's blend modes, with VTK's meaning (see RayCaster).
enum class BlendMode
{
  Composite,
  MaximumIntensity,
  MinimumIntensity,
  AverageIntensity,
  Additive,
  Isosurface
};

struct RayCastSettings
{
  BlendMode Mode = BlendMode::Composite;
  bool Linear = true;             ///< trilinear (true) or nearest reconstruction
  bool FrontToBack = true;        ///< composite order
  double TerminationOpacity = 1;  ///< front-to-back stops at this accumulated alpha (>= 1: never)
  double SampleDistance = 1;      ///< Δs, world units
  double UnitDistance = 1;        ///< the transfer function's opacity unit distance u, world units
  bool ExactOpacity = true;       ///< 1 - exp(-μΔs) (true) or μΔs
  bool SpaceLeaping = true;       ///< skip blocks that cannot contribute (lossless)
  /// Average intensity: only samples with a value in this closed range are averaged.
  double AverageRange[2] = { -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
};

/// Where the volume is: the affine world → index map and the index box [0, BoxMax].
struct RayCastGeometry
{
  glm::dmat4 WorldToIndex{ 1.0 };
  glm::dmat3 WorldToIndexLinear{ 1.0 };
  Vec3 BoxMax{ 0.0 };
};

/// Per-thread scratch space (back-to-front compositing keeps a ray's sample ranges).
struct RayScratch
{
  std::vector<std::pair<std::int64_t, std::int64_t>> Ranges;
};

template <typename Scalar_t>
class RayCaster
{
public:
  RayCaster(const VolumeSampler<Scalar_t>& volume, const TransferTable& table, const BlockGrid* blocks,
    const RayCastSettings& settings, const RayCastGeometry& geometry)
    : Volume(volume)
    , Table(table)
    , Blocks(settings.SpaceLeaping ? blocks : nullptr)
    , Settings(settings)
    , Geometry(geometry)
  {
  }

  /**
   * Casts one ray given in world space (unit direction, t in world units) within the clipping
   * interval `clip`. Returns the pixel's premultiplied RGBA and adds the number of samples taken
   * to `samples`.
   */
  RGBA Cast(const Ray& worldRay, const Interval& clip, std::int64_t& samples,
    RayScratch& scratch) const
  {
    // The affine map keeps t: index point = WorldToIndex(origin) + t · L(direction).
    const Ray ray{ Vec3(this->Geometry.WorldToIndex * glm::dvec4(worldRay.Origin, 1.0)),
      this->Geometry.WorldToIndexLinear * worldRay.Direction };
    const Interval inside =
      IntersectRayBox(ray, Vec3(0.0), this->Geometry.BoxMax, clip.Near, clip.Far);
    const RGBA empty{ 0.f, 0.f, 0.f, 0.f };
    if (inside.IsEmpty())
    {
      return empty;
    }
    const double steps = std::ceil(inside.Length() / this->Settings.SampleDistance);
    const std::int64_t n = steps > 0 ? static_cast<std::int64_t>(steps) : 0;
    if (n == 0)
    {
      return empty; // a grazing ray: zero length inside the box
    }
    const RaySegment segment{ ray, inside, n, CellCache{} };
    switch (this->Settings.Mode)
    {
      case BlendMode::Composite:
        return this->Settings.FrontToBack ? this->FrontToBack(segment, samples)
                                          : this->BackToFront(segment, samples, scratch);
      case BlendMode::MaximumIntensity:
        return this->Extremum(segment, samples, true);
      case BlendMode::MinimumIntensity:
        return this->Extremum(segment, samples, false);
      case BlendMode::AverageIntensity:
        return this->Average(segment, samples);
      case BlendMode::Additive:
        return this->Additive(segment, samples);
      case BlendMode::Isosurface:
        break;
    }
    return empty;
  }

private:
  struct RaySegment
  {
    Ray IndexRay;       ///< index-space ray, t in world units
    Interval Inside;    ///< [t_entry, t_exit]
    std::int64_t Count; ///< number of lattice samples
    mutable CellCache Cache{}; ///< the last trilinear cell this ray read
  };

  VG_ALWAYS_INLINE double SampleT(const RaySegment& s, std::int64_t k) const
  {
    return s.Inside.Near + static_cast<double>(k) * this->Settings.SampleDistance;
  }

  VG_ALWAYS_INLINE double Scalar(const RaySegment& s, std::int64_t k) const
  {
    const Vec3 p = s.IndexRay.Origin + this->SampleT(s, k) * s.IndexRay.Direction;
    return this->Volume.Sample(p, this->Settings.Linear, s.Cache);
  }

  /**
   * Calls visit(kBegin, kEnd) for the ray's sample ranges front to back, one per block crossed,
   * leaving out the blocks for which skip(blockId) is true; visit returns false to stop. Without
   * blocks the whole ray is one range. Samples left over by rounding at the exit face are
   * visited, never skipped.
   */
  template <class Skip, class Visit>
  void Walk(const RaySegment& s, Skip skip, Visit visit) const
  {
    if (!this->Blocks)
    {
      visit(std::int64_t(0), s.Count);
      return;
    }
    BlockWalker walker(*this->Blocks, s.IndexRay, s.Inside.Near, s.Inside.Far);
    const double ds = this->Settings.SampleDistance;
    std::int64_t k = 0;
    std::int64_t id;
    double tExit;
    while (k < s.Count && walker.Current(id, tExit))
    {
      // First lattice index at or beyond the block's exit.
      const double x = (tExit - s.Inside.Near) / ds;
      std::int64_t kEnd = x > 0 ? static_cast<std::int64_t>(x) : 0;
      kEnd += (static_cast<double>(kEnd) < x) ? 1 : 0;
      kEnd = kEnd < s.Count ? kEnd : s.Count;
      if (kEnd > k)
      {
        if (!skip(id) && !visit(k, kEnd))
        {
          return;
        }
        k = kEnd;
      }
      walker.Advance();
    }
    if (k < s.Count)
    {
      visit(k, s.Count);
    }
  }

  /// Premultiplied colour of sample k with its step's opacity; false for an empty
  /// (non-finite) sample. The last segment is shorter than Δs and gets its own opacity.
  VG_ALWAYS_INLINE bool Classify(const RaySegment& s, std::int64_t k, RGBA& rgba) const
  {
    double c;
    if (!this->Table.Coordinate(this->Scalar(s, k), c))
    {
      return false;
    }
    if (k + 1 < s.Count)
    {
      rgba = this->Table.StepColor(c);
    }
    else
    {
      const double length = s.Inside.Far - this->SampleT(s, k);
      rgba = length < this->Settings.SampleDistance
        ? this->Table.PartialStepColor(
            c, length / this->Settings.UnitDistance, this->Settings.ExactOpacity)
        : this->Table.StepColor(c);
    }
    return true;
  }

  VG_ALWAYS_INLINE bool EmptyBlock(std::int64_t id) const { return this->Blocks->IsEmpty(id); }

  RGBA FrontToBack(const RaySegment& s, std::int64_t& samples) const
  {
    RGBA pixel{ 0.f, 0.f, 0.f, 0.f };
    const double threshold = this->Settings.TerminationOpacity;
    this->Walk(
      s, [this](std::int64_t id) { return this->EmptyBlock(id); },
      [&](std::int64_t k0, std::int64_t k1) {
        for (std::int64_t k = k0; k < k1; ++k)
        {
          ++samples;
          RGBA rgba;
          if (this->Classify(s, k, rgba))
          {
            CompositeFrontToBack(pixel, rgba);
            if (pixel.A >= threshold)
            {
              return false;
            }
          }
        }
        return true;
      });
    return pixel;
  }

  RGBA BackToFront(const RaySegment& s, std::int64_t& samples, RayScratch& scratch) const
  {
    scratch.Ranges.clear();
    this->Walk(
      s, [this](std::int64_t id) { return this->EmptyBlock(id); },
      [&](std::int64_t k0, std::int64_t k1) {
        scratch.Ranges.emplace_back(k0, k1);
        return true;
      });
    RGBA pixel{ 0.f, 0.f, 0.f, 0.f };
    for (auto range = scratch.Ranges.rbegin(); range != scratch.Ranges.rend(); ++range)
    {
      for (std::int64_t k = range->second - 1; k >= range->first; --k)
      {
        ++samples;
        RGBA rgba;
        if (this->Classify(s, k, rgba))
        {
          CompositeBackToFront(pixel, rgba);
        }
      }
    }
    return pixel;
  }

  /**
   * Maximum (or minimum) intensity: the extreme reconstructed scalar along the ray, then
   * classified with the transfer function's own opacity, as VTK's mappers do. Blocks whose
   * range cannot beat the running extreme are skipped (lossless). No finite sample: transparent.
   */
  RGBA Extremum(const RaySegment& s, std::int64_t& samples, bool maximum) const
  {
    double best = maximum ? -std::numeric_limits<double>::infinity()
                          : std::numeric_limits<double>::infinity();
    bool found = false;
    this->Walk(
      s,
      [&](std::int64_t id) {
        return found &&
          (maximum ? this->Blocks->GetMax(id) <= best : this->Blocks->GetMin(id) >= best);
      },
      [&](std::int64_t k0, std::int64_t k1) {
        for (std::int64_t k = k0; k < k1; ++k)
        {
          ++samples;
          const double v = this->Scalar(s, k);
          if (std::isfinite(v) && (maximum ? v > best : v < best))
          {
            best = v;
            found = true;
          }
        }
        return true;
      });
    double c;
    if (!found || !this->Table.Coordinate(best, c))
    {
      return RGBA{ 0.f, 0.f, 0.f, 0.f };
    }
    return this->Table.UnitColor(c);
  }

  /**
   * Average intensity: the mean of the finite samples whose value lies in AverageRange,
   * classified with the transfer function's own opacity. The sum is compensated (Neumaier), so
   * the mean of 10⁵+ samples keeps full double precision.
   */
  RGBA Average(const RaySegment& s, std::int64_t& samples) const
  {
    const double lo = this->Settings.AverageRange[0], hi = this->Settings.AverageRange[1];
    double sum = 0, compensation = 0;
    std::int64_t count = 0;
    this->Walk(
      s,
      [&](std::int64_t id) {
        return this->Blocks->GetMax(id) < lo || this->Blocks->GetMin(id) > hi ||
          !(this->Blocks->GetMin(id) <= this->Blocks->GetMax(id));
      },
      [&](std::int64_t k0, std::int64_t k1) {
        for (std::int64_t k = k0; k < k1; ++k)
        {
          ++samples;
          const double v = this->Scalar(s, k);
          if (std::isfinite(v) && v >= lo && v <= hi)
          {
            NeumaierAdd(sum, compensation, v);
            ++count;
          }
        }
        return true;
      });
    double c;
    if (count == 0 || !this->Table.Coordinate((sum + compensation) / count, c))
    {
      return RGBA{ 0.f, 0.f, 0.f, 0.f };
    }
    return this->Table.UnitColor(c);
  }

  /**
   * Additive (X-ray): the line integral of the classified opacity density, Σ_k μ_k ℓ_k with
   * μ = -ln(1 - a)/u the extinction per world unit and ℓ_k the segment length, i.e. the optical
   * depth. Colour is the opacity-weighted sum of the transfer-function colour; both are clamped
   * to [0, 1] only at the end. Compensated summation keeps 10⁵+ terms accurate.
   */
  RGBA Additive(const RaySegment& s, std::int64_t& samples) const
  {
    double sum[4] = { 0, 0, 0, 0 }, compensation[4] = { 0, 0, 0, 0 };
    const double ds = this->Settings.SampleDistance;
    this->Walk(
      s, [this](std::int64_t id) { return this->EmptyBlock(id); },
      [&](std::int64_t k0, std::int64_t k1) {
        for (std::int64_t k = k0; k < k1; ++k)
        {
          ++samples;
          double c;
          if (!this->Table.Coordinate(this->Scalar(s, k), c))
          {
            continue;
          }
          const double length = (k + 1 < s.Count) ? ds : s.Inside.Far - this->SampleT(s, k);
          const RGBA unit = this->Table.UnitColor(c);
          const double depth =
            ExtinctionFromUnitOpacity(unit.A) * (length / this->Settings.UnitDistance);
          if (!(depth > 0))
          {
            continue;
          }
          // unit.R / unit.A is the TF colour (unit is premultiplied by a > 0 here).
          const double weight = depth / unit.A;
          NeumaierAdd(sum[0], compensation[0], weight * unit.R);
          NeumaierAdd(sum[1], compensation[1], weight * unit.G);
          NeumaierAdd(sum[2], compensation[2], weight * unit.B);
          NeumaierAdd(sum[3], compensation[3], depth);
        }
        return true;
      });
    auto clamp01 = [](double v) { return static_cast<float>(v < 0 ? 0 : (v > 1 ? 1 : v)); };
    return RGBA{ clamp01(sum[0] + compensation[0]), clamp01(sum[1] + compensation[1]),
      clamp01(sum[2] + compensation[2]), clamp01(sum[3] + compensation[3]) };
  }

  /// Neumaier's compensated addition: sum + compensation carries the exact running sum to
  /// within one rounding, independent of the number of terms.
  static void NeumaierAdd(double& sum, double& compensation, double value)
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

  const VolumeSampler<Scalar_t>& Volume;
  const TransferTable& Table;
  const BlockGrid* Blocks;
  const RayCastSettings& Settings;
  const RayCastGeometry& Geometry;
};

} // namespace vg

#endif
