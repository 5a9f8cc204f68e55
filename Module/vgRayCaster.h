/**
 * @file vgRayCaster.h
 * @brief The ray-casting kernel: one ray through a scalar volume, for every blend mode.
 *
 * A ray asks first which of its sample ranges can contribute (vgBlockGrid's empty-space
 * skipping), then samples, classifies and composites only those, and stops when the pixel is
 * opaque. Everything fixed for a frame (geometry, table, settings) is built outside and passed
 * in; the kernel holds no per-ray state.
 *
 * The ray [t_entry, t_exit] is cut into n = ceil((t_exit - t_entry) / Δs) steps (Δs the world
 * sample distance); step k is [t_entry + kΔs, min(t_entry + (k + 1)Δs, t_exit)]. The integrating
 * modes (composite, additive, average) represent each step by the sample at its midpoint — the
 * midpoint rule, error O(Δs²) for smooth fields, exact for constant ones; the extremum and
 * iso-surface modes sample each step's start (see SampleLattice). Skipping never moves a sample
 * off that lattice.
 */
#ifndef vgRayCaster_h
#define vgRayCaster_h

#include "vgBlockGrid.h"
#include "vgCompositing.h"
#include "vgRayBox.h"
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

/// A light as the shading sees it: directional, world space, colours already times intensity.
struct ShadingLight
{
  Vec3 ToLight{ 0.0, 0.0, 1.0 }; ///< unit vector from the scene towards the light
  Vec3 Diffuse{ 0.0 };
  Vec3 Specular{ 0.0 };
};

/**
 * Blinn–Phong shading with vtkVolumeProperty's coefficients, as VTK's CPU mapper defines it:
 * for a sample of premultiplied colour (c·a, a) and unit normal n facing the viewer (two-sided
 * lighting), colour' = D·(c·a) + S·a with D = ka + Σ kd·max(n·L, 0)·Ld and
 * S = Σ ks·max(n·H, 0)^p·Ls, H = normalize(L - V), V the ray direction (the ambient light is
 * white, counted once, as in VTK's GPU mapper). n = -∇f/|∇f| from the
 * reconstruction's central differences (world units); a gradient whose magnitude is below
 * TinyGradient is not normalised (that would amplify noise into a random normal): such a
 * sample gets the ambient term only.
 */
struct ShadingSettings
{
  bool Enabled = false;
  double Ambient = 0.1, Diffuse = 0.7, Specular = 0.2, SpecularPower = 10;
  std::vector<ShadingLight> Lights;
  /// ∇_world f = IndexGradientToWorld · ∇_index f (the transpose of world → index).
  glm::dmat3 IndexGradientToWorld{ 1.0 };
  /// Gradient magnitudes (scalar units per world unit) below this give no normal.
  double TinyGradient = 0;
  /// x^SpecularPower at x = i / (N - 1), interpolated linearly: replaces a pow() per sample and
  /// light. With N = 2049 the error is at most p(p-1)/8 · (1/2048)² (2.7e-6 for p = 10).
  std::vector<float> SpecularTable;

  /// Fills SpecularTable for the current SpecularPower.
  void BuildSpecularTable(std::size_t n = 2049)
  {
    this->SpecularTable.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      this->SpecularTable[i] =
        static_cast<float>(std::pow(static_cast<double>(i) / (n - 1), this->SpecularPower));
    }
  }

  double SpecularTerm(double nDotH) const
  {
    if (this->SpecularTable.size() < 2)
    {
      return std::pow(nDotH, this->SpecularPower);
    }
    const double x = (nDotH < 1 ? nDotH : 1) * static_cast<double>(this->SpecularTable.size() - 1);
    const std::size_t i = static_cast<std::size_t>(static_cast<std::int64_t>(x)); // x >= 0
    if (i + 1 >= this->SpecularTable.size())
    {
      return this->SpecularTable.back();
    }
    const double f = x - static_cast<double>(i);
    return this->SpecularTable[i] + f * (this->SpecularTable[i + 1] - this->SpecularTable[i]);
  }
};

/**
 * Optional gradient-magnitude opacity: the property's gradient opacity function at |∇f| (scalar
 * units per world unit) multiplies each sample's opacity. Table is the one the classification
 * filter uses (vtkVGTransferTable::GetGradientOpacityTable: its unit opacity is the factor).
 */
struct GradientOpacitySettings
{
  bool Enabled = false;
  const TransferTable* Table = nullptr;
};

struct RayCastSettings
{
  BlendMode Mode = BlendMode::Composite;
  bool Linear = true;            ///< trilinear (true) or nearest reconstruction
  bool FrontToBack = true;       ///< composite order
  double TerminationOpacity = 1; ///< front-to-back stops at this accumulated alpha (>= 1: never)
  double SampleDistance = 1;     ///< Δs, world units
  double UnitDistance = 1;       ///< the transfer function's opacity unit distance u, world units
  bool ExactOpacity = true;      ///< 1 - exp(-μΔs) (true) or μΔs
  bool SpaceLeaping = true;      ///< skip blocks that cannot contribute (lossless)
  /// Maximum / minimum intensity with trilinear reconstruction and no region cropping: the
  /// exact extreme of the reconstruction along the ray, found cell by cell (RayCaster's
  /// ExactExtremum), instead of the extreme of samples SampleDistance apart.
  bool ExactExtremum = false;
  /// Sampled maximum / minimum intensity (not ExactExtremum): after the search, this many
  /// halvings of the step around the extreme sample, two samples each (RayCaster's
  /// RefineExtremum); 0: the extreme of the samples as they are.
  int ExtremumRefinement = 0;
  /// Pre-classification (trilinear only): classify the 8 voxels of the cell, then interpolate
  /// their premultiplied colours, instead of interpolating the scalar and classifying it.
  bool ClassifyBeforeInterpolation = false;
  /// Average intensity: only samples with a value in this closed range are averaged.
  double AverageRange[2] = { -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  /// The data's scalar range: additive and average intensity weigh the scalar normalised to
  /// [0, 1] over it, (s - min) / (max - min) (a zero range normalises every value to 1).
  double ScalarRange[2] = { 0, 1 };
  ShadingSettings Shading;
  GradientOpacitySettings GradientOpacity;
  /// Iso-surface mode: the iso values, ascending.
  std::vector<double> IsoValues;
};

/// Where the volume is: the affine world → index map and the index box [0, BoxMax].
struct RayCastGeometry
{
  glm::dmat4 WorldToIndex{ 1.0 };
  glm::dmat3 WorldToIndexLinear{ 1.0 };
  /// The part of the index box rays traverse: [0, dims-1]³, or a cropping sub-volume.
  Vec3 BoxMin{ 0.0 };
  Vec3 BoxMax{ 0.0 };
  /// Clipping planes in world space, (n, d): the half-space n·x + d >= 0 is kept. Each narrows
  /// every ray's interval exactly (no per-sample test).
  std::vector<glm::dvec4> ClipPlanes;
  /// General cropping (vtkVolumeMapper's 27 regions): region (i, j, k) of the index-space planes
  /// CropPlanes (x0, x1, y0, y1, z0, z1) is visible when bit i + 3j + 9k of CropFlags is set;
  /// samples in hidden regions are empty space.
  bool CropRegions = false;
  double CropPlanes[6] = { 0, 0, 0, 0, 0, 0 };
  int CropFlags = 0;

  /// True when p (index space) lies in a hidden cropping region.
  VG_ALWAYS_INLINE bool Cropped(const Vec3& p) const
  {
    if (!this->CropRegions)
    {
      return false;
    }
    int region = 0, weight = 1;
    for (int a = 0; a < 3; ++a, weight *= 3)
    {
      region += weight *
        (p[a] < this->CropPlanes[2 * a] ? 0 : (p[a] > this->CropPlanes[2 * a + 1] ? 2 : 1));
    }
    return ((this->CropFlags >> region) & 1) == 0;
  }
};

/// Restricts [near, far] to the part of the ray o + t d (world) where n·x + d_plane >= 0.
inline Interval ClipByPlane(const Ray& ray, const glm::dvec4& plane, Interval range)
{
  const Vec3 n(plane);
  const double start = glm::dot(n, ray.Origin) + plane.w; // value at t = 0
  const double rate = glm::dot(n, ray.Direction);
  if (rate == 0)
  {
    return start >= 0 ? range : Interval::Empty();
  }
  const double t = -start / rate;
  if (rate > 0)
  {
    range.Near = std::max(range.Near, t);
  }
  else
  {
    range.Far = std::min(range.Far, t);
  }
  return range;
}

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

/**
 * The part of a world ray (unit direction, t in world units) that a frame samples: the clipping
 * interval, narrowed by every clipping plane, intersected with the index box. Sets indexRay to
 * the same ray in index space (t unchanged: the map is affine). Empty when the ray misses.
 */
inline Interval RayInterval(
  const RayCastGeometry& geometry, const Ray& worldRay, const Interval& clip, Ray& indexRay)
{
  indexRay = Ray{ Vec3(geometry.WorldToIndex * glm::dvec4(worldRay.Origin, 1.0)),
    geometry.WorldToIndexLinear * worldRay.Direction };
  Interval range = clip;
  for (const glm::dvec4& plane : geometry.ClipPlanes)
  {
    range = ClipByPlane(worldRay, plane, range);
  }
  return range.IsEmpty()
    ? range
    : IntersectRayBox(indexRay, geometry.BoxMin, geometry.BoxMax, range.Near, range.Far);
}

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

