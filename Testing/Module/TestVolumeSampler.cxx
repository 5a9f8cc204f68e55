// vg::VolumeSampler's gradient: the interior fast path (one interpolation of corner differences
// per axis, 4 voxels per neighbour) against the plain central differences of trilinear samples,
// one-sided differences at the faces, and exactness on fields linear in each axis.
#include "vgVolumeSampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace
{

/// The definition: central differences of trilinear samples one voxel apart, one-sided where
/// a neighbour falls outside [0, last], 0 on a one-voxel axis.
vg::Vec3 PlainGradient(const vg::VolumeSampler<unsigned char>& volume, const vg::Vec3& p)
{
  const std::int64_t* last = volume.GetLast();
  const double centre = volume.Trilinear(p);
  vg::Vec3 g(0.0);
  for (int a = 0; a < 3; ++a)
  {
    if (last[a] == 0)
    {
      continue;
    }
    vg::Vec3 lo = p, hi = p;
    lo[a] -= 1.0;
    hi[a] += 1.0;
    const bool hasLo = lo[a] >= 0.0, hasHi = hi[a] <= static_cast<double>(last[a]);
    const double fLo = hasLo ? volume.Trilinear(lo) : centre;
    const double fHi = hasHi ? volume.Trilinear(hi) : centre;
    g[a] = hasLo && hasHi ? 0.5 * (fHi - fLo) : fHi - fLo;
  }
  return g;
}

TEST(VolumeSampler, GradientIsTheCentralDifferenceOfTrilinearSamples)
{
  // Guards against the interior path's corner bookkeeping (a wrong face, a wrong neighbour
  // offset: errors of whole voxel differences) and its range test (a point too near a face
  // taking the interior path would read outside the volume or use a two-sided difference).
  std::mt19937 rng(3);
  const std::int64_t shapes[][3] = { { 23, 17, 12 }, { 5, 4, 3 }, { 1, 9, 7 } };
  for (const auto& dims : shapes)
  {
    std::uniform_int_distribution<int> byte(0, 255);
    std::vector<unsigned char> v(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
    for (auto& x : v)
    {
      x = static_cast<unsigned char>(byte(rng));
    }
    const vg::VolumeSampler<unsigned char> volume(v.data(), dims);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int interior = 0;
    for (int n = 0; n < 4000; ++n)
    {
      vg::Vec3 p;
      for (int a = 0; a < 3; ++a)
      {
        p[a] = u(rng) * static_cast<double>(dims[a] - 1);
        if (n % 7 == 0)
        {
          p[a] = std::round(p[a]); // on voxels and faces, including the volume's own
        }
      }
      interior += p.x >= 1 && p.y >= 1 && p.z >= 1 && p.x + 2 <= dims[0] - 1 &&
          p.y + 2 <= dims[1] - 1 && p.z + 2 <= dims[2] - 1
        ? 1
        : 0;
      const vg::Vec3 g = volume.Gradient(p, true, volume.Trilinear(p));
      const vg::Vec3 expected = PlainGradient(volume, p);
      for (int a = 0; a < 3; ++a)
      {
        // Values up to 255: the two formulas differ by the rounding of a few lerps.
        ASSERT_NEAR(g[a], expected[a], 1e-11)
          << "axis " << a << " at " << p.x << "," << p.y << "," << p.z;
      }
    }
    if (dims[0] > 4 && dims[1] > 4 && dims[2] > 4)
    {
      EXPECT_GT(interior, 100) << "the interior path was exercised";
    }
  }
}

TEST(VolumeSampler, GradientIsExactOnLinearFields)
{
  // f = 3x - 2y + 5z + 7: every central or one-sided difference of trilinear samples is the
  // slope itself, at the faces too.
  const std::int64_t dims[3] = { 12, 9, 10 };
  std::vector<unsigned char> v(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
  for (std::int64_t k = 0; k < dims[2]; ++k)
  {
    for (std::int64_t j = 0; j < dims[1]; ++j)
    {
      for (std::int64_t i = 0; i < dims[0]; ++i)
      {
        v[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))] =
          static_cast<unsigned char>(3 * i - 2 * j + 5 * k + 20);
      }
    }
  }
  const vg::VolumeSampler<unsigned char> volume(v.data(), dims);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 2000; ++n)
  {
    const vg::Vec3 p(u(rng) * (dims[0] - 1), u(rng) * (dims[1] - 1), u(rng) * (dims[2] - 1));
    const vg::Vec3 g = volume.Gradient(p, true, volume.Trilinear(p));
    EXPECT_NEAR(g.x, 3.0, 1e-12);
    EXPECT_NEAR(g.y, -2.0, 1e-12);
    EXPECT_NEAR(g.z, 5.0, 1e-12);
  }
}

} // namespace
