/**
 * @file vgRayCasterCore.h
 * @brief The ray caster's class: one ray through a scalar volume, dispatched by blend mode.
 *
 * Declares RayCaster with its per-ray context (RaySegment), the dispatch (Cast) and the walk
 * over the blocks a ray crosses. The members of each blend mode are defined in their own
 * header, by concept: vgRayCasterClassify.h (one sample), vgRayCasterComposite.h,
 * vgRayCasterExtremum.h, vgRayCasterIntegrate.h and vgRayCasterIsosurface.h. Include
 * vgRayCaster.h, which includes them all.
 */
#ifndef vgRayCasterCore_h
#define vgRayCasterCore_h

#include "vgBlockGrid.h"
#include "vgCompositing.h"
#include "vgRayBox.h"
#include "vgRayCastSettings.h"
#include "vgRayContext.h"
#include "vgRayGeometry.h"
#include "vgTransferTable.h"
#include "vgTypes.h"
#include "vgVolumeSampler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace vg
{

template <typename Scalar_t>
class RayCaster
{
public:
  RayCaster(const VolumeSampler<Scalar_t>& volume, const TransferTable& table,
    const BlockGrid* blocks, const RayCastSettings& settings, const RayCastGeometry& geometry)
    : Volume(volume)
    , Table(table)
    , Blocks(settings.SpaceLeaping ? blocks : nullptr)
    , Settings(settings)
    , Geometry(geometry)
    , NeedsGradient(settings.Shading.Enabled || settings.GradientOpacity.Enabled)
    , PreClassify(settings.ClassifyBeforeInterpolation && settings.Linear)
    , DirectComposite(settings.Linear && !this->PreClassify && !geometry.CropRegions)
    , SeededExtremum((settings.Mode == BlendMode::MaximumIntensity ||
                       settings.Mode == BlendMode::MinimumIntensity) &&
        settings.Linear && !geometry.CropRegions)
  {
    const double span = settings.ScalarRange[1] - settings.ScalarRange[0];
    this->NormalisedScale = InverseScalarSpan(span); // 0 (every value 1) for a zero range
    this->PerStep = 1.0 / settings.SampleDistance;
    // How far rounding can put a trilinear value beyond its cell's corners (JustBeyond).
    const double magnitude =
      std::max(std::abs(settings.ScalarRange[0]), std::abs(settings.ScalarRange[1]));
    this->ExtremeRounding = std::isfinite(magnitude) ? 0x1p-47 * magnitude : 0.0;
  }

  /**
   * Casts one ray given in world space (unit direction, t in world units) within the clipping
   * interval `clip`. Returns the pixel's premultiplied RGBA and adds the number of samples taken
   * to `samples`.
   *
   * `start` (TileEntryDistances) promises that no point of the ray before it lies within a
   * voxel of a non-empty block. Front-to-back compositing with space leaping then starts at
   * the lattice sample before it, and a composite ray that ends before it is empty at once:
   * the lattice stays anchored at the entry point, so the pixels are the same.
   */
  RGBA Cast(const Ray& worldRay, const Interval& clip, std::int64_t& samples, RayScratch& scratch,
    double start = -std::numeric_limits<double>::infinity()) const
  {
    Ray ray;
    const Interval inside = RayInterval(this->Geometry, worldRay, clip, ray);
    const RGBA empty{ 0.f, 0.f, 0.f, 0.f };
    scratch.HitT = std::numeric_limits<double>::quiet_NaN();
    if (inside.IsEmpty() ||
      (this->Blocks && this->Settings.Mode == BlendMode::Composite && !(start <= inside.Far)))
    {
      return empty;
    }
    const double steps = std::ceil(inside.Length() / this->Settings.SampleDistance);
    const std::int64_t n = steps > 0 ? static_cast<std::int64_t>(steps) : 0;
    if (n == 0)
    {
      return empty; // a grazing ray: zero length inside the box
    }
    const bool integrating = this->Settings.Mode == BlendMode::Composite ||
      this->Settings.Mode == BlendMode::Additive ||
      this->Settings.Mode == BlendMode::AverageIntensity;
    const SampleLattice lattice{ inside.Near, inside.Far, this->Settings.SampleDistance, n,
      integrating ? 0.5 : 0.0 };
    // Member by member: the 8 half vectors are left unset unless shading fills (and reads) them.
    RaySegment segment;
    segment.IndexRay = ray;
    segment.Inside = inside;
    segment.Count = n;
    segment.Lattice = lattice;
    segment.ViewDirection = worldRay.Direction;
    for (int q = 0; q < 2; ++q)
    {
      segment.SeedT[q] = std::numeric_limits<double>::quiet_NaN();
      const double dd = glm::dot(worldRay.Direction, worldRay.Direction);
      if (this->SeededExtremum && std::isfinite(scratch.Seed[q].x) && dd > 0)
      {
        // The ray parameter of the point of the ray closest to the seed.
        segment.SeedT[q] = glm::dot(scratch.Seed[q] - worldRay.Origin, worldRay.Direction) / dd;
      }
    }
    if (this->Settings.Shading.Enabled)
    {
      const auto& lights = this->Settings.Shading.Lights;
      for (std::size_t l = 0; l < lights.size() && l < 8; ++l)
      {
        segment.Half[l] = glm::normalize(lights[l].ToLight - worldRay.Direction);
      }
    }
    switch (this->Settings.Mode)
    {
      case BlendMode::Composite:
        return this->Settings.FrontToBack ? this->FrontToBack(segment, samples, scratch, start)
                                          : this->BackToFront(segment, samples, scratch);
      case BlendMode::MaximumIntensity:
      case BlendMode::MinimumIntensity:
      {
        const bool maximum = this->Settings.Mode == BlendMode::MaximumIntensity;
        if (this->SeededExtremum && this->Settings.ExactExtremum)
        {
          return maximum ? this->ExactExtremum<true>(segment, samples, scratch)
                         : this->ExactExtremum<false>(segment, samples, scratch);
        }
        if (this->SeededExtremum && this->Blocks)
        {
          return maximum ? this->SampledExtremum<true>(segment, samples, scratch)
                         : this->SampledExtremum<false>(segment, samples, scratch);
        }
        return this->Extremum(segment, samples, maximum, scratch);
      }
      case BlendMode::AverageIntensity:
        return this->Average(segment, samples);
      case BlendMode::Additive:
        return this->Additive(segment, samples);
      case BlendMode::Isosurface:
        return this->Isosurface(segment, samples, scratch);
    }
    return empty;
  }

private:
  struct RaySegment
  {
    Ray IndexRay;       ///< index-space ray, t in world units
    Interval Inside;    ///< [t_entry, t_exit]
    std::int64_t Count; ///< number of lattice samples
    SampleLattice Lattice;
    Vec3 ViewDirection; ///< unit world direction of the ray (for shading)
    double SeedT[2];    ///< RayScratch::Seed's closest points on the ray, NaN if none
    /// Blinn half vectors normalize(L - V) of the first 8 lights, per ray, not per sample; set
    /// (and read) only when shading is on.
    Vec3 Half[8];
    mutable CellCache Cache{}; ///< the last trilinear cell this ray read
  };

  VG_ALWAYS_INLINE double SampleT(const RaySegment& s, std::int64_t k) const
  {
    return s.Lattice.T(k);
  }

  VG_ALWAYS_INLINE double Scalar(const RaySegment& s, std::int64_t k) const
  {
    const Vec3 p = s.IndexRay.Origin + this->SampleT(s, k) * s.IndexRay.Direction;
    if (this->Geometry.Cropped(p))
    {
      return std::numeric_limits<double>::quiet_NaN(); // cropped away: empty
    }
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
    this->WalkRanges(s, skip,
      [&](std::int64_t k0, std::int64_t k1, bool skippable)
      { return skippable ? true : visit(k0, k1); });
  }

  /// Walk with skip = "the block is empty" (BlockGrid::IsEmpty): runs of empty blocks are then
  /// crossed in jumps through the cubes of the empty-distance field, not block by block. The
  /// ranges passed to visit are the same as Walk's with that predicate.
  template <class Visit>
  void WalkNonEmpty(const RaySegment& s, Visit visit) const
  {
    this->WalkRanges<true>(
      s, [this](std::int64_t id) { return this->Blocks->IsEmpty(id); },
      [&](std::int64_t k0, std::int64_t k1, bool skippable)
      { return skippable ? true : visit(k0, k1); });
  }

  /// As Walk, but every range is visited, with a flag telling whether skip() said its block
  /// cannot contribute (the iso-surface search still needs the samples at its ends). With
  /// JumpEmpty, skip must be exactly BlockGrid::IsEmpty: an empty block at empty distance d >= 2
  /// then ends its range where the ray leaves the cube of blocks within d - 1 of it, all of
  /// which are empty, and the walk restarts there.
  template <bool JumpEmpty = false, class Skip, class Visit>
  void WalkRanges(const RaySegment& s, Skip skip, Visit visit) const
  {
    if (!this->Blocks)
    {
      visit(std::int64_t(0), s.Count, false);
      return;
    }
    BlockWalker walker(*this->Blocks, s.IndexRay, s.Inside.Near, s.Inside.Far);
    const double ds = this->Settings.SampleDistance;
    // The last, partial step is sampled before its lattice position when Offset > 0, possibly
    // in the block before the one the lattice assigns: it is always visited, never skipped.
    const std::int64_t lastAssigned = s.Lattice.Offset > 0 ? s.Count - 1 : s.Count;
    std::int64_t k = 0;
    std::int64_t id;
    double tExit;
    const double perStep = 1.0 / ds; // the walk only rounds with it; samples stay on Start(k)
    while (k < lastAssigned && walker.Current(id, tExit))
    {
      const bool skippable = skip(id);
      bool jump = false;
      if (JumpEmpty && skippable)
      {
        const int distance = this->Blocks->GetEmptyDistance(id);
        if (distance >= 2)
        {
          tExit = walker.CubeExit(distance - 1);
          jump = true;
        }
      }
      // First full-step sample at or beyond the range's exit.
      const std::int64_t kEnd = s.Lattice.FirstAtOrBeyond(tExit, perStep, lastAssigned);
      if (kEnd > k)
      {
        if (!visit(k, kEnd, skippable))
        {
          return;
        }
        k = kEnd;
      }
      if (jump)
      {
        if (!(tExit < s.Inside.Far))
        {
          break;
        }
        walker.Restart(tExit);
      }
      else
      {
        walker.Advance();
      }
    }
    if (k < s.Count)
    {
      visit(k, s.Count, false);
    }
  }

  // One sample: reconstruction, classification, gradient opacity and shading
  // (vgRayCasterClassify.h).
  VG_ALWAYS_INLINE bool Classify(const RaySegment& s, std::int64_t k, RGBA& rgba) const;
  bool ClassifyCorners(const RaySegment& s, std::int64_t k, const Vec3& p, RGBA& rgba) const;
  void ApplyGradientTerms(RGBA& rgba, const Vec3& p, double value, const RaySegment& s) const;

  // Compositing: front to back (the direct loop, leaping) and back to front
  // (vgRayCasterComposite.h).
  RGBA FrontToBack(
    const RaySegment& s, std::int64_t& samples, RayScratch& scratch, double start) const;
  VG_ALWAYS_INLINE bool CompositeSample(const RaySegment& s, std::int64_t k, AccumulatedRGBA& pixel,
    double threshold, std::int64_t& samples, RayScratch& scratch) const;

  /// What CompositeDirect returns when the pixel reached the termination threshold.
  static constexpr std::int64_t Terminated = -1;

  template <bool StopAtEmpty>
  std::int64_t CompositeDirectAny(const RaySegment& s, std::int64_t k0, std::int64_t k1,
    AccumulatedRGBA& pixel, double threshold, std::int64_t& samples, RayScratch& scratch) const;
  template <bool StopAtEmpty, bool Gradient>
  std::int64_t CompositeDirect(const RaySegment& s, std::int64_t k0, std::int64_t k1,
    AccumulatedRGBA& pixel, double threshold, std::int64_t& samples, RayScratch& scratch) const;
  std::int64_t CompositeUntilEmpty(const RaySegment& s, std::int64_t k0, std::int64_t k1,
    AccumulatedRGBA& pixel, double threshold, std::int64_t& samples, RayScratch& scratch) const;
  VG_ALWAYS_INLINE void BlockOf(double x, double y, double z, std::int64_t b[3]) const;
  VG_ALWAYS_INLINE bool InEmptyBlock(const Vec3& p) const;
  bool CompositeLeaping(const RaySegment& s, std::int64_t k0, std::int64_t k1,
    AccumulatedRGBA& pixel, double threshold, std::int64_t& samples, RayScratch& scratch) const;
  RGBA BackToFront(const RaySegment& s, std::int64_t& samples, RayScratch& scratch) const;

  // Maximum and minimum intensity: sampled, seeded, refined and exact (vgRayCasterExtremum.h).
  RGBA Extremum(
    const RaySegment& s, std::int64_t& samples, bool maximum, RayScratch& scratch) const;
  void RefineExtremum(const RaySegment& s, bool maximum, bool found, double& best, double& bestT,
    std::int64_t& samples) const;
  RGBA ExtremeColor(bool found, double best, double bestT, RayScratch& scratch) const;
  template <bool Maximum>
  RGBA SampledExtremum(const RaySegment& s, std::int64_t& samples, RayScratch& scratch) const;

  template <bool Maximum>
  RGBA ExactExtremum(const RaySegment& s, std::int64_t& samples, RayScratch& scratch) const;
  template <bool Maximum>
  VG_ALWAYS_INLINE double JustBeyond(double v) const;
  VG_ALWAYS_INLINE static bool FiniteCorners(const double c[8]);
  template <class Offer>
  VG_ALWAYS_INLINE void CellExtreme(const double c[8], const std::int64_t cell[3], const Vec3& o,
    const Vec3& d, double t0, double t1, bool maximum, Offer& offer) const;

  // The integrating modes: average intensity and additive (X-ray) (vgRayCasterIntegrate.h).
  VG_ALWAYS_INLINE double Normalised(double v) const;
  RGBA Average(const RaySegment& s, std::int64_t& samples) const;
  RGBA Additive(const RaySegment& s, std::int64_t& samples) const;
  static void NeumaierAdd(double& sum, double& compensation, double value);

  // The iso-surface: first crossing, refined (vgRayCasterIsosurface.h).
  RGBA Isosurface(const RaySegment& s, std::int64_t& samples, RayScratch& scratch) const;
  /// The iso-surface walk's state between samples.
  struct IsoWalk
  {
    AccumulatedRGBA Pixel;
    bool HavePrevious = false;
    double T = 0, F = 0;             ///< the previous finite sample
    double CellMin = 0, CellMax = 0; ///< the range of its trilinear cell
    bool Done = false;               ///< the pixel reached the termination opacity
  };
  void IsoStep(const RaySegment& s, std::int64_t k, bool searchThin, IsoWalk& walk,
    std::int64_t& samples, RayScratch& scratch) const;
  void IsoCrossings(const RaySegment& s, double ta, double fa, double tb, double fb, IsoWalk& walk,
    RayScratch& scratch) const;
  double RefineCrossing(
    const RaySegment& s, double ta, double fa, double tb, double fb, double v) const;

  const VolumeSampler<Scalar_t>& Volume;
  const TransferTable& Table;
  const BlockGrid* Blocks;
  const RayCastSettings& Settings;
  const RayCastGeometry& Geometry;
  bool NeedsGradient;
  bool PreClassify; ///< classify-then-interpolate (only differs from post for trilinear)
  /// FrontToBack's full steps go through CompositeDirect (trilinear, post-classified,
  /// uncropped; shaded or not).
  bool DirectComposite;
  /// Maximum / minimum intensity, trilinear and uncropped: ExactExtremum, or SampledExtremum
  /// with blocks, each of which reads the seeds (RayScratch::Seed).
  bool SeededExtremum;
  /// Samples per batch of CompositeDirect: a batch's reconstructions and classifications are
  /// independent, so the processor overlaps them; at most a batch minus one sample is computed
  /// past the termination (and not composited).
  static constexpr int CompositeBatch = 8;
  /// Samples per batch once the pixel has any opacity: termination is then near, and a shorter
  /// batch computes fewer samples past it (docs/ray-caster.md has both choices' measurements).
  static constexpr int CompositeBatchOpaque = 4;
  double NormalisedScale; ///< 1 / (max - min) of the scalar range, 0 for a zero range
  double PerStep;         ///< 1 / SampleDistance
  double ExtremeRounding; ///< 2^-47 times the data's largest magnitude (JustBeyond)
};

} // namespace vg

#endif
