// Empty-space skipping of the ray caster core: the empty-distance field of vg::BlockGrid against
// its definition, and vg::RayCaster's jumps through it and its direct compositing loop against
// the plain paths, ray by ray, bit for bit; and the exact maximum / minimum intensity search
// (cell by cell, with and without blocks) against a dense search of the reconstruction.
#include "vgBlockGrid.h"
#include "vgRayBox.h"
#include "vgRayCaster.h"
#include "vgRayGeneration.h"
#include "vgTileEntry.h"
#include "vgTransferTable.h"
#include "vgVolumeSampler.h"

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

/// A table over [0, 255] whose opacity is zero below `threshold` and rises above it, for steps
/// of stepOverUnit with the exact or the Taylor opacity.
vg::TransferTable RampTable(double threshold, double stepOverUnit, bool exact = true)
{
  vg::TransferTable table;
  const std::size_t n = 256;
  table.Resize(n, 0.0, 255.0);
  for (std::size_t e = 0; e < n; ++e)
  {
    const double s = table.ScalarOfEntry(e);
    const double opacity = s < threshold ? 0.0 : 0.02 + 0.3 * (s - threshold) / 255.0;
    table.SetEntry(e, s / 255.0, 1.0 - s / 255.0, 0.5, opacity);
  }
  table.SetStep(stepOverUnit, exact);
  return table;
}

/// A volume of mostly zero voxels with a few random blobs of high values: large empty regions
/// (distances well above 2) around small non-empty ones.
std::vector<unsigned char> BlobVolume(const std::int64_t dims[3], std::mt19937& rng)
{
  std::vector<unsigned char> v(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]), 0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int blob = 0; blob < 4; ++blob)
  {
    const double c[3] = { u(rng) * dims[0], u(rng) * dims[1], u(rng) * dims[2] };
    const double r = 2.0 + 5.0 * u(rng);
    for (std::int64_t k = 0; k < dims[2]; ++k)
    {
      for (std::int64_t j = 0; j < dims[1]; ++j)
      {
        for (std::int64_t i = 0; i < dims[0]; ++i)
        {
          const double d = std::hypot(i - c[0], j - c[1], k - c[2]);
          if (d < r)
          {
            v[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))] =
              static_cast<unsigned char>(120 + 135 * (1.0 - d / r));
          }
        }
      }
    }
  }
  return v;
}

/// Zero voxels, and in a random 30 % of the 8-voxel blocks a solid core (voxels 2 … 6 of the
/// block along each axis) of random values from 150 to 250: non-empty blocks among empty ones
/// everywhere (the cores are far enough from the faces that the neighbours, whose ranges
/// overlap by one voxel, stay empty), with content that contributes wherever a sample lands
/// in a core.
std::vector<unsigned char> BlockCoreVolume(const std::int64_t dims[3], std::mt19937& rng)
{
  std::vector<unsigned char> v(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]), 0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<char> filled;
  const std::int64_t blocks[3] = { (dims[0] + 7) / 8, (dims[1] + 7) / 8, (dims[2] + 7) / 8 };
  for (std::int64_t n = 0; n < blocks[0] * blocks[1] * blocks[2]; ++n)
  {
    filled.push_back(u(rng) < 0.3);
  }
  for (std::int64_t k = 0; k < dims[2]; ++k)
  {
    for (std::int64_t j = 0; j < dims[1]; ++j)
    {
      for (std::int64_t i = 0; i < dims[0]; ++i)
      {
        const bool core =
          i % 8 >= 2 && i % 8 <= 6 && j % 8 >= 2 && j % 8 <= 6 && k % 8 >= 2 && k % 8 <= 6;
        if (core &&
          filled[static_cast<std::size_t>(i / 8 + blocks[0] * (j / 8 + blocks[1] * (k / 8)))])
        {
          v[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))] =
            static_cast<unsigned char>(150 + 100 * u(rng));
        }
      }
    }
  }
  return v;
}

/// A smooth random field over [0, 255] (a product of sines a few voxels in period), so with a
/// threshold inside that range most blocks are non-empty and hold both transparent and opaque
/// bricks.
template <typename T>
std::vector<T> NoiseVolume(const std::int64_t dims[3], std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double f[3], phase[3];
  for (int a = 0; a < 3; ++a)
  {
    f[a] = 0.15 + 0.4 * u(rng);
    phase[a] = 6.3 * u(rng);
  }
  std::vector<T> v(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
  for (std::int64_t k = 0; k < dims[2]; ++k)
  {
    for (std::int64_t j = 0; j < dims[1]; ++j)
    {
      for (std::int64_t i = 0; i < dims[0]; ++i)
      {
        const double s = std::sin(f[0] * i + phase[0]) * std::sin(f[1] * j + phase[1]) *
          std::sin(f[2] * k + phase[2]);
        v[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))] =
          static_cast<T>(std::floor(127.5 + 127.49 * s));
      }
    }
  }
  return v;
}

/// The block ranges of a volume, built in one slab range.
template <typename T>
vg::BlockGrid BuildBlocks(const std::vector<T>& v, const std::int64_t dims[3])
{
  vg::BlockGrid grid;
  grid.Resize(dims);
  grid.Build(v.data(), 0, grid.GetDims()[2]);
  return grid;
}

/// Rays through the whole index box [0, dims - 1], identity world → index.
vg::RayCastGeometry WholeVolume(const std::int64_t dims[3])
{
  vg::RayCastGeometry geometry;
  geometry.BoxMax = vg::Vec3(dims[0] - 1, dims[1] - 1, dims[2] - 1);
  return geometry;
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
  for (std::int64_t z = 0; z < q[2]; ++z)
  {
    for (std::int64_t y = 0; y < q[1]; ++y)
    {
      for (std::int64_t x = 0; x < q[0]; ++x)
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
          continue;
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
      }
    }
  }
  // The blocks' cell ranges (GetCellMin / GetCellMax, which the exact extreme skips blocks
  // by): exactly the range of the finite corners of each block's own cells, and within the
  // block's wider range.
  const std::int64_t* n = grid.GetDims();
  for (std::int64_t z = 0; z < n[2]; ++z)
  {
    for (std::int64_t y = 0; y < n[1]; ++y)
    {
      for (std::int64_t x = 0; x < n[0]; ++x)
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
      }
    }
  }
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

