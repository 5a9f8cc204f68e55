/**
 * @file vgBlockGrid.h
 * @brief Min/max blocks over a scalar volume for lossless empty-space skipping.
 *
 * The volume's index box is cut into cubes of BlockSize voxel steps. Block b along an axis owns
 * the points [b·B, (b+1)·B]; its [min, max] is taken over the voxels [b·B - 1, (b+1)·B + 1]
 * (clamped), i.e. it overlaps its neighbours by one voxel beyond the trilinear support. Any
 * sample whose position lies within a voxel of the block's points — nearest or trilinear, with
 * the rounding of ray positions — therefore reconstructs a value inside [min, max]. A block
 * whose whole range classifies to zero opacity contributes exactly nothing to a composite,
 * additive or iso ray, and a block whose max cannot beat a ray's running maximum adds nothing
 * to a MIP: skipping them changes no pixel.
 *
 * The ranges are rebuilt when the data changes (Build); the empty flags when the transfer
 * function changes (Classify).
 *
 * Classify also computes, for every block, its chessboard (L∞) distance in blocks to the
 * nearest non-empty block (0 for a non-empty block, saturated at 255). Every block within
 * distance d - 1 of a block at distance d is empty, so a ray in such a block may jump to where
 * it leaves that cube of (2d - 1)³ blocks instead of walking them one by one: empty space costs
 * a few jumps per ray instead of one step per block (BlockWalker::CubeExit). The jump skips
 * exactly the samples the block-by-block walk would have skipped.
 *
 * Inside the blocks, bricks of 2³ trilinear cells keep a coarse range of their own (2 bytes)
 * and a flag byte (transparent; in an empty block; in a far one), which the loops read per sample
 * from the sample's cell: a transparent sample in a non-empty block then costs no voxel loads
 * (see GetBrickFlags).
 */
#ifndef vgBlockGrid_h
#define vgBlockGrid_h

