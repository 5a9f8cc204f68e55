/**
 * @file vgRayCasterComposite.h
 * @brief RayCaster, compositing: front to back (the general loop, the direct loop of
 * the common case, space leaping through empty blocks and bricks) and back to front.
 *
 * Part of RayCaster (vgRayCasterCore.h); include vgRayCaster.h.
 */
#ifndef vgRayCasterComposite_h
#define vgRayCasterComposite_h

#include "vgRayCasterCore.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace vg
{

template <typename Scalar_t>
inline RGBA RayCaster<Scalar_t>::FrontToBack(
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
      this->CompositeDirectAny<false>(s, 0, last, pixel, threshold, samples, scratch) == Terminated)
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
template <typename Scalar_t>
VG_ALWAYS_INLINE bool RayCaster<Scalar_t>::CompositeSample(const RaySegment& s, std::int64_t k,
  AccumulatedRGBA& pixel, double threshold, std::int64_t& samples, RayScratch& scratch) const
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
 * stopped (k1 when it did not). One function on purpose: its gain is that the pixel, the ray
 * and the sampler stay in locals, which a call per batch stage would give up.
 */
template <typename Scalar_t>
template <bool StopAtEmpty>
inline std::int64_t RayCaster<Scalar_t>::CompositeDirectAny(const RaySegment& s, std::int64_t k0,
  std::int64_t k1, AccumulatedRGBA& pixel, double threshold, std::int64_t& samples,
  RayScratch& scratch) const
{
  return this->NeedsGradient
    ? this->CompositeDirect<StopAtEmpty, true>(s, k0, k1, pixel, threshold, samples, scratch)
    : this->CompositeDirect<StopAtEmpty, false>(s, k0, k1, pixel, threshold, samples, scratch);
}

template <typename Scalar_t>
template <bool StopAtEmpty, bool Gradient>
inline std::int64_t RayCaster<Scalar_t>::CompositeDirect(const RaySegment& s, std::int64_t k0,
  std::int64_t k1, AccumulatedRGBA& pixel, double threshold, std::int64_t& samples,
  RayScratch& scratch) const
{
  const double ox = s.IndexRay.Origin.x, oy = s.IndexRay.Origin.y, oz = s.IndexRay.Origin.z;
  const double dx = s.IndexRay.Direction.x, dy = s.IndexRay.Direction.y,
               dz = s.IndexRay.Direction.z;
  const double near = s.Lattice.Near, step = s.Lattice.Step, offset = s.Lattice.Offset;
  const VolumeSampler<Scalar_t> volume = this->Volume;
  const BlockGrid* blocks = this->Blocks;
  const unsigned char* brickFlags = StopAtEmpty ? blocks->GetBrickFlags() : nullptr;
  const BlockGrid::BrickIndexer bricks =
    StopAtEmpty ? blocks->GetBrickIndexer() : BlockGrid::BrickIndexer{};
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
        const unsigned char flags = brickFlags[bricks.Of(cell[0], cell[1], cell[2])];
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
template <typename Scalar_t>
inline std::int64_t RayCaster<Scalar_t>::CompositeUntilEmpty(const RaySegment& s, std::int64_t k0,
  std::int64_t k1, AccumulatedRGBA& pixel, double threshold, std::int64_t& samples,
  RayScratch& scratch) const
{
  const unsigned char* brickFlags = this->Blocks->GetBrickFlags();
  const BlockGrid::BrickIndexer bricks = this->Blocks->GetBrickIndexer();
  for (std::int64_t k = k0; k < k1; ++k)
  {
    // The brick of the sample's trilinear cell, which also holds its nearest voxel.
    const Vec3 p = s.IndexRay.Origin + this->SampleT(s, k) * s.IndexRay.Direction;
    std::int64_t cell[3];
    this->Volume.CellIndex(p, cell);
    const unsigned char flags = brickFlags[bricks.Of(cell[0], cell[1], cell[2])];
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
template <typename Scalar_t>
VG_ALWAYS_INLINE void RayCaster<Scalar_t>::BlockOf(
  double x, double y, double z, std::int64_t b[3]) const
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
template <typename Scalar_t>
VG_ALWAYS_INLINE bool RayCaster<Scalar_t>::InEmptyBlock(const Vec3& p) const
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
template <typename Scalar_t>
inline bool RayCaster<Scalar_t>::CompositeLeaping(const RaySegment& s, std::int64_t k0,
  std::int64_t k1, AccumulatedRGBA& pixel, double threshold, std::int64_t& samples,
  RayScratch& scratch) const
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
      // an empty block, as with the jumps). BlockWalker::WalkWhile, as the extreme searches:
      // a walker object's construction per ray and Restart per run (six divisions) cost more
      // than the walk saves here (docs/ray-caster.md).
      tExit = BlockWalker::WalkWhile(*this->Blocks, steps, o, b, far, nearAndEmpty);
    }
    // First full step whose sample lies at or beyond tExit, and at least the next one.
    const std::int64_t kEnd = s.Lattice.FirstAtOrBeyond(tExit, perStep, k1);
    k = kEnd > k ? kEnd : k + 1;
  }
  return false;
}

template <typename Scalar_t>
inline RGBA RayCaster<Scalar_t>::BackToFront(
  const RaySegment& s, std::int64_t& samples, RayScratch& scratch) const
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

} // namespace vg

#endif
