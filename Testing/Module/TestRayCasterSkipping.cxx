// vg::RayCaster's lossless shortcuts against its plain paths, ray by ray, bit for bit: the
// jumps through the empty-distance field and the direct compositing loop, the extremum's
// block skipping and neighbour seeds; and the exact maximum / minimum intensity search (cell
// by cell, with and without blocks) against a dense search of the reconstruction.
#include "vgBlockGrid.h"
#include "vgCoreTestVolumes.h"
#include "vgRayBox.h"
#include "vgRayCaster.h"
#include "vgRayGeneration.h"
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

using namespace vgcoretest;

namespace
{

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
