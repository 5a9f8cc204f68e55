// vg::VolumeSampler's gradient: the interior fast path (one interpolation of corner differences
// per axis, 4 voxels per neighbour) against the plain central differences of trilinear samples,
// one-sided differences at the faces, and exactness on fields linear in each axis.
#include "vgVolumeSampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <type_traits>
#include <vector>

namespace
{

/// The definition: central differences of trilinear samples one voxel apart, one-sided where
/// a neighbour falls outside [0, last], 0 on a one-voxel axis.
template <typename T>
vg::Vec3 PlainGradient(const vg::VolumeSampler<T>& volume, const vg::Vec3& p)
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

/// The interior path against PlainGradient on random voxels of type T in [lo, hi], for
/// several shapes (one with a one-voxel axis); `tolerance` is the rounding of a few lerps at
/// that value scale (a few hundred to a thousand ulps of the largest value: 2.4e-7 is one ulp at
/// 2^31), far below the whole-voxel differences a bookkeeping error gives.
template <typename T>
void CheckAgainstPlainGradient(double lo, double hi, double tolerance)
{
  std::mt19937 rng(3);
  const std::int64_t shapes[][3] = { { 23, 17, 12 }, { 5, 4, 3 }, { 1, 9, 7 } };
  for (const auto& dims : shapes)
  {
    std::uniform_real_distribution<double> value(lo, hi);
    std::vector<T> v(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
    for (auto& x : v)
    {
      x = static_cast<T>(std::is_integral<T>::value ? std::round(value(rng)) : value(rng));
    }
    const vg::VolumeSampler<T> volume(v.data(), dims);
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
        ASSERT_NEAR(g[a], expected[a], tolerance)
          << "axis " << a << " at " << p.x << "," << p.y << "," << p.z;
      }
    }
    if (dims[0] > 4 && dims[1] > 4 && dims[2] > 4)
    {
      EXPECT_GT(interior, 100) << "the interior path was exercised";
    }
  }
}

TEST(VolumeSampler, GradientIsTheCentralDifferenceOfTrilinearSamples)
{
  // Guards against the interior path's corner bookkeeping (a wrong face, a wrong neighbour
  // offset: errors of whole voxel differences) and its range test (a point too near a face
  // taking the interior path would read outside the volume or use a two-sided difference).
  // Both of its forms: integer voxels (differences in 64-bit integers: unsigned char, signed
  // short with negative values, 32-bit int at the ends of its range) and floating-point ones
  // (differences in double).
  CheckAgainstPlainGradient<unsigned char>(0, 255, 1e-11);
  CheckAgainstPlainGradient<short>(-32768, 32767, 1e-8);
  CheckAgainstPlainGradient<int>(-2147483648.0, 2147483647.0, 1e-4);
  CheckAgainstPlainGradient<float>(-300, 300, 1e-11);
}

TEST(VolumeSampler, IntegerDifferencesAreTheDoubleDifferencesBitForBit)
{
  // The integer form of the interior path claims the double form's value bit for bit (both
  // differences are exact): the same voxels as unsigned char, as int at the ends of int's range
  // and as double, through both forms, must give identical gradients. Guards against an integer
  // difference that overflows or rounds, and against the two forms drifting apart.
  const std::int64_t dims[3] = { 11, 10, 9 };
  const std::size_t n = static_cast<std::size_t>(dims[0] * dims[1] * dims[2]);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<unsigned char> bytes(n);
  std::vector<int> ints(n);
  std::vector<double> asDouble(n), intsAsDouble(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    bytes[i] = static_cast<unsigned char>(byte(rng));
    asDouble[i] = bytes[i];
    // Alternating ends of int's range: differences of almost 2^32.
    ints[i] = (byte(rng) & 1) ? 2147483647 - byte(rng) : -2147483647 - 1 + byte(rng);
    intsAsDouble[i] = ints[i];
  }
  const vg::VolumeSampler<unsigned char> b(bytes.data(), dims);
  const vg::VolumeSampler<double> bd(asDouble.data(), dims);
  const vg::VolumeSampler<int> i32(ints.data(), dims);
  const vg::VolumeSampler<double> i32d(intsAsDouble.data(), dims);
  std::uniform_real_distribution<double> u(1.0, 6.0); // interior: p + 2 <= 8 on every axis
  for (int k = 0; k < 2000; ++k)
  {
    const vg::Vec3 p(u(rng), u(rng), u(rng));
    const vg::Vec3 g = b.Gradient(p, true, 0.0), gd = bd.Gradient(p, true, 0.0);
    const vg::Vec3 h = i32.Gradient(p, true, 0.0), hd = i32d.Gradient(p, true, 0.0);
    for (int a = 0; a < 3; ++a)
    {
      ASSERT_EQ(g[a], gd[a]) << "unsigned char, axis " << a;
      ASSERT_EQ(h[a], hd[a]) << "int, axis " << a;
    }
  }
}

/// CornersAt (the direct composite loop's reconstruction) against Trilinear (the general
/// path's) on random voxels of type T in [lo, hi], bit for bit.
template <typename T>
void CheckCornersAtIsTrilinear(double lo, double hi)
{
  const std::int64_t dims[3] = { 9, 7, 6 };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> value(lo, hi);
  std::vector<T> v(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
  for (auto& x : v)
  {
    x = static_cast<T>(std::is_integral<T>::value ? std::round(value(rng)) : value(rng));
  }
  const vg::VolumeSampler<T> volume(v.data(), dims);
  std::uniform_real_distribution<double> u(-0.5, 1.5); // beyond the faces too (clamped)
  for (int n = 0; n < 4000; ++n)
  {
    const vg::Vec3 p(u(rng) * (dims[0] - 1), u(rng) * (dims[1] - 1), u(rng) * (dims[2] - 1));
    double w[3];
    const std::int64_t base = volume.CellBase(p, w);
    ASSERT_EQ(volume.CornersAt(base, w), volume.Trilinear(p))
      << "at " << p.x << "," << p.y << "," << p.z;
  }
}

TEST(VolumeSampler, CornersAtIsTrilinearBitForBit)
{
  // The direct composite loop reconstructs with CornersAt, the general path with Trilinear;
  // their pixels are compared bit for bit elsewhere, so the two must agree exactly. Integer
  // voxels take CornersAt's integer-difference form (an overflowing or rounded difference
  // would differ), floating-point ones the corners themselves.
  CheckCornersAtIsTrilinear<unsigned char>(0, 255);
  CheckCornersAtIsTrilinear<short>(-32768, 32767);
  CheckCornersAtIsTrilinear<int>(-2147483648.0, 2147483647.0);
  CheckCornersAtIsTrilinear<float>(-300, 300);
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