/// Casts the same random rays with two casters and requires bit-identical pixels and hit
/// distances; returns the two sample counts.
void CompareCasters(const vg::RayCaster<unsigned char>& a, const vg::RayCaster<unsigned char>& b,
  const std::int64_t dims[3], std::mt19937& rng, std::int64_t& samplesA, std::int64_t& samplesB)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  vg::RayScratch sa, sb;
  samplesA = samplesB = 0;
  const vg::Vec3 centre(0.5 * (dims[0] - 1), 0.5 * (dims[1] - 1), 0.5 * (dims[2] - 1));
  for (int r = 0; r < 3000; ++r)
  {
    // Origins outside the volume, aimed at random points inside it; every tenth ray is axis
    // aligned (zero direction components, rays along block faces).
    vg::Vec3 target = centre + vg::Vec3(u(rng) * centre.x, u(rng) * centre.y, u(rng) * centre.z);
    vg::Vec3 origin = target + 3.0 * vg::Vec3(u(rng), u(rng), u(rng)) * double(dims[0] + dims[1]);
    if (r % 10 == 0)
    {
      origin = target;
      origin[r % 3] -= 2.0 * dims[r % 3];
      target[(r + 1) % 3] = std::floor(target[(r + 1) % 3] / 8.0) * 8.0; // on a block face
      origin[(r + 1) % 3] = target[(r + 1) % 3];
    }
    const vg::Vec3 direction = glm::normalize(target - origin);
    const vg::Ray ray{ origin, direction };
    const vg::Interval clip{ 0.0, 1e9 };
    const vg::RGBA pa = a.Cast(ray, clip, samplesA, sa);
    const vg::RGBA pb = b.Cast(ray, clip, samplesB, sb);
    ASSERT_EQ(pa.R, pb.R) << "ray " << r;
    ASSERT_EQ(pa.G, pb.G) << "ray " << r;
    ASSERT_EQ(pa.B, pb.B) << "ray " << r;
    ASSERT_EQ(pa.A, pb.A) << "ray " << r;
    ASSERT_TRUE((std::isnan(sa.HitT) && std::isnan(sb.HitT)) || sa.HitT == sb.HitT) << "ray " << r;
  }
}

TEST(RayCaster, JumpsAndDirectCompositingChangeNoPixel)
{
  // Guards against a jump that skips a sample of a non-empty block (lossy skipping: the walk's
  // jumps for the general path, the leaping direct loop's own block lookups and cube exits for
  // the direct one) and against the direct compositing loop drifting from Classify +
  // CompositeFrontToBack (its positions, lookups or operation order), for the exact and the
  // Taylor opacity and several steps.
  //
  // The blob volume has large empty regions around small non-empty ones (long jumps); the
  // block-core one has non-empty blocks among empty ones everywhere, so the direct loop often
  // stops at an empty block and restarts a step or two later; the noise one has transparent
  // and opaque bricks side by side in non-empty blocks, so the loops pass over single samples
  // (a brick's range too narrow by a voxel shows up here as a changed pixel). Steps up to 7
  // voxels: at coarse steps a block holds one or two samples.
  std::mt19937 rng(11);
  const std::int64_t dims[3] = { 90, 70, 83 };
  for (int kind : { 0, 1, 2 })
  {
    const bool cores = kind == 1;
    const std::vector<unsigned char> v = kind == 0 ? BlobVolume(dims, rng)
      : cores                                      ? BlockCoreVolume(dims, rng)
                                                   : NoiseVolume<unsigned char>(dims, rng);
    const vg::VolumeSampler<unsigned char> volume(v.data(), dims);
    vg::BlockGrid grid = BuildBlocks(v, dims);
    const vg::RayCastGeometry geometry = WholeVolume(dims);
    const vg::TransferTable gradientOpacity = RampTable(0.0, 1.0);
    for (double step : { 0.37, 1.0, 2.5, 4.5, 7.0 })
    {
      for (int variant : { 0, 1, 2 })
      {
        // 0 and 1: exact and Taylor opacity; 2: exact, shaded by two lights, with gradient
        // opacity (the direct loop then applies Classify's gradient terms itself).
        const bool exact = variant != 1;
        const vg::TransferTable table = RampTable(100.0, step, exact);
        grid.Classify(table);
        vg::RayCastSettings settings;
        settings.SampleDistance = step;
        settings.ExactOpacity = exact;
        settings.TerminationOpacity = 0.95;
        if (variant == 2)
        {
          vg::ShadingSettings& shading = settings.Shading;
          shading.Enabled = true;
          shading.Lights.push_back(vg::ShadingLight{
            glm::normalize(vg::Vec3(0.3, -0.5, 0.8)), vg::Vec3(0.9, 0.8, 0.7), vg::Vec3(1.0) });
          shading.Lights.push_back(vg::ShadingLight{
            glm::normalize(vg::Vec3(-0.6, 0.2, 0.1)), vg::Vec3(0.3), vg::Vec3(0.2) });
          shading.IndexGradientToWorld = glm::dmat3(0.9, 0.1, 0.0, -0.1, 1.1, 0.0, 0.0, 0.0, 0.7);
          shading.BuildSpecularTable();
          settings.GradientOpacity.Enabled = true;
          settings.GradientOpacity.Table = &gradientOpacity;
        }
        // Reference: no skipping, and cropping on with every region visible, which turns the
        // direct loop off without removing any sample.
        vg::RayCastGeometry general = geometry;
        general.CropRegions = true;
        general.CropPlanes[1] = general.CropPlanes[3] = general.CropPlanes[5] = 1e6;
        general.CropFlags = (1 << 27) - 1;
        vg::RayCastSettings plain = settings;
        plain.SpaceLeaping = false;
        const vg::RayCaster<unsigned char> reference(volume, table, &grid, plain, general);
        const vg::RayCaster<unsigned char> leaping(volume, table, &grid, settings, geometry);
        const vg::RayCaster<unsigned char> leapingGeneral(volume, table, &grid, settings, general);
        const vg::RayCaster<unsigned char> direct(volume, table, &grid, plain, geometry);
        std::int64_t nRef = 0, nLeap = 0;
        CompareCasters(reference, leaping, dims, rng, nRef, nLeap);
        if (kind != 2) // the noise has hardly an empty block: nothing to leap over
        {
          EXPECT_LT(nLeap, cores ? nRef : nRef / 2) << "the jumps skip most samples of the blobs";
        }
        CompareCasters(reference, leapingGeneral, dims, rng, nRef, nLeap);
        CompareCasters(reference, direct, dims, rng, nRef, nLeap);
      }
    }
  }
}