#include "vgTransferTable.h"
#include "vgTypes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace vg
{

class BlockGrid
{
public:
  static constexpr int BlockSize = 8;
  /// log2(BlockSize): a non-negative cell or voxel index shifted right by it is its block's.
  static constexpr int BlockShift = 3;
  static_assert((1 << BlockShift) == BlockSize, "BlockShift follows BlockSize");

  void Resize(const std::int64_t dims[3])
  {
    std::int64_t count = 1;
    for (int a = 0; a < 3; ++a)
    {
      this->VoxelDims[a] = dims[a];
      // Points 0 … dims-1 need ceil((dims-1)/B) blocks, at least one.
      this->Dims[a] = std::max<std::int64_t>(1, (dims[a] - 1 + BlockSize - 1) / BlockSize);
      count *= this->Dims[a];
    }
    this->Min.assign(count, std::numeric_limits<double>::infinity());
    this->Max.assign(count, -std::numeric_limits<double>::infinity());
    this->CellMin.assign(count, std::numeric_limits<double>::infinity());
    this->CellMax.assign(count, -std::numeric_limits<double>::infinity());
    this->Empty.assign(count, 0);
    this->Distance.assign(count, 0);
    std::int64_t bricks = 1;
    for (int a = 0; a < 3; ++a)
    {
      // Cells 0 … dims-2 (a single cell on a one-voxel axis), BrickCells per brick.
      const std::int64_t cells = std::max<std::int64_t>(1, dims[a] - 1);
      this->BrickDims[a] = (cells + BrickCells - 1) / BrickCells;
      bricks *= this->BrickDims[a];
    }
    this->BrickLo.assign(bricks, 255);
    this->BrickHi.assign(bricks, 0);
    this->BrickFlags.assign(bricks, BrickTransparent | BrickInEmptyBlock);
  }

  /// Computes the ranges of the blocks in slab z ∈ [bz0, bz1), and of the bricks inside them
  /// (callers parallelise over slabs). Non-finite voxels are left out: they reconstruct to
  /// non-finite samples, which are empty.
  template <typename T>
  void Build(const T* data, std::int64_t bz0, std::int64_t bz1)
  {
    for (std::int64_t bz = bz0; bz < bz1; ++bz)
    {
      for (std::int64_t by = 0; by < this->Dims[1]; ++by)
      {
        for (std::int64_t bx = 0; bx < this->Dims[0]; ++bx)
        {
          std::int64_t lo[3], hi[3];
          const std::int64_t b[3] = { bx, by, bz };
          for (int a = 0; a < 3; ++a)
          {
            lo[a] = std::max<std::int64_t>(0, b[a] * BlockSize - 1);
            hi[a] = std::min<std::int64_t>(this->VoxelDims[a] - 1, (b[a] + 1) * BlockSize + 1);
          }
          double mn, mx;
          this->FiniteRange(data, lo, hi, mn, mx);
          const std::int64_t id = this->Id(bx, by, bz);
          this->Min[id] = mn;
          this->Max[id] = mx;
        }
      }
    }
    this->BuildBricks(data, bz0, bz1);
  }

  /// Marks as empty the blocks whose value range maps only to table entries of zero opacity
  /// (every entry a lookup in [min, max] can touch, including the interpolation neighbours).
  void Classify(const TransferTable& table)
  {
    for (std::size_t id = 0; id < this->Min.size(); ++id)
    {
      double c0, c1;
      if (!(this->Min[id] <= this->Max[id]) || !table.Coordinate(this->Min[id], c0) ||
        !table.Coordinate(this->Max[id], c1))
      {
        this->Empty[id] = 1; // no finite voxel at all
        continue;
      }
      this->Empty[id] = table.MaxUnitOpacity(c0, c1) > 0.0 ? 0 : 1;
    }
    this->ComputeEmptyDistance();
    this->ClassifyBricks(table);
    this->ComputeSurface();
  }

  /**
   * The non-empty blocks with an empty or missing block among their 26 neighbours (after
   * Classify). The first non-empty block a line meets, coming from outside the grid, is one of
   * them: the block it crossed just before is a 26-neighbour, and empty or outside. So a bound
   * on where a ray can meet these blocks bounds where it can meet any non-empty block
   * (TileEntryDistances).
   */
  const std::vector<std::int64_t>& GetSurfaceBlocks() const
  {
    return this->Surface;
  }

  /// Chessboard distance (in blocks) from block id to the nearest non-empty block, 0 for a
  /// non-empty block; 255 means "255 or more" (also when no block is non-empty).
  int GetEmptyDistance(std::int64_t id) const
  {
    return this->Distance[id];
  }

  const std::int64_t* GetDims() const
  {
    return this->Dims;
  }
  /// The volume's dimensions in voxels (what Resize was given).
  const std::int64_t* GetVoxelDims() const
  {
    return this->VoxelDims;
  }
  std::int64_t Id(std::int64_t bx, std::int64_t by, std::int64_t bz) const
  {
    return bx + this->Dims[0] * (by + this->Dims[1] * bz);
  }
  bool IsEmpty(std::int64_t id) const
  {
    return this->Empty[id] != 0;
  }

  /**
   * Bricks: cubes of BrickCells³ trilinear cells inside the blocks, for a finer test than the
   * blocks' without their walk. Brick q owns the cells [q·C, (q+1)·C) along each axis, so a
   * cell's brick is its first voxel index shifted right by BrickShift; the cells' corners are
   * the voxels [q·C, (q+1)·C] (clamped), over which its range is taken. Its flags (after
   * Classify): BrickTransparent when that range maps only to table entries of zero opacity (a
   * sample reconstructed from one of its cells — trilinear, nearest or pre-classified, all
   * within the cell's corner range — contributes exactly nothing), and BrickInEmptyBlock when
   * the block holding its cells is empty (so is the brick), BrickInFarEmptyBlock when that
   * block is also at empty distance 2 or more. The ray caster reads one flag byte per sample
   * from the cell it already computes: a transparent sample in a non-empty block then costs no
   * voxel loads, interpolation or classification, and neither does one in a lone empty block
   * (distance 1), which the compositing loop crosses sample by sample; it leaves the loop to
   * leap only at a far empty block, whose cube of empty blocks a leap can jump (at a few
   * samples per block, a leap and a restart cost more than the samples of one block).
   *
   * The range is kept in 2 bytes, quantized within the range of the block holding the brick
   * (which covers the brick's voxels): the low end rounded down and the high end up, each one
   * more step out, so the decoded range (BrickRange) always contains the true one; at most 2
   * quantization steps (2/255 of the block's span) wider on each side, which only makes the
   * flag more conservative. 3 bytes per 8 voxels in all.
   */
  static constexpr int BrickCells = 2;
  static constexpr int BrickShift = 1;
  static_assert((1 << BrickShift) == BrickCells, "BrickShift follows BrickCells");
  static_assert(BlockSize % BrickCells == 0, "bricks tile the blocks");
  static constexpr unsigned char BrickTransparent = 1;
  static constexpr unsigned char BrickInEmptyBlock = 2;
  static constexpr unsigned char BrickInFarEmptyBlock = 4;

  const std::int64_t* GetBrickDims() const
  {
    return this->BrickDims;
  }
  /// The brick of a trilinear cell, as a value the hot loops keep in registers: Of(cx, cy, cz)
  /// is the BrickId of the brick that owns the cell (non-negative cell indices).
  struct BrickIndexer
  {
    std::int64_t X = 0, XY = 0;
    VG_ALWAYS_INLINE std::int64_t Of(std::int64_t cx, std::int64_t cy, std::int64_t cz) const
    {
      return (cx >> BrickShift) + this->X * (cy >> BrickShift) + this->XY * (cz >> BrickShift);
    }
  };
  BrickIndexer GetBrickIndexer() const
  {
    return BrickIndexer{ this->BrickDims[0], this->BrickDims[0] * this->BrickDims[1] };
  }
  std::int64_t BrickId(std::int64_t qx, std::int64_t qy, std::int64_t qz) const
  {
    return qx + this->BrickDims[0] * (qy + this->BrickDims[1] * qz);
  }
  /// The flags of every brick, indexed by BrickId.
  const unsigned char* GetBrickFlags() const
  {
    return this->BrickFlags.data();
  }
  /**
   * The decoded range of brick (qx, qy, qz); false when it has no finite voxel. Codes 0 and 255
   * are the block's own ends, exactly (decoding the top code could round below the block's max
   * when |min| dwarfs the span); any other code lies a whole step outside the true bound, far
   * more than the rounding of the decode, and rounding is monotone.
   */
  bool BrickRange(std::int64_t qx, std::int64_t qy, std::int64_t qz, double& lo, double& hi) const
  {
    const std::int64_t id = this->BrickId(qx, qy, qz);
    const unsigned char codeLo = this->BrickLo[id], codeHi = this->BrickHi[id];
    if (codeLo > codeHi)
    {
      return false;
    }
    const std::int64_t parent = this->BrickParent(qx, qy, qz);
    const double bmin = this->Min[parent], bmax = this->Max[parent];
    const double step = this->CodeStep(parent);
    const double decodedLo = bmin + codeLo * step, decodedHi = bmin + codeHi * step;
    lo = codeLo == 0 || decodedLo < bmin ? bmin : decodedLo;
    hi = codeHi == 255 || decodedHi > bmax ? bmax : decodedHi;
    return true;
  }
  /**
   * For the bricks of block id: the largest code whose decoded upper bound (BrickRange's hi) is
   * at most v, -1 when there is none. A brick of the block whose high code is at most that has
   * no finite voxel above v. (Decoding is monotone in the code, so one threshold per block
   * replaces a decode per brick.)
   */
  int HighCodeAtMost(std::int64_t id, double v) const
  {
    const double bmin = this->Min[id], bmax = this->Max[id];
    if (bmax <= v)
    {
      return 255;
    }
    const double step = this->CodeStep(id);
    if (step == 0.0)
    {
      return -1; // the codes carry the block's range only, and its max is above v
    }
    // Below 255 a code decodes to bmin + code·step (clamped to bmax, which is above v).
    const double x = (v - bmin) / step;
    int c = x < 0.0 ? -1 : (x >= 254.0 ? 254 : static_cast<int>(x));
    while (c >= 0 && bmin + c * step > v)
    {
      --c; // the quotient rounded up
    }
    while (c < 254 && bmin + (c + 1) * step <= v)
    {
      ++c; // the quotient rounded down
    }
    return c;
  }
  /// As HighCodeAtMost for the low codes: the smallest code whose decoded lower bound is at
  /// least v, 256 when there is none.
  int LowCodeAtLeast(std::int64_t id, double v) const
  {
    const double bmin = this->Min[id];
    if (bmin >= v)
    {
      return 0;
    }
    const double step = this->CodeStep(id);
    if (step == 0.0)
    {
      return 256;
    }
    // Above 0 a code decodes to bmin + code·step (clamped to bmin, which is below v).
    const double x = (v - bmin) / step;
    int c = x > 255.0 ? 256 : static_cast<int>(std::ceil(x));
    c = c < 1 ? 1 : c;
    while (c <= 255 && bmin + c * step < v)
    {
      ++c;
    }
    while (c > 1 && bmin + (c - 1) * step >= v)
    {
      --c;
    }
    return c;
  }
  const unsigned char* GetBrickLowCodes() const
  {
    return this->BrickLo.data();
  }
  const unsigned char* GetBrickHighCodes() const
  {
    return this->BrickHi.data();
  }
  double GetMin(std::int64_t id) const
  {
    return this->Min[id];
  }
  double GetMax(std::int64_t id) const
  {
    return this->Max[id];
  }
  /**
   * The range of the finite voxels of block id's own trilinear cells (the corners of cells
   * [8b, 8b + 8) per axis, without the extra voxel GetMin/GetMax cover on each side for
   * gradients): tighter, for the modes that read no gradient (the exact extreme). Infinity and
   * -infinity (min > max) when none is finite.
   */
  double GetCellMin(std::int64_t id) const
  {
    return this->CellMin[id];
  }
  double GetCellMax(std::int64_t id) const
  {
    return this->CellMax[id];
  }
  std::size_t GetNumberOfBlocks() const
  {
    return this->Min.size();
  }
  std::size_t GetNumberOfEmptyBlocks() const
  {
    return static_cast<std::size_t>(std::count(this->Empty.begin(), this->Empty.end(), 1));
  }

private:
  /// The range of the finite voxels in the box [lo, hi] (inclusive; mn > mx when none is).
  template <typename T>
  void FiniteRange(
    const T* data, const std::int64_t lo[3], const std::int64_t hi[3], double& mn, double& mx) const
  {
    const std::int64_t nx = this->VoxelDims[0], ny = this->VoxelDims[1];
    mn = std::numeric_limits<double>::infinity();
    mx = -std::numeric_limits<double>::infinity();
    for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
    {
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
      {
        const T* row = data + (k * ny + j) * nx;
        for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
        {
          const double v = static_cast<double>(row[i]);
          if (std::isfinite(v))
          {
            mn = v < mn ? v : mn;
            mx = v > mx ? v : mx;
          }
        }
      }
    }
  }

  /// The step of the brick codes of block `id`: its span / 255, or 0 when the codes carry
  /// nothing finer than the block's own range (a constant block, or a span that overflows).
  double CodeStep(std::int64_t id) const
  {
    const double span = this->Max[id] - this->Min[id];
    return span > 0 && span <= std::numeric_limits<double>::max() ? span / 255.0 : 0.0;
  }

  /// The block that holds brick q's cells (and covers its voxels).
  std::int64_t BrickParent(std::int64_t qx, std::int64_t qy, std::int64_t qz) const
  {
    constexpr std::int64_t perBlock = BlockSize / BrickCells;
    return this->Id(qx / perBlock, qy / perBlock, qz / perBlock);
  }

  /// The quantized ranges of the bricks inside block slab z ∈ [bz0, bz1) (the blocks' ranges
  /// are already built).
  template <typename T>
  void BuildBricks(const T* data, std::int64_t bz0, std::int64_t bz1)
  {
    constexpr std::int64_t perBlock = BlockSize / BrickCells;
    const std::int64_t z0 = bz0 * perBlock, z1 = std::min(bz1 * perBlock, this->BrickDims[2]);
    for (std::int64_t qz = z0; qz < z1; ++qz)
    {
      for (std::int64_t qy = 0; qy < this->BrickDims[1]; ++qy)
      {
        for (std::int64_t qx = 0; qx < this->BrickDims[0]; ++qx)
        {
          const std::int64_t q[3] = { qx, qy, qz };
          std::int64_t lo[3], hi[3];
          for (int a = 0; a < 3; ++a)
          {
            lo[a] = std::min<std::int64_t>(q[a] * BrickCells, this->VoxelDims[a] - 1);
            hi[a] = std::min<std::int64_t>((q[a] + 1) * BrickCells, this->VoxelDims[a] - 1);
          }
          double mn, mx;
          this->FiniteRange(data, lo, hi, mn, mx);
          const std::int64_t id = this->BrickId(qx, qy, qz);
          const std::int64_t parent = this->BrickParent(qx, qy, qz);
          // The parent lies in this slab of blocks, which no other thread builds.
          this->CellMin[parent] = std::min(this->CellMin[parent], mn);
          this->CellMax[parent] = std::max(this->CellMax[parent], mx);
          const double bmin = this->Min[parent], span = this->Max[parent] - bmin;
          if (!(mn <= mx))
          {
            this->BrickLo[id] = 255; // no finite voxel: lo > hi
            this->BrickHi[id] = 0;
          }
          else if (this->CodeStep(parent) == 0.0)
          {
            // A constant block (the brick's range is the block's) or a span that overflows:
            // no finer information, the block's range.
            this->BrickLo[id] = 0;
            this->BrickHi[id] = 255;
          }
          else
          {
            // (mn - bmin) / span is within [0, 1] up to rounding; the extra step out absorbs
            // that rounding and the decoding's, so the decoded range contains [mn, mx].
            const double a = std::floor((mn - bmin) / span * 255.0) - 1.0;
            const double b = std::ceil((mx - bmin) / span * 255.0) + 1.0;
            this->BrickLo[id] = static_cast<unsigned char>(std::max(0.0, std::min(255.0, a)));
            this->BrickHi[id] = static_cast<unsigned char>(std::max(0.0, std::min(255.0, b)));
          }
        }
      }
    }
  }

  /// The bricks' flags (after the blocks' empty flags and distances): transparent from their
  /// decoded ranges, with the test Classify applies to blocks.
  void ClassifyBricks(const TransferTable& table)
  {
    const std::vector<std::uint32_t> counts = table.OpaqueCounts();
    for (std::int64_t qz = 0; qz < this->BrickDims[2]; ++qz)
    {
      for (std::int64_t qy = 0; qy < this->BrickDims[1]; ++qy)
      {
        for (std::int64_t qx = 0; qx < this->BrickDims[0]; ++qx)
        {
          const std::int64_t id = this->BrickId(qx, qy, qz);
          const std::int64_t parent = this->BrickParent(qx, qy, qz);
          if (this->Empty[parent])
          {
            this->BrickFlags[id] = BrickTransparent | BrickInEmptyBlock |
              (this->Distance[parent] >= 2 ? BrickInFarEmptyBlock : 0);
            continue;
          }
          double lo, hi, c0, c1;
          const bool transparent = !this->BrickRange(qx, qy, qz, lo, hi) ||
            !table.Coordinate(lo, c0) || !table.Coordinate(hi, c1) ||
            !table.AnyOpacity(counts, c0, c1);
          this->BrickFlags[id] = transparent ? BrickTransparent : 0;
        }
      }
    }
  }

  /**
   * Two-pass chamfer transform with unit weights on all 26 neighbours, which is exact for the
   * chessboard metric: the forward pass (z, y, x ascending) propagates from the 13 neighbours
   * already visited, the backward pass from the other 13. O(27 · blocks), saturating at 255.
   */
  void ComputeEmptyDistance()
  {
    const std::int64_t nx = this->Dims[0], ny = this->Dims[1], nz = this->Dims[2];
    for (std::size_t id = 0; id < this->Empty.size(); ++id)
    {
      this->Distance[id] = this->Empty[id] ? 255 : 0;
    }
    auto pass = [&](int sign)
    {
      const std::int64_t z0 = sign > 0 ? 0 : nz - 1, y0 = sign > 0 ? 0 : ny - 1,
                         x0 = sign > 0 ? 0 : nx - 1;
      for (std::int64_t z = z0; z >= 0 && z < nz; z += sign)
      {
        for (std::int64_t y = y0; y >= 0 && y < ny; y += sign)
        {
          for (std::int64_t x = x0; x >= 0 && x < nx; x += sign)
          {
            unsigned char& d = this->Distance[this->Id(x, y, z)];
            if (d == 0)
            {
              continue;
            }
            // The neighbours before (x, y, z) in this pass's order: (dz, dy, dx) with the first
            // non-zero offset against the direction of travel.
            for (int dz = -1; dz <= 0; ++dz)
            {
              for (int dy = -1; dy <= 1; ++dy)
              {
                for (int dx = -1; dx <= 1; ++dx)
                {
                  if (dz == 0 && (dy > 0 || (dy == 0 && dx >= 0)))
                  {
                    continue;
                  }
                  const std::int64_t qx = x + sign * dx, qy = y + sign * dy, qz = z + sign * dz;
                  if (qx < 0 || qy < 0 || qz < 0 || qx >= nx || qy >= ny || qz >= nz)
                  {
                    continue;
                  }
                  const int candidate = this->Distance[this->Id(qx, qy, qz)] + 1;
                  d = static_cast<unsigned char>(candidate < d ? candidate : d);
                }
              }
            }
          }
        }
      }
    };
    pass(1);
    pass(-1);
  }

  void ComputeSurface()
  {
    this->Surface.clear();
    const std::int64_t nx = this->Dims[0], ny = this->Dims[1], nz = this->Dims[2];
    for (std::int64_t z = 0; z < nz; ++z)
    {
      for (std::int64_t y = 0; y < ny; ++y)
      {
        for (std::int64_t x = 0; x < nx; ++x)
        {
          const std::int64_t id = this->Id(x, y, z);
          if (this->Empty[id])
          {
            continue;
          }
          bool surface = x == 0 || y == 0 || z == 0 || x == nx - 1 || y == ny - 1 || z == nz - 1;
          for (int dz = -1; dz <= 1 && !surface; ++dz)
          {
            for (int dy = -1; dy <= 1 && !surface; ++dy)
            {
              for (int dx = -1; dx <= 1 && !surface; ++dx)
              {
                surface = this->Empty[this->Id(x + dx, y + dy, z + dz)] != 0;
              }
            }
          }
          if (surface)
          {
            this->Surface.push_back(id);
          }
        }
      }
    }
  }

  std::int64_t VoxelDims[3] = { 0, 0, 0 };
  std::int64_t Dims[3] = { 0, 0, 0 };
  std::vector<double> Min, Max;
  std::vector<double> CellMin, CellMax; ///< the range over the block's own cells (GetCellMax)
  std::vector<unsigned char> Empty;
  std::vector<unsigned char> Distance;
  std::vector<std::int64_t> Surface;
  std::int64_t BrickDims[3] = { 0, 0, 0 };
  std::vector<unsigned char> BrickLo, BrickHi, BrickFlags;
};

/**
 * The face a 3D DDA crosses next, from the t of the face ahead on each axis: the nearest, the
 * lowest axis first on ties. Branch-free (the three flags are selects), and the one rule of
 * every walk: the block walks below use it, the exact extremum's cell walk writes it out.
 */
struct NextFace
{
  bool X, Y, Z;
  VG_ALWAYS_INLINE NextFace(double tx, double ty, double tz)
    : X(tx <= ty && tx <= tz)
    , Y(!X && ty <= tz)
    , Z(!X && !Y)
  {
  }
  /// The face's t (the nearest of the three).
  VG_ALWAYS_INLINE double T(double tx, double ty, double tz) const
  {
    return this->X ? tx : (this->Y ? ty : tz);
  }
  VG_ALWAYS_INLINE int Axis() const
  {
    return this->X ? 0 : (this->Y ? 1 : 2);
  }
};

/// Per ray, what a walk over the blocks steps with, from the ray's index-space direction d.
struct BlockSteps
{
  explicit BlockSteps(const Vec3& d)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Inverse[a] = d[a] != 0 ? 1.0 / d[a] : 0.0;
      this->Ahead[a] = d[a] > 0 ? 1.0 : 0.0;
      // B·(1/|d|) equals B/|d| bit for bit (B a power of two, 1/|d| normal).
      this->Delta[a] = BlockGrid::BlockSize * std::abs(this->Inverse[a]);
      this->Step[a] = d[a] > 0 ? 1 : -1;
    }
  }
  double Inverse[3]; ///< 1 / d, 0 on an axis the ray does not cross
  double Ahead[3];   ///< 1 when the ray leaves a block through its upper face (d > 0), else 0
  double Delta[3];   ///< B / |d|: t from one face to the next on the axis (0 where d = 0)
  std::int64_t Step[3];
};

