// vg::BlockGrid, the ray caster's empty-space skipping structure: the empty-distance field
// against its definition (the chessboard distance to the nearest non-empty block) and the
// bricks' ranges and transparency flags against their voxels.
#include "vgBlockGrid.h"
#include "vgCoreTestVolumes.h"
#include "vgTransferTable.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

using namespace vgcoretest;

namespace
{

/// Chessboard distance to the nearest non-empty block by brute force (255 when there is none,
/// saturated at 255), the definition the chamfer transform must reproduce.
int BruteDistance(const vg::BlockGrid& grid, std::int64_t x, std::int64_t y, std::int64_t z)
{
  const std::int64_t* n = grid.GetDims();
  int best = 255;
  for (std::int64_t k = 0; k < n[2]; ++k)
  {
    for (std::int64_t j = 0; j < n[1]; ++j)
    {
      for (std::int64_t i = 0; i < n[0]; ++i)
      {
        if (!grid.IsEmpty(grid.Id(i, j, k)))
        {
          const std::int64_t d =
            std::max({ std::llabs(i - x), std::llabs(j - y), std::llabs(k - z) });
          best = static_cast<int>(std::min<std::int64_t>(best, d));
        }
      }
    }
  }
  return best;
}

TEST(BlockGrid, EmptyDistanceIsTheChessboardDistance)
{
  // Guards against a chamfer pass that misses a neighbour direction (distances too large, so a
  // jump would skip a non-empty block) or overestimates at the grid's faces.
  std::mt19937 rng(7);
  const std::int64_t shapes[][3] = { { 97, 41, 66 }, { 9, 9, 9 }, { 200, 2, 17 } };
  for (const auto& dims : shapes)
  {
    vg::BlockGrid grid = BuildBlocks(BlobVolume(dims, rng), dims);
    grid.Classify(RampTable(100.0, 1.0));
    const std::int64_t* n = grid.GetDims();
    for (std::int64_t z = 0; z < n[2]; ++z)
    {
      for (std::int64_t y = 0; y < n[1]; ++y)
      {
        for (std::int64_t x = 0; x < n[0]; ++x)
        {
          ASSERT_EQ(grid.GetEmptyDistance(grid.Id(x, y, z)), BruteDistance(grid, x, y, z))
            << "block " << x << "," << y << "," << z << " of " << n[0] << "x" << n[1] << "x"
            << n[2];
        }
      }
    }
  }
}

TEST(BlockGrid, AllEmptyAndNoneEmpty)
{
  const std::int64_t dims[3] = { 33, 33, 33 };
  std::vector<unsigned char> zero(33 * 33 * 33, 0), full(33 * 33 * 33, 200);
  vg::BlockGrid grid = BuildBlocks(zero, dims);
  grid.Classify(RampTable(100.0, 1.0));
  EXPECT_EQ(grid.GetEmptyDistance(0), 255) << "no non-empty block: saturated";
  grid = BuildBlocks(full, dims);
  grid.Classify(RampTable(100.0, 1.0));
  for (std::size_t id = 0; id < grid.GetNumberOfBlocks(); ++id)
  {
    ASSERT_EQ(grid.GetEmptyDistance(static_cast<std::int64_t>(id)), 0);
  }
}

/// The range of the finite voxels at the corners of cube b's cells, for cubes of `cells` cells
/// per axis (clamped to the volume; mn > mx when none is finite): by brute force, for the test.
template <typename T>
void CornerRange(const std::vector<T>& v, const std::int64_t dims[3], const std::int64_t b[3],
  std::int64_t cells, double& mn, double& mx)
{
  std::int64_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = std::min<std::int64_t>(cells * b[a], dims[a] - 1);
    hi[a] = std::min<std::int64_t>(cells * b[a] + cells, dims[a] - 1);
  }
  mn = std::numeric_limits<double>::infinity();
  mx = -mn;
  for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
  {
    for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
    {
      for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
      {
        const double value =
          static_cast<double>(v[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))]);
        if (std::isfinite(value))
        {
          mn = std::min(mn, value);
          mx = std::max(mx, value);
        }
      }
    }
  }
}

/// Calls visit(x, y, z) for every index of an n[0] × n[1] × n[2] grid, x fastest, and stops at
/// the first fatal failure (an ASSERT in `visit` ends only that call).
template <typename Visit>
void ForEachIndex(const std::int64_t n[3], Visit visit)
{
  for (std::int64_t z = 0; z < n[2]; ++z)
  {
    for (std::int64_t y = 0; y < n[1]; ++y)
    {
      for (std::int64_t x = 0; x < n[0]; ++x)
      {
        visit(x, y, z);
        if (::testing::Test::HasFatalFailure())
        {
          return;
        }
      }
    }
  }
}