  /// Premultiplied colour of sample k with its step's opacity, shaded and weighted by the
  /// gradient opacity when those are on; false for an empty (non-finite) sample. The last
  /// segment is shorter than Δs and gets its own opacity.
  VG_ALWAYS_INLINE bool Classify(const RaySegment& s, std::int64_t k, RGBA& rgba) const
  {
    const Vec3 p = s.IndexRay.Origin + this->SampleT(s, k) * s.IndexRay.Direction;
    if (this->Geometry.Cropped(p))
    {
      return false;
    }
    if (this->PreClassify)
    {
      return this->ClassifyCorners(s, k, p, rgba);
    }
    const double value = this->Volume.Sample(p, this->Settings.Linear, s.Cache);
    double c;
    if (!this->Table.Coordinate(value, c))
    {
      return false;
    }
    if (k + 1 < s.Count)
    {
      rgba = this->Table.StepColor(c);
    }
    else
    {
      const double length = s.Lattice.Length(k);
      rgba = length < this->Settings.SampleDistance
        ? this->Table.PartialStepColor(
            c, length / this->Settings.UnitDistance, this->Settings.ExactOpacity)
        : this->Table.StepColor(c);
    }
    if (this->NeedsGradient && rgba.A > 0.0f)
    {
      this->ApplyGradientTerms(rgba, p, value, s);
    }
    return true;
  }

  /// Pre-classification of sample k at p: the cell's voxels classified one by one (a
  /// non-finite voxel is transparent), their premultiplied colours interpolated.
  bool ClassifyCorners(const RaySegment& s, std::int64_t k, const Vec3& p, RGBA& rgba) const
  {
    double w[3];
    this->Volume.Cell(p, s.Cache, w);
    const double length = s.Lattice.Length(k);
    rgba = length < this->Settings.SampleDistance
      ? this->Table.PreClassifiedPartialStepColor(
          s.Cache.Corner, w, length / this->Settings.UnitDistance, this->Settings.ExactOpacity)
      : this->Table.PreClassifiedStepColor(s.Cache.Corner, w);
    if (this->NeedsGradient && rgba.A > 0.0f)
    {
      const double* c = s.Cache.Corner;
      const double c00 = c[0] + w[0] * (c[1] - c[0]), c10 = c[2] + w[0] * (c[3] - c[2]);
      const double c01 = c[4] + w[0] * (c[5] - c[4]), c11 = c[6] + w[0] * (c[7] - c[6]);
      const double c0 = c00 + w[1] * (c10 - c00), c1 = c01 + w[1] * (c11 - c01);
      this->ApplyGradientTerms(rgba, p, c0 + w[2] * (c1 - c0), s);
    }
    return true;
  }

  /// Gradient opacity and shading of one classified sample (only samples with opacity > 0).
  void ApplyGradientTerms(RGBA& rgba, const Vec3& p, double value, const RaySegment& s) const
  {
    const Vec3& view = s.ViewDirection;
    const Vec3 gIndex = this->Volume.Gradient(p, this->Settings.Linear, value);
    const Vec3 g = this->Settings.Shading.IndexGradientToWorld * gIndex;
    const double magnitude = glm::length(g);
    const GradientOpacitySettings& go = this->Settings.GradientOpacity;
    if (go.Enabled)
    {
      const float weight = static_cast<float>(go.Table->ClassifyScalar(magnitude).A);
      rgba.R *= weight;
      rgba.G *= weight;
      rgba.B *= weight;
      rgba.A *= weight;
    }
    const ShadingSettings& shading = this->Settings.Shading;
    if (!shading.Enabled)
    {
      return;
    }
    // Ambient light is white and counted once, as VTK's GPU mapper does (vtkLight's own ambient
    // colour defaults to black, which would switch ambient off).
    Vec3 diffuse(shading.Ambient), specular(0.0);
    const bool hasNormal = magnitude >= shading.TinyGradient && magnitude > 0;
    if (hasNormal)
    {
      // n = sign · g / |g| with sign = -1 (n = -∇f/|∇f|), flipped to +1 when that n faces away
      // from the viewer (two-sided lighting: n·V > 0, i.e. g·V < 0). The dot products are taken
      // with g and scaled by sign / |g| afterwards, n·X = (g·X) · (sign / |g|), instead of
      // normalising g first: the same value up to the rounding of one product, and the dots do
      // not wait for the square root and the division.
      const double scale = (glm::dot(g, view) < 0 ? 1.0 : -1.0) / magnitude;
      for (std::size_t l = 0; l < shading.Lights.size(); ++l)
      {
        const ShadingLight& light = shading.Lights[l];
        const double nDotL = glm::dot(g, light.ToLight) * scale;
        if (nDotL > 0)
        {
          diffuse += shading.Diffuse * nDotL * light.Diffuse;
          const double nDotH =
            glm::dot(g, l < 8 ? s.Half[l] : glm::normalize(light.ToLight - view)) * scale;
          if (nDotH > 0)
          {
            specular += shading.Specular * shading.SpecularTerm(nDotH) * light.Specular;
          }
        }
      }
    }
    const double a = rgba.A;
    auto shade = [a](float premultiplied, double d, double sp)
    {
      // Premultiplied colour in [0, alpha], whatever the coefficients and lights (NaN: 0).
      const double v = d * premultiplied + sp * a;
      return static_cast<float>(v > 0 ? (v < a ? v : a) : 0.0);
    };
    rgba.R = shade(rgba.R, diffuse.x, specular.x);
    rgba.G = shade(rgba.G, diffuse.y, specular.y);
    rgba.B = shade(rgba.B, diffuse.z, specular.z);
  }

  RGBA FrontToBack(
    const RaySegment& s, std::int64_t& samples, RayScratch& scratch, double start) const
  {
    AccumulatedRGBA pixel;
    const double threshold = this->Settings.TerminationOpacity;
    const std::int64_t last = s.Count - 1;
    if (this->Blocks)
    {
      // The first step to composite: the one before the first whose sample lies at or beyond
      // start (one early, against rounding); every sample before it contributes nothing.
      std::int64_t k0 = 0;
      if (start > s.Inside.Near)
      {
        const double x = (start - s.Lattice.Near) * this->PerStep - s.Lattice.Offset;
        k0 = x >= 1.0 ? std::min(static_cast<std::int64_t>(x) - 1, last) : 0;
      }
      // Every full step in the leaping loop; the last, partial one through Classify unless its
      // own sample position lies in an empty block (it may lie before its lattice position, so
      // the block is looked up from the position, as the loop does).
      if (!this->CompositeLeaping(s, k0, last, pixel, threshold, samples, scratch) &&
        !this->InEmptyBlock(s.IndexRay.Origin + this->SampleT(s, last) * s.IndexRay.Direction))
      {
        this->CompositeSample(s, last, pixel, threshold, samples, scratch);
      }
      return pixel.ToFloat();
    }
    // No blocks: every step; the full ones through the direct loop where it applies, the last,
    // partial one through Classify.
    std::int64_t k = 0;
    if (this->DirectComposite)
    {
      if (last > 0 &&
        this->CompositeDirectAny<false>(s, 0, last, pixel, threshold, samples, scratch) ==
          Terminated)
      {
        return pixel.ToFloat();
      }
      k = last;
    }
    for (; k < s.Count; ++k)
    {
      if (this->CompositeSample(s, k, pixel, threshold, samples, scratch))
      {
        break;
      }
    }
    return pixel.ToFloat();
  }