/**
 * The blocks a ray segment crosses, front to back (3D DDA, Amanatides & Woo; NextFace), in the
 * two forms the ray caster's walks need, over the same BlockSteps:
 *
 * - a walker object (Current, Advance, CubeExit, Restart) for the walk over sample ranges,
 *   which visits every block and jumps through empty cubes (RayCaster::WalkRanges). Its
 *   faces are placed from the point at the t it starts or restarts from, so a jump resumes
 *   exactly where the cube ends;
 * - WalkWhile, a loop over the blocks from a given block while a predicate holds for each
 *   block entered (the extremum walks and the composite leaping). Its faces follow from the
 *   block index and are accumulated, in scalars, so one step costs no indexed loads.
 *
 * The ray is Origin + t Direction in index space with t in [tNear, tFar]; zero direction
 * components never step.
 */
class BlockWalker
{
public:
  BlockWalker(const BlockGrid& grid, const Ray& ray, double tNear, double tFar)
    : Grid(grid)
    , Steps(ray.Direction)
    , Origin(ray.Origin)
    , Direction(ray.Direction)
    , TFar(tFar)
  {
    this->Restart(tNear);
  }

  /// Continues the walk from the block that holds the ray's point at t (after a jump).
  void Restart(double t)
  {
    const Vec3 p = this->Origin + t * this->Direction;
    const double b = BlockGrid::BlockSize;
    for (int a = 0; a < 3; ++a)
    {
      const std::int64_t last = this->Grid.GetDims()[a] - 1;
      this->Cell[a] = ClampBlock(p[a] / b, last);
      const double d = this->Direction[a];
      this->TNext[a] = d != 0 ? t + ((this->Cell[a] + this->Steps.Ahead[a]) * b - p[a]) / d
                              : std::numeric_limits<double>::infinity();
    }
    this->Done = false;
  }