/// Checks every brick of a built and classified grid against its voxels (see the test below);
/// returns how many truly transparent bricks in non-empty blocks were flagged, of how many.
template <typename T>
void CheckBricks(const vg::BlockGrid& grid, const std::vector<T>& v, const std::int64_t dims[3],
  const vg::TransferTable& table, std::int64_t& flagged, std::int64_t& transparent)
{
  const std::int64_t* q = grid.GetBrickDims();
  const unsigned char* flags = grid.GetBrickFlags();
  for (int a = 0; a < 3; ++a)
  {
    // Every cell's brick exists: the last cell's first voxel is dims - 2 (0 on a one-voxel axis).
    ASSERT_EQ(q[a], std::max<std::int64_t>(0, dims[a] - 2) / 2 + 1) << "axis " << a;
  }
  ForEachIndex(q,
    [&](std::int64_t x, std::int64_t y, std::int64_t z)
    {
      const std::int64_t b[3] = { x, y, z };
      double mn, mx;
      CornerRange(v, dims, b, 2, mn, mx);
      const unsigned char f = flags[grid.BrickId(x, y, z)];
      const bool blockEmpty = grid.IsEmpty(grid.Id(x / 4, y / 4, z / 4));
      ASSERT_EQ((f & vg::BlockGrid::BrickInEmptyBlock) != 0, blockEmpty)
        << "brick " << x << "," << y << "," << z;
      ASSERT_EQ((f & vg::BlockGrid::BrickInFarEmptyBlock) != 0,
        grid.GetEmptyDistance(grid.Id(x / 4, y / 4, z / 4)) >= 2)
        << "brick " << x << "," << y << "," << z;
      double dlo, dhi;
      const bool finite = grid.BrickRange(x, y, z, dlo, dhi);
      ASSERT_EQ(finite, mn <= mx) << "brick " << x << "," << y << "," << z;
      if (!finite)
      {
        ASSERT_TRUE(f & vg::BlockGrid::BrickTransparent);
        return;
      }
      ASSERT_LE(dlo, mn) << "brick " << x << "," << y << "," << z;
      ASSERT_GE(dhi, mx) << "brick " << x << "," << y << "," << z;
      // The per-block code thresholds (HighCodeAtMost / LowCodeAtLeast) agree with the
      // decoded ranges: a brick passes the threshold exactly when its decoded bound does.
      const std::int64_t parent = grid.Id(x / 4, y / 4, z / 4);
      const std::int64_t brick = grid.BrickId(x, y, z);
      const double span = grid.GetMax(parent) - grid.GetMin(parent);
      const double nudge = std::isfinite(span) && span > 0 ? span * 1e-9 : 1e-9;
      for (double v : { dhi, dhi - nudge, dhi + nudge, dlo, dlo - nudge, dlo + nudge, mn, mx,
             grid.GetMin(parent), grid.GetMax(parent), 0.5 * (mn + mx) })
      {
        ASSERT_EQ(grid.GetBrickHighCodes()[brick] <= grid.HighCodeAtMost(parent, v), dhi <= v)
          << "brick " << x << "," << y << "," << z << " v " << v;
        ASSERT_EQ(grid.GetBrickLowCodes()[brick] >= grid.LowCodeAtLeast(parent, v), dlo >= v)
          << "brick " << x << "," << y << "," << z << " v " << v;
      }
      double c0, c1;
      ASSERT_TRUE(table.Coordinate(mn, c0) && table.Coordinate(mx, c1));
      const bool reallyTransparent = !(table.MaxUnitOpacity(c0, c1) > 0.0);
      if (f & vg::BlockGrid::BrickTransparent)
      {
        ASSERT_TRUE(reallyTransparent) << "brick " << x << "," << y << "," << z << " range " << mn
                                       << " " << mx << " flagged transparent";
      }
      if (!blockEmpty && reallyTransparent)
      {
        ++transparent;
        flagged += (f & vg::BlockGrid::BrickTransparent) ? 1 : 0;
      }
    });
  // The blocks' cell ranges (GetCellMin / GetCellMax, which the exact extreme skips blocks
  // by): exactly the range of the finite corners of each block's own cells, and within the
  // block's wider range.
  const std::int64_t* n = grid.GetDims();
  ForEachIndex(n,
    [&](std::int64_t x, std::int64_t y, std::int64_t z)
    {
      const std::int64_t b[3] = { x, y, z };
      double mn, mx;
      CornerRange(v, dims, b, 8, mn, mx);
      const std::int64_t id = grid.Id(x, y, z);
      ASSERT_EQ(grid.GetCellMin(id), mn) << "block " << x << "," << y << "," << z;
      ASSERT_EQ(grid.GetCellMax(id), mx) << "block " << x << "," << y << "," << z;
      if (mn <= mx)
      {
        ASSERT_LE(grid.GetMin(id), mn) << "block " << x << "," << y << "," << z;
        ASSERT_GE(grid.GetMax(id), mx) << "block " << x << "," << y << "," << z;
      }
    });
}