  /// Classifies sample k (general path: Classify) and composites it front to back, noting the
  /// first contributing sample's distance; true when the pixel reached the threshold.
  VG_ALWAYS_INLINE bool CompositeSample(const RaySegment& s, std::int64_t k, AccumulatedRGBA& pixel,
    double threshold, std::int64_t& samples, RayScratch& scratch) const
  {
    ++samples;
    RGBA rgba;
    if (!this->Classify(s, k, rgba))
    {
      return false;
    }
    if (pixel.A == 0.0 && rgba.A > 0.0f)
    {
      scratch.HitT = this->SampleT(s, k);
    }
    CompositeFrontToBack(pixel, rgba);
    return pixel.A >= threshold;
  }

  /// What CompositeDirect returns when the pixel reached the termination threshold.
  static constexpr std::int64_t Terminated = -1;

  /**
   * Front-to-back compositing of the full steps [k0, k1) of one range for the common case:
   * trilinear, post-classified, uncropped. It computes exactly what Classify and
   * CompositeFrontToBack compute (same positions, weights, table lookups and operation order,
   * so the same pixels bit for bit) but keeps the pixel, the ray and the sampler in locals and
   * writes only its own local arrays, so the compiler need not reload them after every store
   * (Classify writes the ray's cell cache, which it cannot prove distinct from them; the gain
   * is in docs/ray-caster.md). With Gradient (shading or
   * gradient opacity on), Classify's ApplyGradientTerms is applied to each sample with opacity
   * as it is composited, so no shading is spent past the termination (CompositeDirectAny picks
   * the variant).
   *
   * With StopAtEmpty it stops, before compositing it, at the first sample whose trilinear cell
   * lies in an empty block at empty distance 2 or more (the cell's 8 corners are in that block,
   * so its value, a convex combination of them, is within the block's range: the sample
   * contributes nothing) and returns that step; the caller leaps from there. A sample in a lone
   * empty block (distance 1) is passed over like a transparent one. One range then spans any
   * number of non-empty blocks for the price of a shift, a multiply-add and a byte load per sample,
   * instead of a range (face crossings, a call, a partial batch) per block: at 2–4 voxels per
   * step a block holds only 2–4 samples. The byte is the flags of the cell's brick
   * (BlockGrid::GetBrickFlags), which also tell a transparent brick inside a non-empty block:
   * such a sample is not reconstructed or classified, and composited as nothing (adding
   * (1 - a)·0 leaves the pixel as it was, so skipping it changes no bit). How many samples
   * this spares on ch2 is in docs/ray-caster.md.
   *
   * Returns Terminated when the pixel reached the termination threshold, else the step where it
   * stopped (k1 when it did not).
   */
  template <bool StopAtEmpty>
  std::int64_t CompositeDirectAny(const RaySegment& s, std::int64_t k0, std::int64_t k1,
    AccumulatedRGBA& pixel, double threshold, std::int64_t& samples, RayScratch& scratch) const
  {
    return this->NeedsGradient
      ? this->CompositeDirect<StopAtEmpty, true>(s, k0, k1, pixel, threshold, samples, scratch)
      : this->CompositeDirect<StopAtEmpty, false>(s, k0, k1, pixel, threshold, samples, scratch);
  }

  template <bool StopAtEmpty, bool Gradient>
  std::int64_t CompositeDirect(const RaySegment& s, std::int64_t k0, std::int64_t k1,
    AccumulatedRGBA& pixel, double threshold, std::int64_t& samples, RayScratch& scratch) const
  {
    const double ox = s.IndexRay.Origin.x, oy = s.IndexRay.Origin.y, oz = s.IndexRay.Origin.z;
    const double dx = s.IndexRay.Direction.x, dy = s.IndexRay.Direction.y,
                 dz = s.IndexRay.Direction.z;
    const double near = s.Lattice.Near, step = s.Lattice.Step, offset = s.Lattice.Offset;
    const VolumeSampler<Scalar_t> volume = this->Volume;
    const BlockGrid* blocks = this->Blocks;
    const unsigned char* brickFlags = StopAtEmpty ? blocks->GetBrickFlags() : nullptr;
    const std::int64_t bricksX = StopAtEmpty ? blocks->GetBrickDims()[0] : 0;
    const std::int64_t bricksXY = StopAtEmpty ? bricksX * blocks->GetBrickDims()[1] : 0;
    constexpr int BrickShift = BlockGrid::BrickShift;
    FrontToBackAccumulator accumulated(pixel);
    double hitT = scratch.HitT;
    // Batches: the reconstructions of a batch, then its classifications, are independent of
    // each other, so the processor overlaps them instead of waiting on one sample's chain of
    // loads and arithmetic before the next; only the compositing is sequential. The ray still
    // stops at the first sample that reaches the threshold; at most size - 1 samples beyond
    // it are reconstructed and classified (and counted). Once the pixel has any opacity the
    // batches shrink to CompositeBatchOpaque: termination is then near (docs/ray-caster.md).
    constexpr int Batch = CompositeBatch;
    double ts[Batch], values[Batch];
    RGBA rgba[Batch];
    bool valid[Batch], skip[Batch];
    int size = Batch;
    for (std::int64_t k = k0; k < k1; k += size)
    {
      size = accumulated.Alpha() > 0.0 ? CompositeBatchOpaque : Batch;
      int n = k1 - k < size ? static_cast<int>(k1 - k) : size;
      bool stopped = false;
      for (int i = 0; i < n; ++i)
      {
        // SampleLattice::T for a full step: Start(k) + Offset·Δs.
        const double t = (near + static_cast<double>(k + i) * step) + offset * step;
        ts[i] = t;
        const double p[3] = { ox + t * dx, oy + t * dy, oz + t * dz };
        std::int64_t cell[3];
        volume.CellIndex(p, cell);
        skip[i] = false;
        if (StopAtEmpty)
        {
          const unsigned char flags = brickFlags[(cell[0] >> BrickShift) +
            bricksX * (cell[1] >> BrickShift) + bricksXY * (cell[2] >> BrickShift)];
          if (flags & BlockGrid::BrickInFarEmptyBlock)
          {
            n = i;
            stopped = true;
            break;
          }
          // A transparent brick: the sample contributes nothing; neither its weights nor its
          // voxels are computed (its value is never read: skip[i] short-cuts the classification).
          if (flags != 0)
          {
            skip[i] = true;
            continue;
          }
        }
        double w[3];
        const std::int64_t base = volume.CellWeights(p, cell, w);
        values[i] = volume.CornersAt(base, w);
      }
      for (int i = 0; i < n; ++i)
      {
        double c;
        valid[i] = !skip[i] && this->Table.Coordinate(values[i], c);
        rgba[i] = valid[i] ? this->Table.StepColor(c) : RGBA{ 0.f, 0.f, 0.f, 0.f };
      }
      samples += n;
      for (int i = 0; i < n; ++i)
      {
        if (!valid[i])
        {
          continue;
        }
        if (Gradient && rgba[i].A > 0.0f)
        {
          // Classify's gradient terms, at Classify's position, only for a sample that is
          // composited (none past the termination).
          const Vec3 p(ox + ts[i] * dx, oy + ts[i] * dy, oz + ts[i] * dz);
          this->ApplyGradientTerms(rgba[i], p, values[i], s);
        }
        if (accumulated.Alpha() == 0.0 && rgba[i].A > 0.0f)
        {
          hitT = ts[i];
        }
        accumulated.Under(rgba[i]);
        if (accumulated.Alpha() >= threshold)
        {
          pixel = accumulated.Get();
          scratch.HitT = hitT;
          return Terminated;
        }
      }
      if (stopped)
      {
        pixel = accumulated.Get();
        scratch.HitT = hitT;
        return k + n;
      }
    }
    pixel = accumulated.Get();
    scratch.HitT = hitT;
    return k1;
  }

  /**
   * The general path's CompositeDirect<true, ...>: composites the full steps from k0 through
   * CompositeSample (pre-classification, nearest reconstruction, cropping) and stops,
   * before compositing it, at the first sample whose trilinear cell lies in an empty block at
   * empty distance 2 or more. Samples in a transparent brick (a lone empty block's included)
   * are passed over unclassified, as in CompositeDirect (with pre-classification every corner
   * is then transparent, and with nearest reconstruction the voxel is a corner of the cell).
   * Returns Terminated or the step where it stopped (k1 when it did not).
   */
  std::int64_t CompositeUntilEmpty(const RaySegment& s, std::int64_t k0, std::int64_t k1,
    AccumulatedRGBA& pixel, double threshold, std::int64_t& samples, RayScratch& scratch) const
  {
    const unsigned char* brickFlags = this->Blocks->GetBrickFlags();
    const std::int64_t* bricks = this->Blocks->GetBrickDims();
    const std::int64_t bricksXY = bricks[0] * bricks[1];
    constexpr int shift = BlockGrid::BrickShift;
    for (std::int64_t k = k0; k < k1; ++k)
    {
      // The brick of the sample's trilinear cell, which also holds its nearest voxel.
      const Vec3 p = s.IndexRay.Origin + this->SampleT(s, k) * s.IndexRay.Direction;
      std::int64_t cell[3];
      double w[3];
      this->Volume.CellOf(p.x, p.y, p.z, w, cell);
      const unsigned char flags = brickFlags[(cell[0] >> shift) + bricks[0] * (cell[1] >> shift) +
        bricksXY * (cell[2] >> shift)];
      if (flags & BlockGrid::BrickInFarEmptyBlock)
      {
        return k;
      }
      if (flags != 0)
      {
        ++samples; // transparent: nothing to classify, shade or composite
        continue;
      }
      if (this->CompositeSample(s, k, pixel, threshold, samples, scratch))
      {
        return Terminated;
      }
    }
    return k1;
  }