  /**
   * Where the ray leaves the cube of blocks within chessboard distance r of the current block
   * (r = 0: the current block's own exit), clipped to tFar. The cube's faces lie r blocks
   * beyond the current block's exit faces, so each axis's crossing is TNext + r·Delta.
   */
  double CubeExit(std::int64_t r) const
  {
    double t = this->TFar;
    for (int a = 0; a < 3; ++a)
    {
      if (this->Steps.Inverse[a] != 0)
      {
        const double ta = this->TNext[a] + static_cast<double>(r) * this->Steps.Delta[a];
        t = ta < t ? ta : t;
      }
    }
    return t;
  }

  /// The current block and where the ray leaves it (clipped to tFar); false once past tFar.
  bool Current(std::int64_t& id, double& tExit) const
  {
    if (this->Done)
    {
      return false;
    }
    id = this->Grid.Id(this->Cell[0], this->Cell[1], this->Cell[2]);
    tExit =
      std::min(this->TFar, std::min(this->TNext[0], std::min(this->TNext[1], this->TNext[2])));
    return true;
  }

  void Advance()
  {
    const int axis = NextFace(this->TNext[0], this->TNext[1], this->TNext[2]).Axis();
    if (this->TNext[axis] >= this->TFar)
    {
      this->Done = true;
      return;
    }
    this->Cell[axis] += this->Steps.Step[axis];
    this->TNext[axis] += this->Steps.Delta[axis];
    const std::int64_t last = this->Grid.GetDims()[axis] - 1;
    if (this->Cell[axis] < 0 || this->Cell[axis] > last)
    {
      this->Done = true; // left the grid (only through rounding at the exit face)
    }
  }