/// Casts the same rays through `plain` (never seeded) and `skipping`, which is seeded as the
/// mapper seeds its rays: with the extreme of the ray before (rays come in rows of 12 a
/// fraction of a voxel apart, like neighbouring pixels, so that seed is close to the answer),
/// and a random point (possibly far from the ray or outside the volume), now and then with
/// none. Asserts the same value and position bit for bit, and the same from `skipping`
/// unseeded; returns the samples each took.
template <typename T>
void CompareSeeded(const vg::RayCaster<T>& plain, const vg::RayCaster<T>& skipping,
  const std::int64_t dims[3], std::mt19937& rng, std::int64_t& samplesPlain,
  std::int64_t& samplesSkipping, std::int64_t& samplesUnseeded)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const vg::Vec3 none(std::numeric_limits<double>::quiet_NaN());
  samplesPlain = samplesSkipping = samplesUnseeded = 0;
  const vg::Vec3 centre(0.5 * (dims[0] - 1), 0.5 * (dims[1] - 1), 0.5 * (dims[2] - 1));
  vg::Vec3 origin, target, across;
  vg::Vec3 previousHit = none;
  for (int r = 0; r < 3000; ++r)
  {
    if (r % 12 == 0)
    {
      target = centre + vg::Vec3(u(rng) * centre.x, u(rng) * centre.y, u(rng) * centre.z);
      origin = target + 3.0 * vg::Vec3(u(rng), u(rng), u(rng)) * double(dims[0] + dims[1]);
      const int row = r / 12;
      if (row % 5 == 0)
      {
        // Axis aligned (each axis in turn), along a block face: zero direction components.
        const int axis = (row / 5) % 3, face = (axis + 1) % 3;
        origin = target;
        origin[axis] -= 2.0 * dims[axis];
        target[face] = std::floor(target[face] / 8.0) * 8.0;
        origin[face] = target[face];
      }
      across = 0.4 * glm::normalize(glm::cross(target - origin, vg::Vec3(u(rng), u(rng), u(rng))));
      previousHit = none;
    }
    else
    {
      origin += across;
      target += across;
    }
    const vg::Ray ray{ origin, glm::normalize(target - origin) };
    const vg::Interval clip{ 0.0, 1e9 };
    vg::RayScratch sa, sb, sc;
    sb.Seed[0] = previousHit;
    sb.Seed[1] = r % 3 == 0
      ? none
      : vg::Vec3(u(rng) * 2.0 * dims[0], u(rng) * 2.0 * dims[1], u(rng) * 2.0 * dims[2]);
    const vg::RGBA pa = plain.Cast(ray, clip, samplesPlain, sa);
    const vg::RGBA pb = skipping.Cast(ray, clip, samplesSkipping, sb);
    const vg::RGBA pc = skipping.Cast(ray, clip, samplesUnseeded, sc);
    for (const vg::RGBA& p : { pb, pc })
    {
      ASSERT_EQ(pa.R, p.R) << "ray " << r;
      ASSERT_EQ(pa.G, p.G) << "ray " << r;
      ASSERT_EQ(pa.B, p.B) << "ray " << r;
      ASSERT_EQ(pa.A, p.A) << "ray " << r;
    }
    ASSERT_TRUE((std::isnan(sa.HitT) && std::isnan(sb.HitT)) || sa.HitT == sb.HitT) << "ray " << r;
    ASSERT_TRUE((std::isnan(sa.HitT) && std::isnan(sc.HitT)) || sa.HitT == sc.HitT) << "ray " << r;
    previousHit = std::isnan(sb.HitT) ? none : ray.Origin + sb.HitT * ray.Direction;
  }
}