TEST(BlockGrid, BricksBoundTheirVoxelsAndFlagOnlyTransparentOnes)
{
  // Guards against a brick range that misses one of its cells' corners (quantization rounding
  // the wrong way, the wrong block as the base, the last brick of an odd axis, a one-voxel
  // axis): a sample there would be skipped although it contributes. Also against flags wrong
  // about the block, and against ranges so loose that the bricks skip little: most truly
  // transparent bricks of non-empty blocks must be flagged. Volumes: smooth noise in 8 bits
  // and in float, the float one with NaN, ±Inf and huge finite voxels (spans of 2e300 and one
  // that overflows), and a constant one.
  std::mt19937 rng(5);
  const std::int64_t shapes[][3] = { { 37, 29, 18 }, { 2, 17, 9 }, { 1, 12, 21 }, { 16, 16, 16 },
    { 64, 48, 40 } };
  const vg::TransferTable table = RampTable(100.0, 1.0);
  std::int64_t flagged = 0, transparent = 0;
  for (const auto& dims : shapes)
  {
    const std::vector<unsigned char> bytes = NoiseVolume<unsigned char>(dims, rng);
    vg::BlockGrid grid = BuildBlocks(bytes, dims);
    grid.Classify(table);
    CheckBricks(grid, bytes, dims, table, flagged, transparent);

    // Blobs among large empty regions: blocks at every empty distance.
    const std::vector<unsigned char> blobs = BlobVolume(dims, rng);
    vg::BlockGrid blobGrid = BuildBlocks(blobs, dims);
    blobGrid.Classify(table);
    std::int64_t blobFlagged = 0, blobTransparent = 0;
    CheckBricks(blobGrid, blobs, dims, table, blobFlagged, blobTransparent);

    std::vector<float> floats = NoiseVolume<float>(dims, rng);
    std::uniform_int_distribution<std::size_t> voxel(0, floats.size() - 1);
    const float special[] = { std::numeric_limits<float>::quiet_NaN(),
      std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(), 1e30f,
      -1e30f, std::numeric_limits<float>::max(), -std::numeric_limits<float>::max() };
    for (int n = 0; n < 40; ++n)
    {
      floats[voxel(rng)] = special[n % 7];
    }
    std::int64_t ignoredFlagged = 0, ignoredTransparent = 0;
    vg::BlockGrid floatGrid = BuildBlocks(floats, dims);
    floatGrid.Classify(table);
    CheckBricks(floatGrid, floats, dims, table, ignoredFlagged, ignoredTransparent);
    // Spans of 2e300 and an overflowing one, in double.
    std::vector<double> doubles(floats.begin(), floats.end());
    doubles[voxel(rng)] = 1e300;
    doubles[voxel(rng)] = -1e300;
    doubles[voxel(rng)] = std::numeric_limits<double>::max();
    doubles[voxel(rng)] = -std::numeric_limits<double>::max();
    vg::BlockGrid doubleGrid = BuildBlocks(doubles, dims);
    doubleGrid.Classify(table);
    CheckBricks(doubleGrid, doubles, dims, table, ignoredFlagged, ignoredTransparent);

    const std::vector<unsigned char> constant(bytes.size(), 90);
    vg::BlockGrid constantGrid = BuildBlocks(constant, dims);
    constantGrid.Classify(RampTable(90.0, 1.0)); // opacity from 90 on: nothing transparent
    CheckBricks(
      constantGrid, constant, dims, RampTable(90.0, 1.0), ignoredFlagged, ignoredTransparent);
    for (std::int64_t id = 0; id < constantGrid.GetBrickDims()[0] * constantGrid.GetBrickDims()[1] *
           constantGrid.GetBrickDims()[2];
         ++id)
    {
      ASSERT_EQ(constantGrid.GetBrickFlags()[id], 0);
    }
  }
  std::printf("transparent bricks of non-empty blocks flagged: %lld of %lld\n",
    static_cast<long long>(flagged), static_cast<long long>(transparent));
  ASSERT_GT(transparent, 500);
  EXPECT_GE(flagged, 0.9 * static_cast<double>(transparent));
}

} // namespace