  /// The block that holds index-space point p (clamped into the grid): the point's value lies
  /// in that block's range.
  VG_ALWAYS_INLINE void BlockOf(double x, double y, double z, std::int64_t b[3]) const
  {
    constexpr double perBlock = 1.0 / BlockGrid::BlockSize; // exact: a power of two
    const std::int64_t* dims = this->Blocks->GetDims();
    const double p[3] = { x * perBlock, y * perBlock, z * perBlock };
    for (int a = 0; a < 3; ++a)
    {
      const std::int64_t i = p[a] > 0.0 ? static_cast<std::int64_t>(p[a]) : 0;
      b[a] = i < dims[a] - 1 ? i : dims[a] - 1;
    }
  }

  /// True when the block holding p is empty: a sample there contributes nothing.
  VG_ALWAYS_INLINE bool InEmptyBlock(const Vec3& p) const
  {
    std::int64_t b[3];
    this->BlockOf(p.x, p.y, p.z, b);
    return this->Blocks->IsEmpty(this->Blocks->Id(b[0], b[1], b[2]));
  }

  /**
   * Front-to-back compositing of the full steps [k0, k1) with space leaping. From a sample
   * whose position lies in a non-empty block it composites (CompositeDirect with StopAtEmpty, or
   * CompositeUntilEmpty on the general path) up to the first sample whose cell lies in an empty
   * block at empty distance 2 or more. From a sample whose position lies in an empty block at
   * empty distance d >= 3 it skips every sample before the ray leaves the cube of blocks within
   * d - 1 of it (all empty). Near the data (d = 1 or 2, where those cubes are one block or 3³)
   * it walks the block grid instead, by a DDA, while the blocks are empty and at distance 1 or
   * 2, and skips every sample before the ray enters the first other block: one DDA step per
   * block instead of the chain from sample index to block and back per jump, since most jumps
   * of a ray come before its first non-empty block (docs/ray-caster.md). Only samples that
   * contribute nothing are
   * skipped (a skipped sample's position or cell is in an empty block, and the blocks overlap by
   * the interpolation support), so the pixels are those of the plain path bit for bit. Returns true
   * when the pixel reached the termination threshold.
   */
  bool CompositeLeaping(const RaySegment& s, std::int64_t k0, std::int64_t k1,
    AccumulatedRGBA& pixel, double threshold, std::int64_t& samples, RayScratch& scratch) const
  {
    const BlockGrid& blocks = *this->Blocks;
    constexpr double size = BlockGrid::BlockSize;
    const Vec3& o = s.IndexRay.Origin;
    const Vec3& d = s.IndexRay.Direction;
    // Per axis: the inverse direction, and 1 when the ray leaves a block through its upper
    // face (d > 0), 0 through its lower one; axes with d = 0 never end a range.
    const BlockSteps steps(d);
    const double* inverse = steps.Inverse;
    const double* ahead = steps.Ahead;
    const double near = s.Lattice.Near, step = s.Lattice.Step, offset = s.Lattice.Offset;
    const double perStep = this->PerStep; // only rounds ranges; samples stay on Start(k)
    const double far = s.Inside.Far;
    // The block walk near the data goes on through empty blocks at empty distance 1 or 2.
    auto nearAndEmpty = [&blocks](std::int64_t id)
    {
      return blocks.IsEmpty(id) && blocks.GetEmptyDistance(id) < 3;
    };
    std::int64_t k = k0;
    while (k < k1)
    {
      // The sample's position exactly as CompositeDirect computes it.
      const double t = (near + static_cast<double>(k) * step) + offset * step;
      std::int64_t b[3];
      this->BlockOf(o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2], b);
      const std::int64_t id = blocks.Id(b[0], b[1], b[2]);
      if (!blocks.IsEmpty(id))
      {
        const std::int64_t stop = this->DirectComposite
          ? this->CompositeDirectAny<true>(s, k, k1, pixel, threshold, samples, scratch)
          : this->CompositeUntilEmpty(s, k, k1, pixel, threshold, samples, scratch);
        if (stop == Terminated)
        {
          return true;
        }
        // stop == k: the sample's cell is in an empty block although its position's block is
        // not (a cell clamped at the upper face); it contributes nothing.
        k = stop > k ? stop : k + 1;
        continue;
      }
      const int distance = blocks.GetEmptyDistance(id);
      double tExit = std::numeric_limits<double>::infinity();
      if (distance >= 3)
      {
        const double r = static_cast<double>(distance - 1);
        // Where the ray leaves the cube of blocks within r of b: the nearest face crossing
        // ahead.
        for (int a = 0; a < 3; ++a)
        {
          if (d[a] != 0)
          {
            const double face = (static_cast<double>(b[a]) + ahead[a] + (d[a] > 0 ? r : -r)) * size;
            const double ta = (face - o[a]) * inverse[a];
            tExit = ta < tExit ? ta : tExit;
          }
        }
      }
      else
      {
        // Near the data (empty distance 1 or 2) the cubes are single blocks or 3³: walk the
        // block grid instead, block by block, while the blocks are empty and near, and go on
        // from where the ray enters the first that is not (every sample passed over lies in
        // an empty block, as with the jumps). The branch-free walk the extreme searches use
        // too (WalkBlocksWhile), not BlockWalker: the walker's construction per ray and
        // Restart per run (six divisions) and its branching Advance cost more than the walk
        // saves here (docs/ray-caster.md).
        tExit = this->WalkBlocksWhile(steps, o, b, far, nearAndEmpty);
      }
      // First full step whose sample lies at or beyond tExit, and at least the next one.
      const std::int64_t kEnd = s.Lattice.FirstAtOrBeyond(tExit, perStep, k1);
      k = kEnd > k ? kEnd : k + 1;
    }
    return false;
  }

  RGBA BackToFront(const RaySegment& s, std::int64_t& samples, RayScratch& scratch) const
  {
    scratch.Ranges.clear();
    this->WalkNonEmpty(s,
      [&](std::int64_t k0, std::int64_t k1)
      {
        scratch.Ranges.emplace_back(k0, k1);
        return true;
      });
    AccumulatedRGBA pixel;
    for (auto range = scratch.Ranges.rbegin(); range != scratch.Ranges.rend(); ++range)
    {
      for (std::int64_t k = range->second - 1; k >= range->first; --k)
      {
        ++samples;
        RGBA rgba;
        if (this->Classify(s, k, rgba))
        {
          CompositeBackToFront(pixel, rgba);
          if (rgba.A > 0.0f)
          {
            scratch.HitT = this->SampleT(s, k); // the last assignment is the nearest
          }
        }
      }
    }
    return pixel.ToFloat();
  }

  /**
   * Maximum (or minimum) intensity: the extreme reconstructed scalar along the ray, then
   * classified with the transfer function's own opacity, as VTK's mappers do. Blocks whose
   * range cannot beat the running extreme are skipped (lossless). No finite sample: transparent.
   */
  RGBA Extremum(const RaySegment& s, std::int64_t& samples, bool maximum, RayScratch& scratch) const
  {
    double bestT = std::numeric_limits<double>::quiet_NaN();
    double best =
      maximum ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    bool found = false;
    this->Walk(
      s,
      [&](std::int64_t id)
      {
        return found &&
          (maximum ? this->Blocks->GetMax(id) <= best : this->Blocks->GetMin(id) >= best);
      },
      [&](std::int64_t k0, std::int64_t k1)
      {
        for (std::int64_t k = k0; k < k1; ++k)
        {
          ++samples;
          if (found && this->Settings.Linear && !this->Geometry.CropRegions)
          {
            // A trilinear value never leaves its cell's corner range: when that range cannot
            // beat the running extreme, the interpolation is skipped (lossless).
            const Vec3 p = s.IndexRay.Origin + this->SampleT(s, k) * s.IndexRay.Direction;
            double w[3];
            this->Volume.Cell(p, s.Cache, w);
            s.Cache.UpdateRange();
            if (maximum ? !(s.Cache.Max > best) : !(s.Cache.Min < best))
            {
              continue;
            }
          }
          const double v = this->Scalar(s, k);
          if (std::isfinite(v) && (maximum ? v > best : v < best))
          {
            best = v;
            bestT = this->SampleT(s, k);
            found = true;
          }
        }
        return true;
      });
    this->RefineExtremum(s, maximum, found, best, bestT, samples);
    return this->ExtremeColor(found, best, bestT, scratch);
  }

  /**
   * Settings.ExtremumRefinement halvings of the step about the extreme sample of a sampled
   * search: level l evaluates the reconstruction at bestT ± Δs/2^l (where that lies on the ray
   * within the box and clipping, and outside cropped regions) and moves to whichever beats
   * the extreme (ties keep it). It searches around the sample that won, so a peak between
   * two samples is found to within Δs/2^(L+1) instead of Δs/2, at 2 samples per level per
   * ray (counted). Near a smooth top the shortfall is quadratic in the distance, so it falls
   * up to 4x per level; below a cell the trilinear field is only piecewise smooth (kinks at
   * the voxel planes), where it falls about 2x (measured 3.1x, 2.8x, 2.0x, 2.1x on a
   * Gaussian blob at 3 voxels per step, VG.RayCastAnalytic). It can miss a peak that lies beside
   * another sample, as the samples can, and every value it takes is the reconstruction's at a point
   * of the ray, so the result never exceeds the true extreme. The search's own result, and so every
   * path that gives it bit for bit (seeded, with blocks, any thread count), refines to the same
   * pixel.
   */
  void RefineExtremum(const RaySegment& s, bool maximum, bool found, double& best, double& bestT,
    std::int64_t& samples) const
  {
    double h = this->Settings.SampleDistance;
    for (int level = 0; found && level < this->Settings.ExtremumRefinement; ++level)
    {
      h *= 0.5;
      const double around = bestT;
      for (const double t : { around - h, around + h })
      {
        if (!(t >= s.Inside.Near && t <= s.Inside.Far))
        {
          continue;
        }
        const Vec3 p = s.IndexRay.Origin + t * s.IndexRay.Direction;
        if (this->Geometry.Cropped(p))
        {
          continue;
        }
        ++samples;
        const double v = this->Volume.Sample(p, this->Settings.Linear, s.Cache);
        if (std::isfinite(v) && (maximum ? v > best : v < best))
        {
          best = v;
          bestT = t;
        }
      }
    }
  }

  /// The colour of an extreme found at bestT, classified with the transfer function's own
  /// opacity, as VTK's mappers do; transparent when none was found (no finite value).
  RGBA ExtremeColor(bool found, double best, double bestT, RayScratch& scratch) const
  {
    double c;
    if (!found || !this->Table.Coordinate(best, c))
    {
      return RGBA{ 0.f, 0.f, 0.f, 0.f };
    }
    scratch.HitT = bestT;
    return this->Table.UnitColor(c);
  }

  /**
   * Maximum (or minimum) intensity over the samples, trilinear and uncropped, with blocks: the
   * sample Extremum finds (the same value and position, bit for bit), found with far less work.
   * Samples are visited in order from their index (position o + Start(k) d, as Extremum
   * computes it; the lattice's offset is 0 here); a sample counts only if its value is finite
   * and beats the running extreme (ties: the first wins). Three levels pass over what cannot
   * beat it or reach the seeds' bar (RayScratch::Seed: the value of the ray's own sample nearest
   * to where a neighbouring ray found its extreme, so the extreme is at least that):
   * - blocks, by a DDA over the block grid (WalkBlocksWhile) while the block's range (GetMax,
   *   which covers a voxel beyond the block's points, so a sample rounded across a face is
   *   still covered) cannot; the walk resumes at the first sample at or past where the ray
   *   enters the first block that can;
   * - bricks inside a visited block, from one byte per sample (the brick's coded bound,
   *   decoded with the block's range, against the running prune);
   * - cells, from their eight corners, before interpolating (a trilinear value is a convex
   *   combination of its corners, and a non-finite corner makes the value non-finite).
   * prune is just below the bar, so a sample that only reaches the bar is still looked at: the
   * first sample that attains the extreme wins with or without seeds. Each cell loaded counts
   * as a sample.
   */
  template <bool Maximum>
  RGBA SampledExtremum(const RaySegment& s, std::int64_t& samples, RayScratch& scratch) const
  {
    constexpr bool maximum = Maximum;
    const BlockGrid& blocks = *this->Blocks;
    const Vec3& o = s.IndexRay.Origin;
    const Vec3& d = s.IndexRay.Direction;
    const SampleLattice& lattice = s.Lattice;
    const std::int64_t n = s.Count;
    double best =
      maximum ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    double bestT = std::numeric_limits<double>::quiet_NaN();
    bool found = false;
    double w[3];
    std::int64_t cell[3];
    double p[3];
    // A local copy of the sampler, and a local sample count: nothing the loop stores can then
    // alias the sampler's fields, which stay in registers.
    const VolumeSampler<Scalar_t> volume = this->Volume;
    std::int64_t loaded = 0;
    // Sample k's position and cell, exactly as VolumeSampler::Trilinear finds them for
    // Extremum's position; its weights and the cell's offset (weigh) only where it is needed.
    auto place = [&](std::int64_t k)
    {
      const double t = lattice.Start(k);
      p[0] = o.x + t * d.x;
      p[1] = o.y + t * d.y;
      p[2] = o.z + t * d.z;
      volume.CellIndex(p, cell);
    };
    auto weigh = [&]()
    {
      return volume.CellWeights(p, cell, w);
    };
    double bar = best;
    for (double seedT : s.SeedT)
    {
      if (!std::isfinite(seedT))
      {
        continue;
      }
      // The sample nearest to the seed's point (any sample would do: it only sets the bar).
      const double x = (seedT - lattice.Near) * this->PerStep;
      std::int64_t k = 0;
      if (x > 0)
      {
        k = x < static_cast<double>(n - 1) ? static_cast<std::int64_t>(x + 0.5) : n - 1;
      }
      double c[8];
      place(k);
      volume.CornersFrom(weigh(), c);
      const double v = VolumeSampler<Scalar_t>::Interpolate(c, w);
      if (std::isfinite(v))
      {
        bar = maximum ? std::max(bar, v) : std::min(bar, v);
      }
    }
    double prune = JustBeyond<maximum>(bar);
    auto cannotContribute = [&](std::int64_t id)
    {
      return maximum ? blocks.GetMax(id) <= prune : blocks.GetMin(id) >= prune;
    };
    const unsigned char* codes = maximum ? blocks.GetBrickHighCodes() : blocks.GetBrickLowCodes();
    const std::int64_t bricksX = blocks.GetBrickDims()[0];
    const std::int64_t bricksXY = bricksX * blocks.GetBrickDims()[1];
    const BlockSteps steps(d);
    const double far = s.Inside.Far;
    std::int64_t k = 0;
    place(0);
    for (;;)
    {
      // The block of the sample's cell (cell indices are at most LastCell, whose block is the
      // grid's last).
      std::int64_t b[3] = { cell[0] >> BlockShift, cell[1] >> BlockShift, cell[2] >> BlockShift };
      const std::int64_t id = blocks.Id(b[0], b[1], b[2]);
      if (cannotContribute(id))
      {
        const double tExit = this->WalkBlocksWhile(steps, o, b, far, cannotContribute);
        if (!(tExit < far))
        {
          break; // no block ahead can contribute
        }
        // The first sample at or beyond tExit, and at least the next one.
        const std::int64_t kEnd = lattice.FirstAtOrBeyond(tExit, this->PerStep, n);
        k = kEnd > k ? kEnd : k + 1;
        if (k >= n)
        {
          break;
        }
        place(k);
        continue;
      }
      // The brick's decoded bound (BlockGrid::BrickRange) against the running prune, per
      // sample: for the maximum, a code below 255 decodes to bmin + code·step, and the top code
      // to the block's max, which is above prune here (the block was not passed over); the
      // minimum mirrors it. A block whose codes carry nothing (step 0) skips no brick.
      // The step is span / 255 (BlockGrid::CodeStep) up to an ulp: times a code of at most 254
      // that moves the bound far less than the whole step by which it lies beyond the brick's
      // true bound (BlockGrid::BrickRange).
      const double span = blocks.GetMax(id) - blocks.GetMin(id);
      const bool coded = span > 0 && span <= std::numeric_limits<double>::max();
      const double codeStep = span * (1.0 / 255.0);
      const double bbase = blocks.GetMin(id);
      bool inBlock = true;
      while (inBlock)
      {
        const std::int64_t q = (cell[0] >> BlockGrid::BrickShift) +
          bricksX * (cell[1] >> BlockGrid::BrickShift) +
          bricksXY * (cell[2] >> BlockGrid::BrickShift);
        const int code = codes[q];
        const double decoded = bbase + code * codeStep;
        const bool brickSkip =
          coded && (maximum ? (code < 255 && decoded <= prune) : (code > 0 && decoded >= prune));
        if (!brickSkip)
        {
          ++loaded;
          double c[8];
          volume.CornersFrom(weigh(), c);
          double extreme = c[0];
          for (int i = 1; i < 8; ++i)
          {
            extreme =
              maximum ? (c[i] > extreme ? c[i] : extreme) : (c[i] < extreme ? c[i] : extreme);
          }
          if (maximum ? extreme > prune : extreme < prune)
          {
            const double v = VolumeSampler<Scalar_t>::Interpolate(c, w);
            if (std::isfinite(v) && (maximum ? v > best : v < best))
            {
              best = v;
              bestT = lattice.T(k);
              found = true;
              prune = maximum ? std::max(prune, v) : std::min(prune, v);
            }
          }
        }
        if (++k >= n)
        {
          samples += loaded;
          this->RefineExtremum(s, Maximum, found, best, bestT, samples);
          return this->ExtremeColor(found, best, bestT, scratch);
        }
        place(k);
        inBlock = (cell[0] >> BlockShift) == b[0] && (cell[1] >> BlockShift) == b[1] &&
          (cell[2] >> BlockShift) == b[2];
      }
    }
    samples += loaded;
    this->RefineExtremum(s, Maximum, found, best, bestT, samples);
    return this->ExtremeColor(found, best, bestT, scratch);
  }

  /// Per ray, what WalkBlocksWhile steps with.
  struct BlockSteps
  {
    explicit BlockSteps(const Vec3& d)
    {
      for (int a = 0; a < 3; ++a)
      {
        this->Inverse[a] = d[a] != 0 ? 1.0 / d[a] : 0.0;
        this->Ahead[a] = d[a] > 0 ? 1.0 : 0.0;
        this->Delta[a] = BlockGrid::BlockSize * std::abs(this->Inverse[a]);
        this->Step[a] = d[a] > 0 ? 1 : -1;
      }
    }
    double Inverse[3]; ///< 1 / d, 0 on an axis the ray does not cross
    double Ahead[3];   ///< 1 when the ray leaves a block through its upper face (d > 0), else 0
    double Delta[3];   ///< B / |d|: t from one face to the next on the axis
    std::int64_t Step[3];
  };

  /**
   * A DDA over the block grid from block b, which holds the ray's point, front to back, one
   * block per step (the lowest axis first on ties), while passOver(id) holds for the block
   * entered. Returns the t where the ray enters the first block for which it does not (b is
   * then that block); a t at or beyond `far` when the ray gets there first, or the t where it
   * leaves the grid (b then outside it). Branch-free steps in scalars; the faces are
   * accumulated (t += B / |d|), so the t returned is within rounding of the face: it only says
   * where the caller resumes, whose samples' positions still follow from their index.
   */
  template <class PassOver>
  VG_ALWAYS_INLINE double WalkBlocksWhile(
    const BlockSteps& w, const Vec3& o, std::int64_t b[3], double far, PassOver& passOver) const
  {
    constexpr double size = BlockGrid::BlockSize;
    const std::int64_t* dims = this->Blocks->GetDims();
    const double inf = std::numeric_limits<double>::infinity();
    double tx = w.Inverse[0] != 0 ? ((b[0] + w.Ahead[0]) * size - o[0]) * w.Inverse[0] : inf;
    double ty = w.Inverse[1] != 0 ? ((b[1] + w.Ahead[1]) * size - o[1]) * w.Inverse[1] : inf;
    double tz = w.Inverse[2] != 0 ? ((b[2] + w.Ahead[2]) * size - o[2]) * w.Inverse[2] : inf;
    const std::int64_t nx = dims[0], nxy = dims[0] * dims[1];
    std::int64_t bx = b[0], by = b[1], bz = b[2];
    std::int64_t id = bx + nx * by + nxy * bz;
    double tExit;
    for (;;)
    {
      const bool stepX = tx <= ty && tx <= tz;
      const bool stepY = !stepX && ty <= tz;
      const bool stepZ = !stepX && !stepY;
      tExit = stepX ? tx : (stepY ? ty : tz);
      bx += stepX ? w.Step[0] : 0;
      by += stepY ? w.Step[1] : 0;
      bz += stepZ ? w.Step[2] : 0;
      id += stepX ? w.Step[0] : (stepY ? w.Step[1] * nx : w.Step[2] * nxy);
      tx = stepX ? tx + w.Delta[0] : tx;
      ty = stepY ? ty + w.Delta[1] : ty;
      tz = stepZ ? tz + w.Delta[2] : tz;
      if ((static_cast<std::uint64_t>(bx) >= static_cast<std::uint64_t>(dims[0])) |
          (static_cast<std::uint64_t>(by) >= static_cast<std::uint64_t>(dims[1])) |
          (static_cast<std::uint64_t>(bz) >= static_cast<std::uint64_t>(dims[2])) ||
        !(tExit < far) || !passOver(id))
      {
        break;
      }
    }
    b[0] = bx;
    b[1] = by;
    b[2] = bz;
    return tExit;
  }

  /**
   * Maximum (or minimum) intensity, exact: the extreme of the trilinear reconstruction over the
   * ray's whole interval rather than over samples on it, so the sample distance plays no part.
   * Along a line the trilinear field is a cubic in t within each cell. The ray's cells are
   * visited in order (3D DDA, cell faces at integer index coordinates); a cell whose corner
   * range cannot beat the running extreme is passed over, and in the others the extreme of the
   * cubic over the chord is the best of its ends and the zeros of its derivative inside
   * (CellExtreme). Every candidate is the reconstruction at a point of the chord (clamped into
   * the cell), so the result never beats the true extreme by more than rounding, and no sample
   * on the ray beats it. With blocks the walk has two levels: a DDA over the blocks passes
   * over every block whose cells' range (BlockGrid::GetCellMax, without the gradient margin)
   * cannot beat the running extreme, touching none of its cells, and the cell DDA starts only
   * in the others. Blocks, bricks and cells must also reach the seeds' bar (RayScratch::Seed):
   * values of the reconstruction at points of this ray, so nothing below the bar can be its
   * extreme, and, as neighbouring pixels' maxima are close, most blocks and cells are then
   * passed over from the first one. Inside a block, a cell whose brick's coarse range (one
   * byte, against a threshold code taken once per block) cannot beat the running extreme or
   * reach the bar is stepped over without loading its corners (cells examined and loaded per
   * frame: docs/ray-caster.md). Cells with a non-finite corner are empty, as the
   * samples in them are for Extremum. Each cell loaded counts as a sample.
   */
  template <bool Maximum>
  RGBA ExactExtremum(const RaySegment& s, std::int64_t& samples, RayScratch& scratch) const
  {
    constexpr bool maximum = Maximum;
    const Vec3& o = s.IndexRay.Origin;
    const Vec3& d = s.IndexRay.Direction;
    const std::int64_t* lastCell = this->Volume.GetLastCell();
    const std::int64_t* last = this->Volume.GetLast();
    const double far = s.Inside.Far;
    double inverse[3];
    for (int a = 0; a < 3; ++a)
    {
      // A one-voxel axis has a single layer and no faces to cross.
      inverse[a] = (d[a] != 0 && last[a] > 0) ? 1.0 / d[a] : 0.0;
    }
    // Beats the running extreme (anything beats it before the first finite value).
    double best =
      maximum ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    double bestT = std::numeric_limits<double>::quiet_NaN();
    bool found = false;
    auto beats = [&](double v)
    {
      return !found || (maximum ? v > best : v < best);
    };
    // What a block, brick or cell must beat to be looked at: the running extreme, and the
    // seeds' bar (prune is just below the bar, so a cell that only reaches the bar is still
    // looked at: the first point that attains the extreme wins, with or without seeds).
    double bar = best;
    double prune = best;
    auto offer = [&](double v, double t)
    {
      if (beats(v))
      {
        best = v;
        bestT = t;
        found = true;
        prune = maximum ? std::max(prune, v) : std::min(prune, v);
      }
    };
    std::int64_t cell[3];
    double tNext[3];
    // The cells holding the ray's point at t; the faces ahead of them. tNext follows from the
    // cell index alone (not accumulated), so a cell's chord does not depend on how the walk
    // reached it.
    auto enter = [&](double t)
    {
      for (int a = 0; a < 3; ++a)
      {
        cell[a] = ClampedCell(o[a] + t * d[a], lastCell[a]);
      }
    };
    // Where the ray crosses the face ahead of cell index c on axis a (infinity on an axis it
    // does not cross).
    double faceOffset[3]; // (d > 0 ? 1 : 0) - o: the face ahead of cell c is at c + this
    for (int a = 0; a < 3; ++a)
    {
      faceOffset[a] = (d[a] > 0 ? 1.0 : 0.0) - o[a];
    }
    auto faceOf = [&](int a, std::int64_t c)
    {
      return inverse[a] == 0.0 ? std::numeric_limits<double>::infinity()
                               : (static_cast<double>(c) + faceOffset[a]) * inverse[a];
    };
    auto faces = [&]()
    {
      for (int a = 0; a < 3; ++a)
      {
        tNext[a] = faceOf(a, cell[a]);
      }
    };
    for (double seedT : s.SeedT)
    {
      if (!std::isfinite(seedT))
      {
        continue;
      }
      // The seed: the reconstruction at a point of the ray, so a value the true extreme reaches
      // (up to rounding), and nothing below it can be the extreme. It is a bar, not a
      // candidate: the candidates are those the walk finds, in its order, so the seeds change
      // neither the extreme nor where it is reported. Its cell must be finite, as every
      // examined cell must.
      const double t = std::min(far, std::max(s.Inside.Near, seedT));
      double w[3];
      std::int64_t seedCell[3];
      const std::int64_t seedBase =
        this->Volume.CellOf(o.x + t * d.x, o.y + t * d.y, o.z + t * d.z, w, seedCell);
      double c[8];
      this->Volume.CornersFrom(seedBase, c);
      if (FiniteCorners(c))
      {
        const double v = VolumeSampler<Scalar_t>::Interpolate(c, w);
        bar = maximum ? std::max(bar, v) : std::min(bar, v);
      }
    }
    prune = JustBeyond<maximum>(bar);
    const BlockGrid* blocks = this->Blocks;
    const std::int64_t* stride = this->Volume.GetStride();
    std::int64_t strideStep[3], cellStep[3];
    for (int a = 0; a < 3; ++a)
    {
      strideStep[a] = d[a] > 0 ? stride[a] : -stride[a];
      cellStep[a] = d[a] > 0 ? 1 : -1;
    }
    constexpr std::int64_t size = BlockGrid::BlockSize;
    static_assert((size & (size - 1)) == 0, "the block size is a power of two");
    const unsigned char* brickCodes =
      blocks ? (maximum ? blocks->GetBrickHighCodes() : blocks->GetBrickLowCodes()) : nullptr;
    const std::int64_t bricksX = blocks ? blocks->GetBrickDims()[0] : 0;
    const std::int64_t bricksXY = blocks ? bricksX * blocks->GetBrickDims()[1] : 0;
    const std::int64_t noBlocks[3] = { 1, 1, 1 };
    const std::int64_t* blockDims = blocks ? blocks->GetDims() : noBlocks;
    // A block can be passed over when its cells' range cannot beat the running extreme (before
    // the first finite value best is -/+infinity, which only a block without a finite voxel
    // cannot beat, and all of its cells are empty anyway). Without blocks, one block holds all.
    auto cannotContribute = [&](std::int64_t id)
    {
      return maximum ? blocks->GetCellMax(id) <= prune : blocks->GetCellMin(id) >= prune;
    };
    auto skippable = [&](const std::int64_t bc[3])
    {
      if (!blocks)
      {
        return false;
      }
      return cannotContribute(blocks->Id(bc[0], bc[1], bc[2]));
    };
    const BlockSteps blockSteps(d); // for the block walk
    double t0 = s.Inside.Near;
    enter(t0);
    bool entered = true; // cell (and t0) hold the ray's current cell
    for (;;)
    {
      // Block level: the walk's own DDA over the blocks, passing over those that cannot beat
      // the running extreme or reach the bar without touching their cells.
      std::int64_t bc[3];
      for (int a = 0; a < 3; ++a)
      {
        // cell >= 0: the shift is the floor division by the (power-of-two) block size.
        bc[a] = blocks ? std::min(cell[a] >> BlockShift, blockDims[a] - 1) : 0;
      }
      if (skippable(bc))
      {
        // The blocks that cannot contribute, passed over by the shared block walk: the face
        // where it stops only says where the walk re-enters the cells, whose chords then follow
        // from the cell indices again.
        const double tExit = this->WalkBlocksWhile(blockSteps, o, bc, far, cannotContribute);
        if (!(tExit < far) ||
          (static_cast<std::uint64_t>(bc[0]) >= static_cast<std::uint64_t>(blockDims[0])) |
            (static_cast<std::uint64_t>(bc[1]) >= static_cast<std::uint64_t>(blockDims[1])) |
            (static_cast<std::uint64_t>(bc[2]) >= static_cast<std::uint64_t>(blockDims[2])))
        {
          break;
        }
        t0 = std::max(t0, tExit);
        // Into block bc at t0: its cells, even where rounding puts the point just outside.
        enter(t0);
        for (int a = 0; a < 3; ++a)
        {
          const std::int64_t lo = bc[a] * size;
          const std::int64_t hi = std::min(lo + size - 1, lastCell[a]);
          cell[a] = std::min(hi, std::max(lo, cell[a]));
        }
        entered = true;
      }
      if (entered)
      {
        faces();
        entered = false;
      }
      // Cell level, inside block bc until the ray leaves it. A cell whose brick's coarse range
      // cannot beat the running extreme as it stood when the walk entered the block, or
      // reach the bar, is passed over without loading it.
      int brickThreshold = -1;
      if (blocks)
      {
        const std::int64_t id = blocks->Id(bc[0], bc[1], bc[2]);
        brickThreshold =
          maximum ? blocks->HighCodeAtMost(id, prune) : blocks->LowCodeAtLeast(id, prune);
      }
      std::int64_t base = 0;
      for (int a = 0; a < 3; ++a)
      {
        base += cell[a] * stride[a];
      }
      // The walk's state in scalars, so that the step below is free of stores and loads
      // indexed by the axis (their latency chained one step to the next). Per axis, the face
      // ahead and the one after it, each from its cell index as faceOf computes it (not
      // accumulated, so a chord does not depend on how the walk reached its cell): a step
      // takes the next face from the second, and the new second is computed off the chain.
      std::int64_t cx = cell[0], cy = cell[1], cz = cell[2];
      double tx = tNext[0], ty = tNext[1], tz = tNext[2];
      double ux = faceOf(0, cx + cellStep[0]), uy = faceOf(1, cy + cellStep[1]),
             uz = faceOf(2, cz + cellStep[2]);
      const std::int64_t sx = cellStep[0], sy = cellStep[1], sz = cellStep[2];
      const double fx = faceOffset[0], fy = faceOffset[1], fz = faceOffset[2];
      const double ix = inverse[0], iy = inverse[1], iz = inverse[2];
      // The cell index on each axis where the ray enters the next block (-2: never).
      std::int64_t limit[3] = { -2, -2, -2 };
      if (blocks)
      {
        for (int a = 0; a < 3; ++a)
        {
          limit[a] = d[a] > 0 ? (bc[a] + 1) * size : bc[a] * size - 1;
        }
      }
      bool done = false;
      for (;;)
      {
        const double t1 = std::min(far, std::min(tx, std::min(ty, tz)));
        bool brickSkip = false;
        if (blocks)
        {
          const std::int64_t q = (cx >> 1) + bricksX * (cy >> 1) + bricksXY * (cz >> 1);
          brickSkip = maximum ? static_cast<int>(brickCodes[q]) <= brickThreshold
                              : static_cast<int>(brickCodes[q]) >= brickThreshold;
        }
        if (!brickSkip)
        {
          ++samples;
          double c[8];
          this->Volume.CornersFrom(base, c);
          double extreme = c[0];
          for (int q = 1; q < 8; ++q)
          {
            extreme =
              maximum ? (c[q] > extreme ? c[q] : extreme) : (c[q] < extreme ? c[q] : extreme);
          }
          if ((maximum ? extreme > prune : extreme < prune) && FiniteCorners(c))
          {
            const std::int64_t here[3] = { cx, cy, cz };
            this->CellExtreme(c, here, o, d, t0, std::max(t0, t1), maximum, offer);
          }
        }
        if (!(t1 < far))
        {
          done = true;
          break;
        }
        // Next cell: across the nearest face (ties: the lowest axis first, the others follow).
        const bool stepX = tx <= ty && tx <= tz;
        const bool stepY = !stepX && ty <= tz;
        const bool stepZ = !stepX && !stepY;
        cx += stepX ? sx : 0;
        cy += stepY ? sy : 0;
        cz += stepZ ? sz : 0;
        base += stepX ? strideStep[0] : (stepY ? strideStep[1] : strideStep[2]);
        tx = stepX ? ux : tx;
        ty = stepY ? uy : ty;
        tz = stepZ ? uz : tz;
        // faceOf without its test: an axis the ray does not cross is never stepped.
        ux = stepX ? (static_cast<double>(cx + sx) + fx) * ix : ux;
        uy = stepY ? (static_cast<double>(cy + sy) + fy) * iy : uy;
        uz = stepZ ? (static_cast<double>(cz + sz) + fz) * iz : uz;
        t0 = std::max(t0, t1);
        if ((static_cast<std::uint64_t>(cx) > static_cast<std::uint64_t>(lastCell[0])) |
          (static_cast<std::uint64_t>(cy) > static_cast<std::uint64_t>(lastCell[1])) |
          (static_cast<std::uint64_t>(cz) > static_cast<std::uint64_t>(lastCell[2])))
        {
          done = true; // left the volume (only through rounding at the exit face)
          break;
        }
        if ((cx == limit[0]) | (cy == limit[1]) | (cz == limit[2]))
        {
          break; // into the next block: the block level decides whether to look at its cells
        }
      }
      cell[0] = cx;
      cell[1] = cy;
      cell[2] = cz;
      tNext[0] = tx;
      tNext[1] = ty;
      tNext[2] = tz;
      if (done)
      {
        break;
      }
    }
    return this->ExtremeColor(found, best, bestT, scratch);
  }

  /**
   * A value a little below v (above, for the minimum), for the extreme searches' prune: a
   * block, brick or cell is then looked at when it only reaches the bar v. Any value beyond v
   * would do (one further away only prunes less): v moved by 2^-50 of itself and 2^-1000, at
   * least 4 ulps for a normal v (the libm nextafter, per ray, cost more). Infinite v stays, and
   * a v within 2^-50 of the largest double may become infinite, which only prunes nothing.
   */
  template <bool Maximum>
  VG_ALWAYS_INLINE static double JustBeyond(double v)
  {
    const double margin = std::abs(v) * 0x1p-50 + 0x1p-1000;
    return Maximum ? v - margin : v + margin;
  }

  /// Whether all eight corners are finite (always, for integer voxels).
  VG_ALWAYS_INLINE static bool FiniteCorners(const double c[8])
  {
    bool finite = true;
    if (!std::is_integral<Scalar_t>::value)
    {
      for (int q = 0; q < 8; ++q)
      {
        finite = finite && std::abs(c[q]) <= std::numeric_limits<double>::max();
      }
    }
    return finite;
  }

  /**
   * Offers offer(value, t) (which keeps the best) the extreme candidates of the trilinear field
   * of corners c over the ray's chord [t0, t1] through `cell`. With s in [0, 1] along the chord
   * the weights are w(s) = u + s v, and the three lerps of trilinear interpolation (along x,
   * then y, then z) turn into products of polynomials in s: the x edges are linear, the y faces
   * quadratic and the field f(s) = a0 + a1 s + a2 s² + a3 s³ cubic, exactly. a0 is computed with
   * the very operations of VolumeSampler::Interpolate at s = 0, so it equals the sample there
   * bit for bit. The Bernstein coefficients b0..b3 of f bound it over the chord (convex hull):
   * when b1 and b2 cannot beat the better end, the ends are the candidates; otherwise so are
   * the zeros of f' = a1 + 2 a2 s + 3 a3 s² inside (0, 1), from the cancellation-free quadratic
   * formula, evaluated by Horner's rule (a rounded root moves the point; the value's error is
   * second order there).
   */
  template <class Offer>
  VG_ALWAYS_INLINE void CellExtreme(const double c[8], const std::int64_t cell[3], const Vec3& o,
    const Vec3& d, double t0, double t1, bool maximum, Offer& offer) const
  {
    double u[3], v[3];
    const std::int64_t* last = this->Volume.GetLast();
    for (int a = 0; a < 3; ++a)
    {
      if (last[a] == 0)
      {
        u[a] = v[a] = 0.0; // a one-voxel axis: weight 0
        continue;
      }
      const double base = static_cast<double>(cell[a]);
      const double wa = std::min(1.0, std::max(0.0, o[a] + t0 * d[a] - base));
      const double wb = std::min(1.0, std::max(0.0, o[a] + t1 * d[a] - base));
      u[a] = wa;
      v[a] = wb - wa;
    }
    // x edges: e_k(s) = p_k + q_k s.
    double p[4], q[4];
    for (int k = 0; k < 4; ++k)
    {
      const double delta = c[2 * k + 1] - c[2 * k];
      p[k] = c[2 * k] + u[0] * delta;
      q[k] = v[0] * delta;
    }
    // y faces: g(s) = e_lo + w1(s) (e_hi - e_lo) = g0 + g1 s + g2 s².
    auto face = [&](int lo, int hi, double g[3])
    {
      const double h0 = p[hi] - p[lo], h1 = q[hi] - q[lo];
      g[0] = p[lo] + u[1] * h0;
      g[1] = q[lo] + u[1] * h1 + v[1] * h0;
      g[2] = v[1] * h1;
    };
    double g[3], gz[3];
    face(0, 1, g);
    face(2, 3, gz);
    const double G0 = gz[0] - g[0], G1 = gz[1] - g[1], G2 = gz[2] - g[2];
    const double a0 = g[0] + u[2] * G0;
    const double a1 = g[1] + u[2] * G1 + v[2] * G0;
    const double a2 = g[2] + u[2] * G2 + v[2] * G1;
    const double a3 = v[2] * G2;
    const double f1 = a0 + a1 + a2 + a3;
    offer(a0, t0);
    offer(f1, t1);
    const double b1 = a0 + a1 * (1.0 / 3.0);
    const double b2 = a0 + a1 * (2.0 / 3.0) + a2 * (1.0 / 3.0);
    const bool interior =
      maximum ? std::max(b1, b2) > std::max(a0, f1) : std::min(b1, b2) < std::min(a0, f1);
    if (!interior || !(t1 > t0))
    {
      return;
    }
    // Zeros of f'(s) = A s² + B s + C.
    const double A = 3.0 * a3, B = 2.0 * a2, C = a1;
    double roots[2];
    int n = 0;
    if (A == 0.0)
    {
      if (B != 0.0)
      {
        roots[n++] = -C / B;
      }
    }
    else
    {
      const double disc = B * B - 4.0 * A * C;
      if (disc >= 0.0)
      {
        const double r = -0.5 * (B + std::copysign(std::sqrt(disc), B));
        roots[n++] = r / A;
        if (r != 0.0)
        {
          roots[n++] = C / r;
        }
      }
    }
    for (int k = 0; k < n; ++k)
    {
      const double x = roots[k];
      if (x > 0.0 && x < 1.0)
      {
        offer(a0 + x * (a1 + x * (a2 + x * a3)), t0 + x * (t1 - t0));
      }
    }
  }

  /// The scalar normalised to [0, 1] over the data range (1 for a zero range).
  VG_ALWAYS_INLINE double Normalised(double v) const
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
  RGBA Average(const RaySegment& s, std::int64_t& samples) const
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
  RGBA Additive(const RaySegment& s, std::int64_t& samples) const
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
  RGBA Isosurface(const RaySegment& s, std::int64_t& samples, RayScratch& scratch) const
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
  double RefineCrossing(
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
        this->Volume.Sample(s.IndexRay.Origin + t * s.IndexRay.Direction, this->Settings.Linear) -
        v;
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
  /// log2(BlockGrid::BlockSize), for block indices of non-negative cell indices.
  static constexpr int BlockShift = 3;
  static_assert((1 << BlockShift) == BlockGrid::BlockSize, "BlockShift follows BlockSize");
  double NormalisedScale; ///< 1 / (max - min) of the scalar range, 0 for a zero range
  double PerStep;         ///< 1 / SampleDistance
};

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