TEST(RayCaster, ExtremumSkippingChangesNoPixel)
{
  // Guards against block, brick or cell skipping that passes over the answer (one whose range
  // only reaches the running extreme or the seeds' bar), against seeds that change which of
  // several equal samples wins or that are taken as candidates, and against non-finite voxels
  // read as values: MIP and MinIP with blocks and seeds (SampledExtremum for trilinear
  // samples, Extremum for nearest ones) against the plain search without either, value and
  // position, on 8-bit data with plateaus (ties) and isolated bright and dark voxels, and on
  // float data with NaN and infinite voxels besides.
  std::mt19937 rng(5);
  const std::int64_t dims[3] = { 64, 71, 58 };
  std::vector<unsigned char> v = BlobVolume(dims, rng);
  std::uniform_int_distribution<std::size_t> at(0, v.size() - 1);
  for (int i = 0; i < 200; ++i)
  {
    v[at(rng)] = 255;
    v[at(rng)] = 0;
  }
  std::vector<float> f(v.begin(), v.end());
  for (int i = 0; i < 60; ++i)
  {
    f[at(rng)] = std::numeric_limits<float>::quiet_NaN();
    f[at(rng)] = (i % 2 ? 1 : -1) * std::numeric_limits<float>::infinity();
  }
  const vg::RayCastGeometry geometry = WholeVolume(dims);
  for (int type : { 0, 1 })
  {
    for (vg::BlendMode mode : { vg::BlendMode::MaximumIntensity, vg::BlendMode::MinimumIntensity })
    {
      for (bool linear : { true, false })
      {
        for (double step : { 0.1, 0.3, 1.7, 4.5 })
        {
          vg::TransferTable table = RampTable(0.0, step);
          vg::RayCastSettings settings;
          settings.Mode = mode;
          settings.Linear = linear;
          settings.SampleDistance = step;
          vg::RayCastSettings plainSettings = settings;
          plainSettings.SpaceLeaping = false;
          std::int64_t nPlain = 0, nSkipping = 0, nUnseeded = 0;
          if (type == 0)
          {
            const vg::VolumeSampler<unsigned char> volume(v.data(), dims);
            vg::BlockGrid grid = BuildBlocks(v, dims);
            grid.Classify(table);
            const vg::RayCaster<unsigned char> plain(volume, table, &grid, plainSettings, geometry);
            const vg::RayCaster<unsigned char> skipping(volume, table, &grid, settings, geometry);
            CompareSeeded(plain, skipping, dims, rng, nPlain, nSkipping, nUnseeded);
          }
          else
          {
            const vg::VolumeSampler<float> volume(f.data(), dims);
            vg::BlockGrid grid = BuildBlocks(f, dims);
            grid.Classify(table);
            const vg::RayCaster<float> plain(volume, table, &grid, plainSettings, geometry);
            const vg::RayCaster<float> skipping(volume, table, &grid, settings, geometry);
            CompareSeeded(plain, skipping, dims, rng, nPlain, nSkipping, nUnseeded);
          }
          if (HasFailure())
          {
            ADD_FAILURE() << (type ? "float" : "8-bit")
                          << (mode == vg::BlendMode::MaximumIntensity ? " MIP" : " MinIP")
                          << (linear ? " trilinear" : " nearest") << " step " << step;
            return;
          }
          if (linear)
          {
            // The skipping and the seeds must each pay (printed: what each loads).
            EXPECT_LT(nUnseeded, nPlain) << "step " << step;
            EXPECT_LT(nSkipping, nUnseeded) << "step " << step;
            std::printf("%s %s step %.1f: samples loaded %lld seeded, %lld unseeded, %lld plain\n",
              type ? "float" : "8-bit", mode == vg::BlendMode::MaximumIntensity ? "MIP" : "MinIP",
              step, static_cast<long long>(nSkipping), static_cast<long long>(nUnseeded),
              static_cast<long long>(nPlain));
          }
        }
      }
    }
  }
}

/// The extreme of the trilinear reconstruction on [near, far] of the ray by dense search
/// (non-finite samples left out, as the caster leaves them out): samples h = 0.004 apart, then a
/// ternary search of [t - h, t + h] around every strict local extreme of those samples within
/// 0.5 of the best (where the true extreme may lie; the field may have a kink there, so without
/// the refinement the error would be first order, up to h·|f'| / 2 ≈ 0.9 for 8-bit data). False
/// if no sample is finite.
template <typename T>
bool DenseExtreme(const vg::VolumeSampler<T>& volume, const vg::Ray& ray, const vg::Interval& in,
  bool maximum, double& extreme)
{
  const double h = 0.004;
  const double sign = maximum ? 1.0 : -1.0;
  auto value = [&](double t) // signed, -inf where not finite
  {
    const double v =
      volume.Trilinear(ray.Origin + std::min(std::max(t, in.Near), in.Far) * ray.Direction);
    return std::isfinite(v) ? sign * v : -std::numeric_limits<double>::infinity();
  };
  const std::int64_t n = static_cast<std::int64_t>(std::ceil(in.Length() / h));
  std::vector<double> v(static_cast<std::size_t>(n + 1));
  double best = -std::numeric_limits<double>::infinity();
  for (std::int64_t k = 0; k <= n; ++k)
  {
    v[k] = value(in.Near + static_cast<double>(k) * h);
    best = std::max(best, v[k]);
  }
  if (!std::isfinite(best))
  {
    return false;
  }
  const double coarse = best;
  for (std::int64_t k = 0; k <= n; ++k)
  {
    const bool rises = k == 0 || v[k] > v[k - 1];
    const bool peak = rises && (k == n || v[k] >= v[k + 1]);
    if (!peak || v[k] < coarse - 0.5)
    {
      continue;
    }
    double lo = in.Near + (static_cast<double>(k) - 1.0) * h;
    double hi = in.Near + (static_cast<double>(k) + 1.0) * h;
    for (int i = 0; i < 60; ++i)
    {
      const double m1 = lo + (hi - lo) / 3.0, m2 = hi - (hi - lo) / 3.0;
      (value(m1) < value(m2) ? lo : hi) = value(m1) < value(m2) ? m1 : m2;
    }
    best = std::max(best, value(0.5 * (lo + hi)));
  }
  extreme = sign * best;
  return true;
}