  /**
   * From block b, which holds the point of the ray o + t d with steps w, front to back, one
   * block per step, while passOver(id) holds for the block entered. Returns the t where the ray
   * enters the first block for which it does not (b is then that block); a t at or beyond `far`
   * when the ray gets there first, or the t where it leaves the grid (b then outside it). The
   * faces are accumulated (t += B / |d|), so the t returned is within rounding of the face: it
   * only says where the caller resumes, whose samples' positions still follow from their index.
   */
  template <class PassOver>
  VG_ALWAYS_INLINE static double WalkWhile(const BlockGrid& grid, const BlockSteps& w,
    const Vec3& o, std::int64_t b[3], double far, PassOver& passOver)
  {
    constexpr double size = BlockGrid::BlockSize;
    const std::int64_t* dims = grid.GetDims();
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
      const NextFace next(tx, ty, tz);
      tExit = next.T(tx, ty, tz);
      bx += next.X ? w.Step[0] : 0;
      by += next.Y ? w.Step[1] : 0;
      bz += next.Z ? w.Step[2] : 0;
      id += next.X ? w.Step[0] : (next.Y ? w.Step[1] * nx : w.Step[2] * nxy);
      tx = next.X ? tx + w.Delta[0] : tx;
      ty = next.Y ? ty + w.Delta[1] : ty;
      tz = next.Z ? tz + w.Delta[2] : tz;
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

private:
  static std::int64_t ClampBlock(double x, std::int64_t last)
  {
    if (!(x > 0.0))
    {
      return 0;
    }
    const std::int64_t i = static_cast<std::int64_t>(x);
    return i < last ? i : last;
  }

  const BlockGrid& Grid;
  BlockSteps Steps;
  Vec3 Origin, Direction;
  double TFar;
  std::int64_t Cell[3];
  double TNext[3];
  bool Done = false;
};

} // namespace vg

#endif
