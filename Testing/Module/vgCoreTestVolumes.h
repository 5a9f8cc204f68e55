/**
 * @file vgCoreTestVolumes.h
 * @brief What the core's skipping tests share: test volumes (blobs, block cores, smooth noise),
 * a ramp transfer table, block grids and a whole-volume geometry.
 */
#ifndef vgCoreTestVolumes_h
#define vgCoreTestVolumes_h

#include "vgBlockGrid.h"
#include "vgRayGeometry.h"
#include "vgTransferTable.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace vgcoretest
{

/// A table over [0, 255] whose opacity is zero below `threshold` and rises above it, for steps
/// of stepOverUnit with the exact or the Taylor opacity.
inline vg::TransferTable RampTable(double threshold, double stepOverUnit, bool exact = true)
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
inline std::vector<unsigned char> BlobVolume(const std::int64_t dims[3], std::mt19937& rng)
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
inline std::vector<unsigned char> BlockCoreVolume(const std::int64_t dims[3], std::mt19937& rng)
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
inline vg::RayCastGeometry WholeVolume(const std::int64_t dims[3])
{
  vg::RayCastGeometry geometry;
  geometry.BoxMax = vg::Vec3(dims[0] - 1, dims[1] - 1, dims[2] - 1);
  return geometry;
}

} // namespace vgcoretest

#endif