/// The reconstruction at the ray's point t; a point on the face of a cell with a non-finite
/// corner may read that cell, so the nearest finite value within 1e-7 along the ray is used.
template <typename T>
double ValueAt(const vg::VolumeSampler<T>& volume, const vg::Ray& ray, double t)
{
  for (double dt : { 0.0, 1e-7, -1e-7 })
  {
    const double v = volume.Trilinear(ray.Origin + (t + dt) * ray.Direction);
    if (std::isfinite(v))
    {
      return v;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// Equal, or both NaN.
bool SameBits(double a, double b)
{
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

/// Checks the exact search of `exact` against the dense search and against the sampled search
/// of `sampled` on random rays (in the plane z = 0 for a one-voxel-thick volume); returns the
/// number of rays on which the exact extreme beats the sampled one by more than `margin`.
template <typename T>
int CheckExactExtremum(const vg::VolumeSampler<T>& volume, const vg::RayCaster<T>& exact,
  const vg::RayCaster<T>& exactPlain, const vg::RayCaster<T>& sampled, const std::int64_t dims[3],
  bool maximum, std::mt19937& rng, double margin)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const vg::Vec3 centre(0.5 * (dims[0] - 1), 0.5 * (dims[1] - 1), 0.5 * (dims[2] - 1));
  const vg::Vec3 boxMax(dims[0] - 1, dims[1] - 1, dims[2] - 1);
  const bool flat = dims[2] == 1;
  int beaten = 0;
  vg::Vec3 previousHit(std::numeric_limits<double>::quiet_NaN());
  std::int64_t seededCells = 0, unseededCells = 0;
  for (int r = 0; r < 400; ++r)
  {
    vg::Vec3 target = centre + vg::Vec3(u(rng) * centre.x, u(rng) * centre.y, u(rng) * centre.z);
    vg::Vec3 origin = target + 2.0 * vg::Vec3(u(rng), u(rng), flat ? 0.0 : u(rng)) * 100.0;
    if (r % 10 == 0)
    {
      origin = target;
      origin[r % 2] -= 2.0 * dims[r % 2]; // axis-aligned (zero direction components)
    }
    const vg::Ray ray{ origin, glm::normalize(target - origin) };
    const vg::Interval clip{ 0.0, 1e9 };
    const vg::Interval inside = vg::IntersectRayBox(ray, vg::Vec3(0.0), boxMax, 0.0, 1e9);
    std::int64_t samples = 0;
    vg::RayScratch se, sp, ss;
    exact.Cast(ray, clip, samples, se);
    exactPlain.Cast(ray, clip, samples, sp);
    sampled.Cast(ray, clip, samples, ss);
    // Seeded (RayScratch::Seed), as the mapper seeds each ray with its neighbour's extreme:
    // the previous random ray's, and a random point (possibly far from this ray, or outside
    // the volume). The seeds may only save work, never change the extreme or its position.
    vg::RayScratch seeded, seededPlain;
    const vg::Vec3 randomPoint(
      u(rng) * 2.0 * dims[0], u(rng) * 2.0 * dims[1], u(rng) * 2.0 * dims[2]);
    for (vg::RayScratch* sc : { &seeded, &seededPlain })
    {
      sc->Seed[0] = previousHit;
      sc->Seed[1] = r % 3 == 0 ? vg::Vec3(std::numeric_limits<double>::quiet_NaN()) : randomPoint;
    }
    std::int64_t seededSamples = 0, unseededSamples = 0;
    exact.Cast(ray, clip, seededSamples, seeded);
    exactPlain.Cast(ray, clip, samples, seededPlain);
    {
      vg::RayScratch again;
      exact.Cast(ray, clip, unseededSamples, again);
    }
    seededCells += seededSamples;
    unseededCells += unseededSamples;
    previousHit = std::isnan(se.HitT) ? vg::Vec3(std::numeric_limits<double>::quiet_NaN())
                                      : ray.Origin + se.HitT * ray.Direction;
    // The seeds are a bar, not candidates: the same extreme at the same position, bit for bit.
    EXPECT_TRUE(SameBits(seeded.HitT, se.HitT)) << "ray " << r << ": the seeds moved the extreme";
    EXPECT_TRUE(SameBits(seededPlain.HitT, sp.HitT))
      << "ray " << r << ": the seeds moved the extreme without blocks";
    double dense = 0;
    const bool any = !inside.IsEmpty() && DenseExtreme(volume, ray, inside, maximum, dense);
    EXPECT_EQ(std::isnan(se.HitT), !any) << "ray " << r << ": found by one search only";
    if (!any || std::isnan(se.HitT))
    {
      continue;
    }
    // The value at the reported position is the extreme: never beaten by the dense search, and
    // beyond it by no more than that search's own error.
    const double value = ValueAt(volume, ray, se.HitT);
    const double sign = maximum ? 1.0 : -1.0;
    EXPECT_GE(sign * (value - dense), -1e-6) << "ray " << r << ": the dense search beats it";
    EXPECT_LE(sign * (value - dense), 1e-6) << "ray " << r << ": beyond the reconstruction";
    EXPECT_FALSE(std::isnan(sp.HitT)) << "ray " << r;
    const double plainValue = ValueAt(volume, ray, sp.HitT);
    EXPECT_NEAR(value, plainValue, 1e-9) << "ray " << r << ": the blocks changed the extreme";
    if (!std::isnan(ss.HitT))
    {
      const double sampledValue = ValueAt(volume, ray, ss.HitT);
      EXPECT_GE(sign * (value - sampledValue), -1e-9) << "ray " << r << ": a sample beats it";
      beaten += sign * (value - sampledValue) > margin ? 1 : 0;
    }
  }
  // The random rays are far apart, so the previous ray's extreme is a poor seed; still the
  // seeds must save cells, never cost any.
  EXPECT_LT(seededCells, unseededCells) << "the seeds saved no cell";
  std::printf("cells examined: %lld seeded, %lld unseeded\n", static_cast<long long>(seededCells),
    static_cast<long long>(unseededCells));
  return beaten;
}

TEST(RayCaster, ExactExtremumIsTheExtremeOfTheReconstruction)
{
  // Guards against an exact maximum / minimum search that misses a feature between samples or
  // inside a cell (a wrong derivative root, a cell or block skipped although it could beat the
  // running extreme), that overshoots the reconstruction (a candidate off the chord, an
  // unclamped weight), that reports a position whose value is not the extreme, or that reads
  // non-finite voxels or a one-voxel axis wrongly: with and without blocks, 8-bit and float
  // data with NaN and infinite voxels, and a one-voxel-thick volume.
  std::mt19937 rng(23);
  for (int variant = 0; variant < 3; ++variant)
  {
    std::int64_t dims[3] = { 41, 33, 29 };
    if (variant == 2)
    {
      dims[2] = 1;
    }
    std::vector<unsigned char> bytes = BlobVolume(dims, rng);
    // Under the blobs a ramp, so that the running extreme rises steadily along a ray and the
    // blocks ahead reach just beyond it (a block skipped one value too early changes the result).
    for (std::int64_t k = 0; k < dims[2]; ++k)
    {
      for (std::int64_t j = 0; j < dims[1]; ++j)
      {
        for (std::int64_t i = 0; i < dims[0]; ++i)
        {
          unsigned char& b = bytes[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))];
          b = std::max(
            b, static_cast<unsigned char>(100 * (i + j + k) / (dims[0] + dims[1] + dims[2])));
        }
      }
    }
    if (variant == 1)
    {
      // Inverted: bright background, dark blobs, so that minimum intensity has features too.
      for (unsigned char& b : bytes)
      {
        b = static_cast<unsigned char>(255 - b);
      }
    }
    // Isolated bright and dark voxels: features thinner than the sample distance.
    std::uniform_int_distribution<std::size_t> at(0, bytes.size() - 1);
    for (std::size_t i = 0; i < bytes.size() / 250; ++i)
    {
      bytes[at(rng)] = 255;
      bytes[at(rng)] = 0;
    }
    std::vector<float> floats(bytes.begin(), bytes.end());
    if (variant == 1)
    {
      for (int i = 0; i < 20; ++i)
      {
        floats[at(rng)] = std::numeric_limits<float>::quiet_NaN();
        floats[at(rng)] = (i % 2 ? 1 : -1) * std::numeric_limits<float>::infinity();
      }
    }
    for (bool maximum : { true, false })
    {
      vg::RayCastSettings settings;
      settings.Mode = maximum ? vg::BlendMode::MaximumIntensity : vg::BlendMode::MinimumIntensity;
      settings.SampleDistance = 1.7;
      vg::RayCastSettings exactSettings = settings;
      exactSettings.ExactExtremum = true;
      vg::RayCastSettings exactPlain = exactSettings;
      exactPlain.SpaceLeaping = false;
      const vg::TransferTable table = RampTable(0.0, 1.7);
      const vg::RayCastGeometry geometry = WholeVolume(dims);
      int beaten = 0;
      if (variant == 1)
      {
        const vg::VolumeSampler<float> volume(floats.data(), dims);
        vg::BlockGrid grid = BuildBlocks(floats, dims);
        grid.Classify(table);
        const vg::RayCaster<float> exact(volume, table, &grid, exactSettings, geometry);
        const vg::RayCaster<float> plain(volume, table, &grid, exactPlain, geometry);
        const vg::RayCaster<float> sampled(volume, table, &grid, settings, geometry);
        beaten = CheckExactExtremum(volume, exact, plain, sampled, dims, maximum, rng, 5.0);
      }
      else
      {
        const vg::VolumeSampler<unsigned char> volume(bytes.data(), dims);
        vg::BlockGrid grid = BuildBlocks(bytes, dims);
        grid.Classify(table);
        const vg::RayCaster<unsigned char> exact(volume, table, &grid, exactSettings, geometry);
        const vg::RayCaster<unsigned char> plain(volume, table, &grid, exactPlain, geometry);
        const vg::RayCaster<unsigned char> sampled(volume, table, &grid, settings, geometry);
        beaten = CheckExactExtremum(volume, exact, plain, sampled, dims, maximum, rng, 5.0);
      }
      // The case the exact search exists for: thin features that samples 1.7 apart miss (on a
      // zero background for MIP, and the inverted volume's bright one for MinIP; the other
      // mode sees the background's constant there).
      if (maximum == (variant != 1))
      {
        EXPECT_GT(beaten, 10) << "variant " << variant << (maximum ? " MIP" : " MinIP");
      }
      std::printf("variant %d %s: exact beats samples 1.7 apart by > 5 on %d of 400 rays\n",
        variant, maximum ? "MIP" : "MinIP", beaten);
    }
  }
}

} // namespace

