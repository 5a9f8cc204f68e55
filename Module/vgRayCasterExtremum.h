/**
 * @file vgRayCasterExtremum.h
 * @brief RayCaster, maximum and minimum intensity: the extreme of the samples (with
 * block skipping and neighbour seeds, optionally refined) and the exact extreme of the trilinear
 * reconstruction, cell by cell.
 *
 * Part of RayCaster (vgRayCasterCore.h); include vgRayCaster.h.
 */
#ifndef vgRayCasterExtremum_h
#define vgRayCasterExtremum_h

#include "vgRayCasterCore.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace vg
{

/**
 * Maximum (or minimum) intensity: the extreme reconstructed scalar along the ray, then
 * classified with the transfer function's own opacity, as VTK's mappers do. Blocks whose
 * range cannot beat the running extreme are skipped (lossless). No finite sample: transparent.
 */
template <typename Scalar_t>
inline RGBA RayCaster<Scalar_t>::Extremum(
  const RaySegment& s, std::int64_t& samples, bool maximum, RayScratch& scratch) const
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
template <typename Scalar_t>
inline void RayCaster<Scalar_t>::RefineExtremum(const RaySegment& s, bool maximum, bool found,
  double& best, double& bestT, std::int64_t& samples) const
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
template <typename Scalar_t>
inline RGBA RayCaster<Scalar_t>::ExtremeColor(
  bool found, double best, double bestT, RayScratch& scratch) const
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
 * - blocks, by a DDA over the block grid (BlockWalker::WalkWhile) while the block's range
 *   (GetMax, which covers a voxel beyond the block's points, so a sample rounded across a
 *   face is still covered) cannot; the walk resumes at the first sample at or past where the ray
 *   enters the first block that can;
 * - bricks inside a visited block, from one byte per sample (the brick's coded bound,
 *   decoded with the block's range, against the running prune);
 * - cells, from their eight corners, before interpolating (a trilinear value is a convex
 *   combination of its corners, and a non-finite corner makes the value non-finite).
 * prune is just below the bar, so a sample that only reaches the bar is still looked at: the
 * first sample that attains the extreme wins with or without seeds. Each cell loaded counts
 * as a sample.
 *
 * One function on purpose: the block, brick and sample loops share the running extreme, the
 * bar and the walk's position, which stay in registers only while they are locals of one loop.
 */
template <typename Scalar_t>
template <bool Maximum>
inline RGBA RayCaster<Scalar_t>::SampledExtremum(
  const RaySegment& s, std::int64_t& samples, RayScratch& scratch) const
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
    const double v = Trilinear(c, w);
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
  const BlockGrid::BrickIndexer bricks = blocks.GetBrickIndexer();
  const BlockSteps steps(d);
  const double far = s.Inside.Far;
  std::int64_t k = 0;
  place(0);
  for (;;)
  {
    // The block of the sample's cell (cell indices are at most LastCell, whose block is the
    // grid's last).
    std::int64_t b[3] = { cell[0] >> BlockGrid::BlockShift, cell[1] >> BlockGrid::BlockShift,
      cell[2] >> BlockGrid::BlockShift };
    const std::int64_t id = blocks.Id(b[0], b[1], b[2]);
    if (cannotContribute(id))
    {
      const double tExit =
        BlockWalker::WalkWhile(*this->Blocks, steps, o, b, far, cannotContribute);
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
      const std::int64_t q = bricks.Of(cell[0], cell[1], cell[2]);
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
          extreme = maximum ? (c[i] > extreme ? c[i] : extreme) : (c[i] < extreme ? c[i] : extreme);
        }
        if (maximum ? extreme > prune : extreme < prune)
        {
          const double v = Trilinear(c, w);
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
      inBlock = (cell[0] >> BlockGrid::BlockShift) == b[0] &&
        (cell[1] >> BlockGrid::BlockShift) == b[1] && (cell[2] >> BlockGrid::BlockShift) == b[2];
    }
  }
  samples += loaded;
  this->RefineExtremum(s, Maximum, found, best, bestT, samples);
  return this->ExtremeColor(found, best, bestT, scratch);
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
 *
 * One function on purpose, as SampledExtremum: the cell walk's position, steps, pruning bar and
 * brick threshold are the hot loop's locals.
 */
template <typename Scalar_t>
template <bool Maximum>
inline RGBA RayCaster<Scalar_t>::ExactExtremum(
  const RaySegment& s, std::int64_t& samples, RayScratch& scratch) const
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
    const double seedPoint[3] = { o.x + t * d.x, o.y + t * d.y, o.z + t * d.z };
    const std::int64_t seedBase = this->Volume.CellBase(seedPoint, w);
    double c[8];
    this->Volume.CornersFrom(seedBase, c);
    if (FiniteCorners(c))
    {
      const double v = Trilinear(c, w);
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
  const BlockGrid::BrickIndexer bricks =
    blocks ? blocks->GetBrickIndexer() : BlockGrid::BrickIndexer{};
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
      bc[a] = blocks ? std::min(cell[a] >> BlockGrid::BlockShift, blockDims[a] - 1) : 0;
    }
    if (skippable(bc))
    {
      // The blocks that cannot contribute, passed over by the shared block walk: the face
      // where it stops only says where the walk re-enters the cells, whose chords then follow
      // from the cell indices again.
      const double tExit =
        BlockWalker::WalkWhile(*this->Blocks, blockSteps, o, bc, far, cannotContribute);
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
        const std::int64_t q = bricks.Of(cx, cy, cz);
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
          extreme = maximum ? (c[q] > extreme ? c[q] : extreme) : (c[q] < extreme ? c[q] : extreme);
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
      // Next cell: across the nearest face, NextFace's rule (ties: the lowest axis first)
      // written out, which measured faster here than the struct (docs/ray-caster.md).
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
 * would do (one further away only prunes less). The bar is a computed trilinear value, which
 * rounding can put above the largest of its cell's corners (below the smallest): each of the
 * 7 lerps a + t (b - a) rounds by a few ulps of |b - a| <= 2M (M the data's largest
 * magnitude), so the value lies within about 18·2^-53·M of the corners' range (2^-47·M is
 * margin enough, ExtremeRounding). Without that, a bar just above a plateau's value passed
 * over every cell of the plateau, the cell the bar came from included, and the ray found no
 * extreme at all. To that, v's own 2^-50 and 2^-1000 (at least 4 ulps of a normal v; the
 * libm nextafter, per ray, cost more). Infinite v stays, and a v within the margin of the
 * largest double may become infinite, which only prunes nothing.
 */
template <typename Scalar_t>
template <bool Maximum>
VG_ALWAYS_INLINE double RayCaster<Scalar_t>::JustBeyond(double v) const
{
  const double margin = std::abs(v) * 0x1p-50 + this->ExtremeRounding + 0x1p-1000;
  return Maximum ? v - margin : v + margin;
}

/// Whether all eight corners are finite (always, for integer voxels).
template <typename Scalar_t>
VG_ALWAYS_INLINE bool RayCaster<Scalar_t>::FiniteCorners(const double c[8])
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
 * the very operations of Trilinear (vgTrilinear.h) at s = 0, so it equals the sample there
 * bit for bit. The Bernstein coefficients b0..b3 of f bound it over the chord (convex hull):
 * when b1 and b2 cannot beat the better end, the ends are the candidates; otherwise so are
 * the zeros of f' = a1 + 2 a2 s + 3 a3 s² inside (0, 1), from the cancellation-free quadratic
 * formula, evaluated by Horner's rule (a rounded root moves the point; the value's error is
 * second order there). Whole, and always inlined: it runs once per cell examined.
 */
template <typename Scalar_t>
template <class Offer>
VG_ALWAYS_INLINE void RayCaster<Scalar_t>::CellExtreme(const double c[8],
  const std::int64_t cell[3], const Vec3& o, const Vec3& d, double t0, double t1, bool maximum,
  Offer& offer) const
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

} // namespace vg

#endif