TEST(TileEntry, BoundsEveryRayAndChangesNoPixel)
{
  // Guards the per-tile entry distances against a bound beyond where a ray of the tile meets a
  // non-empty block (a projection rectangle too small, the wrong distance, a missed block: the
  // caster would then drop samples that contribute) and the caster's start step against
  // changing any pixel; checks that the bound skips most of the empty space in front of the
  // data, and that a near plane through the volume turns it off. Anisotropic spacing, a
  // rotation and a distant origin; orthographic and perspective cameras from several sides,
  // half of them with the near plane just outside the volume; tiles that do not divide the
  // image.
  std::mt19937 rng(23);
  const std::int64_t dims[3] = { 90, 70, 83 };
  for (bool cores : { false, true })
  {
    const std::vector<unsigned char> v = cores ? BlockCoreVolume(dims, rng) : BlobVolume(dims, rng);
    const vg::VolumeSampler<unsigned char> volume(v.data(), dims);
    vg::BlockGrid grid = BuildBlocks(v, dims);
    const vg::TransferTable table = RampTable(100.0, 1.3);
    grid.Classify(table);
    ASSERT_FALSE(grid.GetSurfaceBlocks().empty());
    const glm::dmat4 indexToWorld =
      glm::translate(glm::dmat4(1.0), vg::Vec3(1000.0, -500.0, 250.0)) *
      glm::rotate(glm::dmat4(1.0), 0.4, glm::normalize(vg::Vec3(1.0, 2.0, 0.5))) *
      glm::scale(glm::dmat4(1.0), vg::Vec3(0.9, 1.3, 2.1));
    vg::RayCastGeometry geometry = WholeVolume(dims);
    geometry.WorldToIndex = glm::inverse(indexToWorld);
    geometry.WorldToIndexLinear = glm::dmat3(geometry.WorldToIndex);
    vg::RayCastGeometry general = geometry; // cropping with every region visible: no direct loop
    general.CropRegions = true;
    general.CropPlanes[1] = general.CropPlanes[3] = general.CropPlanes[5] = 1e6;
    general.CropFlags = (1 << 27) - 1;
    vg::RayCastSettings settings;
    settings.SampleDistance = 1.3;
    settings.TerminationOpacity = 0.95;
    const vg::RayCaster<unsigned char> direct(volume, table, &grid, settings, geometry);
    const vg::RayCaster<unsigned char> walking(volume, table, &grid, settings, general);

    const vg::Vec3 centre(indexToWorld *
      glm::dvec4(0.5 * (dims[0] - 1), 0.5 * (dims[1] - 1), 0.5 * (dims[2] - 1), 1.0));
    const double radius = 0.5 * glm::length(vg::Vec3(0.9 * dims[0], 1.3 * dims[1], 2.1 * dims[2]));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int c = 0; c < 8; ++c)
    {
      vg::CameraParameters camera;
      camera.Parallel = c % 2 == 0;
      const vg::Vec3 view = glm::normalize(vg::Vec3(u(rng), u(rng), u(rng)));
      const double distance = 3.0 * radius;
      camera.FocalPoint = centre + 0.2 * radius * vg::Vec3(u(rng), u(rng), u(rng));
      camera.Position = camera.FocalPoint - distance * view;
      camera.ViewUp = glm::normalize(glm::cross(view, vg::Vec3(u(rng), u(rng), u(rng))));
      camera.ViewAngleDegrees = 30;
      camera.ParallelScale = 1.1 * radius;
      camera.NearClip = distance - 1.5 * radius;
      camera.FarClip = distance + 1.5 * radius;
      if (c >= 4)
      {
        // The near plane hugging the volume: 3 world units (1.4–3.3 voxels) before its nearest
        // corner, as vtkRenderer::ResetCameraClippingRange places it.
        double nearest = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 8; ++k)
        {
          const glm::dvec4 corner = indexToWorld *
            glm::dvec4(
              k & 1 ? dims[0] - 1 : 0, k & 2 ? dims[1] - 1 : 0, k & 4 ? dims[2] - 1 : 0, 1);
          nearest = std::min(nearest, glm::dot(vg::Vec3(corner) - camera.Position, view));
        }
        camera.NearClip = nearest - 3.0;
      }
      const int width = 90, height = 70, tile = 16;
      const vg::RayGenerator rays = vg::RayGenerator::FromCamera(camera, width, height);
      std::vector<double> start;
      ASSERT_TRUE(vg::TileEntryDistances(rays, indexToWorld, grid, tile, start)) << "camera " << c;
      const int tilesX = (width + tile - 1) / tile;
      ASSERT_EQ(start.size(), static_cast<std::size_t>(tilesX * ((height + tile - 1) / tile)));
      double skipped = 0, empty = 0; // over rays that meet a non-empty block
      for (int j = 0; j < height; ++j)
      {
        for (int i = 0; i < width; ++i)
        {
          vg::Interval clip;
          const vg::Ray ray = rays.PixelRay(i, j, &clip);
          const double bound = start[static_cast<std::size_t>((j / tile) * tilesX + i / tile)];
          const vg::Ray indexRay{ vg::Vec3(geometry.WorldToIndex * glm::dvec4(ray.Origin, 1.0)),
            geometry.WorldToIndexLinear * ray.Direction };
          double first = std::numeric_limits<double>::infinity();
          const std::int64_t* n = grid.GetDims();
          for (std::int64_t id = 0; id < static_cast<std::int64_t>(grid.GetNumberOfBlocks()); ++id)
          {
            if (grid.IsEmpty(id))
            {
              continue;
            }
            const std::int64_t b[3] = { id % n[0], (id / n[0]) % n[1], id / (n[0] * n[1]) };
            const vg::Vec3 lo(8.0 * b[0], 8.0 * b[1], 8.0 * b[2]);
            const vg::Interval hit = vg::IntersectRayBox(indexRay, lo, lo + 8.0, 0.0, 1e300);
            if (!hit.IsEmpty())
            {
              first = std::min(first, hit.Near);
            }
          }
          ASSERT_LE(bound, first) << "camera " << c << " pixel " << i << "," << j;
          if (std::isfinite(first))
          {
            skipped += std::max(bound, 0.0);
            empty += first;
          }
          for (const vg::RayCaster<unsigned char>* caster : { &direct, &walking })
          {
            vg::RayScratch sa, sb;
            std::int64_t na = 0, nb = 0;
            const vg::RGBA a = caster->Cast(ray, clip, na, sa, bound);
            const vg::RGBA b = caster->Cast(ray, clip, nb, sb);
            ASSERT_EQ(a.R, b.R) << "camera " << c << " pixel " << i << "," << j;
            ASSERT_EQ(a.G, b.G);
            ASSERT_EQ(a.B, b.B);
            ASSERT_EQ(a.A, b.A);
            ASSERT_TRUE((std::isnan(sa.HitT) && std::isnan(sb.HitT)) || sa.HitT == sb.HitT);
            ASSERT_LE(na, nb);
            if (!std::isnan(sb.HitT))
            {
              // The tightest start that changes nothing: the first contributing sample itself
              // (every sample before it adds zero). Guards the caster's first step.
              const vg::RGBA tight = caster->Cast(ray, clip, na, sa, sb.HitT);
              ASSERT_EQ(tight.R, b.R) << "camera " << c << " pixel " << i << "," << j;
              ASSERT_EQ(tight.A, b.A);
              ASSERT_EQ(sa.HitT, sb.HitT);
            }
          }
        }
      }
      // Orthographic bounds are exact up to the grown blocks and the tiles' rectangles; the
      // perspective ones lose the cosine of the ray angle as well. Measured on the blobs: 73-88 %
      // of the empty distance in front of the data skipped with the near plane further out,
      // 36-80 % with it hugging the volume (the grown boundary blocks' rectangles then take a
      // larger share of a short distance). The block-core volume has non-empty blocks at the
      // box faces, so there is next to no empty distance to skip, and no such check.
      if (!cores)
      {
        EXPECT_GT(skipped, 0.3 * empty) << "camera " << c << ": the bound skips too little";
      }
    }

    // A near plane through the volume: no bound.
    vg::CameraParameters inside;
    inside.Position = centre - vg::Vec3(0, 0, 3.0 * radius);
    inside.FocalPoint = centre;
    inside.ViewUp = vg::Vec3(0, 1, 0);
    inside.NearClip = 3.0 * radius;
    inside.FarClip = 5.0 * radius;
    std::vector<double> start{ 1.0 };
    EXPECT_FALSE(vg::TileEntryDistances(
      vg::RayGenerator::FromCamera(inside, 40, 30), indexToWorld, grid, 16, start));
    EXPECT_TRUE(start.empty());
  }
}

TEST(TileEntry, RowSpansHoldEveryRayThatMeetsTheBox)
{
  // vg::BoxRowSpans: a pixel left out of its row's span must have a ray that misses the box
  // (the whole line, not only its clipped part). Guards the hull's extent (a wrong edge, a band
  // without its slack, a sign of the pixel mapping) with small boxes, flat boxes and a point,
  // orthographic and perspective cameras; and the spans must be tight enough to matter.
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int width = 97, height = 71;
  int cameras = 0;
  for (int c = 0; c < 24; ++c)
  {
    // Boxes: ordinary, one voxel thick (flat), a single point (c % 6 == 5).
    vg::Vec3 boxMin(0.0), boxMax(40.0, 30.0, 25.0);
    if (c % 6 == 4)
    {
      boxMax.z = 0.0;
    }
    if (c % 6 == 5)
    {
      boxMax = boxMin;
    }
    const glm::dmat4 indexToWorld =
      glm::translate(glm::dmat4(1.0), vg::Vec3(1000.0 * u(rng), -500.0, 250.0)) *
      glm::rotate(glm::dmat4(1.0), 3.0 * u(rng), glm::normalize(vg::Vec3(u(rng), u(rng), 0.5))) *
      glm::scale(glm::dmat4(1.0), vg::Vec3(0.9, 1.3, 2.1));
    const vg::Vec3 centre(indexToWorld * glm::dvec4(0.5 * (boxMin + boxMax), 1.0));
    const double radius = std::max(1.0, 0.5 * glm::length(vg::Vec3(36.0, 39.0, 52.5)));
    vg::CameraParameters camera;
    camera.Parallel = c % 2 == 0;
    const vg::Vec3 view = glm::normalize(vg::Vec3(u(rng), u(rng), u(rng)));
    const double distance = (2.0 + 2.0 * std::abs(u(rng))) * radius;
    // Off-centre, so that the box also leaves the image on some sides.
    camera.FocalPoint = centre + 0.8 * radius * vg::Vec3(u(rng), u(rng), u(rng));
    camera.Position = camera.FocalPoint - distance * view;
    camera.ViewUp = glm::normalize(glm::cross(view, vg::Vec3(u(rng), u(rng), u(rng))));
    camera.ViewAngleDegrees = 40;
    camera.ParallelScale = 1.1 * radius;
    camera.NearClip = 0.1 * radius;
    camera.FarClip = distance + 3.0 * radius;
    const vg::RayGenerator rays = vg::RayGenerator::FromCamera(camera, width, height);
    std::vector<int> first, last;
    ASSERT_TRUE(vg::BoxRowSpans(rays, indexToWorld, boxMin, boxMax, first, last)) << c;
    ASSERT_EQ(first.size(), static_cast<std::size_t>(height));
    ASSERT_EQ(last.size(), static_cast<std::size_t>(height));
    ++cameras;
    const glm::dmat4 worldToIndex = glm::inverse(indexToWorld);
    int kept = 0, hits = 0;
    for (int j = 0; j < height; ++j)
    {
      ASSERT_GE(first[j], 0);
      ASSERT_LE(last[j], width - 1);
      for (int i = 0; i < width; ++i)
      {
        const vg::Ray ray = rays.PixelRay(i, j, nullptr);
        const vg::Ray indexRay{ vg::Vec3(worldToIndex * glm::dvec4(ray.Origin, 1.0)),
          glm::dmat3(worldToIndex) * ray.Direction };
        const vg::Interval hit = vg::IntersectRayBox(indexRay, boxMin, boxMax, -1e300, 1e300);
        const bool in = first[j] <= i && i <= last[j];
        kept += in ? 1 : 0;
        hits += hit.IsEmpty() ? 0 : 1;
        ASSERT_TRUE(in || hit.IsEmpty()) << "camera " << c << " pixel " << i << "," << j;
      }
    }
    // At most the slack (a pixel each way, a row each way, rounding to whole pixels) beyond the
    // pixels that hit: measured up to 4-6 pixels a row on these cameras.
    EXPECT_LE(kept, hits + 8 * height) << "camera " << c;
  }
  EXPECT_EQ(cameras, 24);

  // A camera inside the box: no bound.
  vg::CameraParameters inside;
  inside.Position = vg::Vec3(20.0, 15.0, 12.0);
  inside.FocalPoint = vg::Vec3(20.0, 15.0, 40.0);
  inside.ViewUp = vg::Vec3(0, 1, 0);
  std::vector<int> first{ 1 }, last{ 2 };
  EXPECT_FALSE(vg::BoxRowSpans(vg::RayGenerator::FromCamera(inside, 40, 30), glm::dmat4(1.0),
    vg::Vec3(0.0), vg::Vec3(40.0, 30.0, 25.0), first, last));
  EXPECT_TRUE(first.empty() && last.empty());
}
