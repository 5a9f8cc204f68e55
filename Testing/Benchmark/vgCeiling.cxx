// The ceiling's loops (vgCeiling.h), compiled once per Highway target (foreach_target.h
// re-includes this file for each; HWY_COMPILE_ALL_ATTAINABLE, set by CMake for this file, keeps
// the baseline targets too), and the plain C++ loop they are measured against.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "vgCeiling.cxx"
#include "hwy/foreach_target.h" // must come before highway.h

#include "hwy/highway.h"

#include <cstdint>
#include <vector>

#ifndef VG_CEILING_SCENE_ONCE
#define VG_CEILING_SCENE_ONCE
namespace vgceiling
{
/// The voxels, the table and a grid of parallel rays that stay in the volume's interior.
struct Scene
{
  const std::uint8_t* Voxels = nullptr; ///< N³, x fastest, 4 bytes of padding after the end
  std::int32_t N = 0;
  const float* Table[4] = {};     ///< R, G, B and opacity of 257 entries (scalar s: entry s)
  const float* Entries = nullptr; ///< the same as 257 (R, G, B, opacity) entries, 16-byte aligned
  int RaysX = 0, RaysY = 0;       ///< RaysX a multiple of every vector width
  float X0 = 0, Y0 = 0, Z0 = 0, Spacing = 0; ///< the first ray's start, the grid's spacing
  float Dx = 0, Dy = 0, Dz = 0;              ///< one step (0.5 voxel)
  int Steps = 0;
  float Light[3] = { 0, 0, 1 }; ///< unit direction, for the diffuse term
};
} // namespace vgceiling
#endif

HWY_BEFORE_NAMESPACE();
namespace vgceiling
{
namespace HWY_NAMESPACE
{
namespace hn = hwy::HWY_NAMESPACE;

/// The table's colour at entries e0 and e1 lerped by w, into c (R, G, B, opacity). With two
/// or more lanes a lane's (R, G) and (B, opacity) are each one 64-bit gather from the entries
/// stored together, half the elements of gathering the four channels one by one (Highway's
/// one-lane SCALAR target does the latter).
template <class DF, class VI, class VF>
HWY_INLINE void Lookup(const Scene& s, VI e0, VI e1, VF w, VF c[4])
{
  const DF df;
  auto lerp = [](VF a, VF b, VF t)
  {
    return hn::MulAdd(t, hn::Sub(b, a), a);
  };
#if HWY_TARGET == HWY_SCALAR
  for (int k = 0; k < 4; ++k)
  {
    c[k] = lerp(hn::GatherIndex(df, s.Table[k], e0), hn::GatherIndex(df, s.Table[k], e1), w);
  }
#else
  const hn::Repartition<double, DF> dd;         // half as many lanes, each a float pair
  const hn::Repartition<std::int64_t, DF> di64; // their indices
  const auto* pairs = reinterpret_cast<const double*>(s.Entries);
  // Pair k (0: R, G; 1: B, opacity) of the entries `e`, as two float vectors.
  auto channels = [&](VI e, int k, VF& first, VF& second)
  {
    const auto index = [&](auto half)
    {
      return hn::Add(hn::ShiftLeft<1>(hn::PromoteTo(di64, half)), hn::Set(di64, k));
    };
    const VF lo = hn::BitCast(df, hn::GatherIndex(dd, pairs, index(hn::LowerHalf(e))));
    const VF hi = hn::BitCast(
      df, hn::GatherIndex(dd, pairs, index(hn::UpperHalf(hn::Half<hn::DFromV<VI>>(), e))));
    first = hn::ConcatEven(df, hi, lo);
    second = hn::ConcatOdd(df, hi, lo);
  };
  VF a[4], b[4];
  channels(e0, 0, a[0], a[1]);
  channels(e0, 1, a[2], a[3]);
  channels(e1, 0, b[0], b[1]);
  channels(e1, 1, b[2], b[3]);
  for (int k = 0; k < 4; ++k)
  {
    c[k] = lerp(a[k], b[k], w);
  }
#endif
}

/// Rays in lanes: each vector holds Lanes(df) neighbouring rays of a row, all stepping in
/// lockstep. Voxels are read four bytes at a time (a 32-bit gather at a byte offset): the row's
/// voxels x - 1 … x + 2 in one load, so 4 loads give a cell's 8 corners (and the x-neighbours
/// the gradient needs), 12 loads a shaded sample's 32 voxels.
double RunRays(const Scene& s, int work)
{
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  using VF = hn::Vec<decltype(df)>;
  using VI = hn::Vec<decltype(di)>;
  const std::size_t lanes = hn::Lanes(df);
  const auto* words = reinterpret_cast<const std::int32_t*>(s.Voxels);
  const VI byteMask = hn::Set(di, 0xFF);
  const VI rowY = hn::Set(di, s.N), rowZ = hn::Set(di, s.N * s.N);
  const VF one = hn::Set(df, 1.0f), half = hn::Set(df, 0.5f);
  const VF lightX = hn::Set(df, s.Light[0]), lightY = hn::Set(df, s.Light[1]);
  const VF lightZ = hn::Set(df, s.Light[2]);
  const VF ambient = hn::Set(df, 0.2f), diffuse = hn::Set(df, 0.8f);
  // Byte k of a 4-byte word, as a float (x86 is little-endian: byte 0 is the lowest address).
  auto byteAt = [&](VI word, int k) -> VF
  {
    VI b = word;
    if (k == 1)
    {
      b = hn::ShiftRight<8>(word);
    }
    else if (k == 2)
    {
      b = hn::ShiftRight<16>(word);
    }
    else if (k == 3)
    {
      b = hn::ShiftRight<24>(word);
    }
    return hn::ConvertTo(df, hn::And(b, byteMask));
  };
  auto lerp = [](VF a, VF b, VF w)
  {
    return hn::MulAdd(w, hn::Sub(b, a), a);
  };
  const VI zero = hn::Zero(di);
  const bool shaded = work == 2;
  const VF stepX = hn::Set(df, s.Dx), stepY = hn::Set(df, s.Dy), stepZ = hn::Set(df, s.Dz);
  double checksum = 0;
  alignas(64) float out[64];
  for (int ry = 0; ry < s.RaysY; ++ry)
  {
    for (int rx = 0; rx < s.RaysX; rx += static_cast<int>(lanes))
    {
      VF px =
        hn::MulAdd(hn::Iota(df, static_cast<float>(rx)), hn::Set(df, s.Spacing), hn::Set(df, s.X0));
      VF py = hn::Set(df, s.Y0 + ry * s.Spacing);
      VF pz = hn::Set(df, s.Z0);
      VF accR = hn::Zero(df), accG = hn::Zero(df), accB = hn::Zero(df), accA = hn::Zero(df);
      for (int step = 0; step < s.Steps; ++step)
      {
        const VI ix = hn::ConvertTo(di, px), iy = hn::ConvertTo(di, py), iz = hn::ConvertTo(di, pz);
        const VF fx = hn::Sub(px, hn::ConvertTo(df, ix));
        const VF fy = hn::Sub(py, hn::ConvertTo(df, iy));
        const VF fz = hn::Sub(pz, hn::ConvertTo(df, iz));
        // Byte offset of voxel (x - 1, y, z): its word holds x - 1 … x + 2.
        const VI base =
          hn::Sub(hn::Add(ix, hn::Add(hn::Mul(iy, rowY), hn::Mul(iz, rowZ))), hn::Set(di, 1));
        // The x-lerp of the row `offset` bytes from (x - 1, y, z) (its bytes 1, 2), and with
        // `minus` also the lerps of bytes 0, 1 and 2, 3 into *minus and *plus (the row's values
        // at x - 1 and x + 1, for the gradient).
        auto row = [&](VI offset, VF* minus, VF* plus) -> VF
        {
          const VI w = hn::GatherOffset(di, words, hn::Add(base, offset));
          const VF v1 = byteAt(w, 1), v2 = byteAt(w, 2);
          if (minus)
          {
            const VF v0 = byteAt(w, 0), v3 = byteAt(w, 3);
            *minus = lerp(v0, v1, fx);
            *plus = lerp(v2, v3, fx);
          }
          return lerp(v1, v2, fx);
        };
        VF m00 = hn::Zero(df), p00 = m00, m10 = m00, p10 = m00, m01 = m00, p01 = m00, m11 = m00,
           p11 = m00;
        const VF r00 = row(zero, shaded ? &m00 : nullptr, &p00);
        const VF r10 = row(rowY, shaded ? &m10 : nullptr, &p10);
        const VF r01 = row(rowZ, shaded ? &m01 : nullptr, &p01);
        const VF r11 = row(hn::Add(rowY, rowZ), shaded ? &m11 : nullptr, &p11);
        const VF value = lerp(lerp(r00, r10, fy), lerp(r01, r11, fy), fz);
        if (work == 0)
        {
          accA = hn::Max(accA, value);
        }
        else
        {
          // The table: entries e0 and e0 + 1 about the scalar, lerped by its fraction.
          const VI e0 = hn::ConvertTo(di, value);
          const VF w = hn::Sub(value, hn::ConvertTo(df, e0));
          const VI e1 = hn::Add(e0, hn::Set(di, 1));
          VF c[4];
          Lookup<decltype(df)>(s, e0, e1, w, c);
          if (shaded)
          {
            // Central differences in index units: x from the rows' outer bytes, y and z from
            // the rows beyond (y - 1, y + 2 and z - 1, z + 2).
            VF unused0, unused1;
            const VF ym0 = row(hn::Sub(zero, rowY), nullptr, &unused0);
            const VF ym1 = row(hn::Sub(rowZ, rowY), nullptr, &unused0);
            const VF yp0 = row(hn::Add(rowY, rowY), nullptr, &unused0);
            const VF yp1 = row(hn::Add(hn::Add(rowY, rowY), rowZ), nullptr, &unused1);
            const VF zm0 = row(hn::Sub(zero, rowZ), nullptr, &unused0);
            const VF zm1 = row(hn::Sub(rowY, rowZ), nullptr, &unused0);
            const VF zp0 = row(hn::Add(rowZ, rowZ), nullptr, &unused0);
            const VF zp1 = row(hn::Add(hn::Add(rowZ, rowZ), rowY), nullptr, &unused1);
            const VF gx = hn::Mul(half,
              hn::Sub(lerp(lerp(p00, p10, fy), lerp(p01, p11, fy), fz),
                lerp(lerp(m00, m10, fy), lerp(m01, m11, fy), fz)));
            const VF gy = hn::Mul(half,
              hn::Sub(lerp(lerp(r10, yp0, fy), lerp(r11, yp1, fy), fz),
                lerp(lerp(ym0, r00, fy), lerp(ym1, r01, fy), fz)));
            const VF gz = hn::Mul(half,
              hn::Sub(lerp(lerp(r01, r11, fy), lerp(zp0, zp1, fy), fz),
                lerp(lerp(zm0, zm1, fy), lerp(r00, r10, fy), fz)));
            const VF length2 = hn::MulAdd(gx, gx, hn::MulAdd(gy, gy, hn::Mul(gz, gz)));
            const VF inverse = hn::Div(one, hn::Sqrt(hn::Add(length2, hn::Set(df, 1e-12f))));
            const VF cosine = hn::Abs(hn::Mul(
              inverse, hn::MulAdd(gx, lightX, hn::MulAdd(gy, lightY, hn::Mul(gz, lightZ)))));
            const VF shade = hn::MulAdd(diffuse, cosine, ambient);
            for (int k = 0; k < 3; ++k)
            {
              c[k] = hn::Mul(c[k], shade);
            }
          }
          // Front to back: premultiplied colour under what the ray holds.
          const VF t = hn::Mul(hn::Sub(one, accA), c[3]);
          accR = hn::MulAdd(t, c[0], accR);
          accG = hn::MulAdd(t, c[1], accG);
          accB = hn::MulAdd(t, c[2], accB);
          accA = hn::Add(accA, t);
        }
        px = hn::Add(px, stepX);
        py = hn::Add(py, stepY);
        pz = hn::Add(pz, stepZ);
      }
      hn::Store(hn::Add(hn::Add(accR, accG), hn::Add(accB, accA)), df, out);
      for (std::size_t l = 0; l < lanes; ++l)
      {
        checksum += out[l];
      }
    }
  }
  return checksum;
}

int LaneCount()
{
  return static_cast<int>(hn::Lanes(hn::ScalableTag<float>()));
}
} // namespace HWY_NAMESPACE
} // namespace vgceiling
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "vgCeiling.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace vgceiling
{
HWY_EXPORT(RunRays);
HWY_EXPORT(LaneCount);

namespace
{
/// The same work, one ray at a time in plain C++ (what the compiler makes of it for baseline
/// x86-64, which has SSE2 but no gathers).
double RunScalar(const Scene& s, int work)
{
  const std::uint8_t* v = s.Voxels;
  const std::int64_t ny = s.N, nz = static_cast<std::int64_t>(s.N) * s.N;
  auto lerp = [](float a, float b, float w)
  {
    return a + w * (b - a);
  };
  double checksum = 0;
  for (int ry = 0; ry < s.RaysY; ++ry)
  {
    for (int rx = 0; rx < s.RaysX; ++rx)
    {
      float px = s.X0 + rx * s.Spacing, py = s.Y0 + ry * s.Spacing, pz = s.Z0;
      float acc[4] = { 0, 0, 0, 0 };
      for (int step = 0; step < s.Steps; ++step)
      {
        const int ix = static_cast<int>(px), iy = static_cast<int>(py), iz = static_cast<int>(pz);
        const float fx = px - ix, fy = py - iy, fz = pz - iz;
        const std::uint8_t* c = v + ix + ny * iy + nz * iz;
        // The x-lerp of the row at offset o, and its values at x - 1 and x + 1.
        auto row = [&](std::int64_t o)
        {
          return lerp(c[o], c[o + 1], fx);
        };
        const float r00 = row(0), r10 = row(ny), r01 = row(nz), r11 = row(ny + nz);
        const float value = lerp(lerp(r00, r10, fy), lerp(r01, r11, fy), fz);
        if (work == 0)
        {
          acc[3] = std::max(acc[3], value);
        }
        else
        {
          const int e0 = static_cast<int>(value);
          const float w = value - e0;
          float col[4];
          for (int k = 0; k < 4; ++k)
          {
            col[k] = lerp(s.Table[k][e0], s.Table[k][e0 + 1], w);
          }
          if (work == 2)
          {
            auto outer = [&](std::int64_t o, int d)
            {
              return lerp(c[o + d], c[o + d + 1], fx);
            };
            const float gx = 0.5f *
              (lerp(lerp(outer(0, 1), outer(ny, 1), fy), lerp(outer(nz, 1), outer(ny + nz, 1), fy),
                 fz) -
                lerp(lerp(outer(0, -1), outer(ny, -1), fy),
                  lerp(outer(nz, -1), outer(ny + nz, -1), fy), fz));
            const float gy = 0.5f *
              (lerp(lerp(r10, row(2 * ny), fy), lerp(r11, row(2 * ny + nz), fy), fz) -
                lerp(lerp(row(-ny), r00, fy), lerp(row(nz - ny), r01, fy), fz));
            const float gz = 0.5f *
              (lerp(lerp(r01, r11, fy), lerp(row(2 * nz), row(2 * nz + ny), fy), fz) -
                lerp(lerp(row(-nz), row(ny - nz), fy), lerp(r00, r10, fy), fz));
            const float inverse = 1.0f / std::sqrt(gx * gx + gy * gy + gz * gz + 1e-12f);
            const float cosine =
              std::abs(inverse * (gx * s.Light[0] + gy * s.Light[1] + gz * s.Light[2]));
            const float shade = 0.2f + 0.8f * cosine;
            for (int k = 0; k < 3; ++k)
            {
              col[k] *= shade;
            }
          }
          const float t = (1 - acc[3]) * col[3];
          for (int k = 0; k < 3; ++k)
          {
            acc[k] += t * col[k];
          }
          acc[3] += t;
        }
        px += s.Dx;
        py += s.Dy;
        pz += s.Dz;
      }
      checksum += acc[0] + acc[1] + acc[2] + acc[3];
    }
  }
  return checksum;
}

/// An n³ volume of smooth structure and some noise, and a table with a soft opacity ramp (no
/// ray saturates: the loops never terminate early anyway).
struct Volume
{
  std::vector<std::uint8_t> Voxels;
  std::vector<float> Table[4];
  std::vector<float> Entries;
  Scene Rays;
};

void MakeVolume(std::int32_t n, int raysPerAxis, Volume& out)
{
  out.Voxels.assign(static_cast<std::size_t>(n) * n * n + 4, 0);
  std::uint32_t noise = 12345;
  for (std::int64_t z = 0; z < n; ++z)
  {
    for (std::int64_t y = 0; y < n; ++y)
    {
      for (std::int64_t x = 0; x < n; ++x)
      {
        noise = noise * 1664525u + 1013904223u;
        const double smooth = 127.5 *
          (1 +
            std::sin(0.21 * x) * std::cos(0.17 * y) *
              std::sin(0.13 * z + 0.5 * std::sin(0.05 * x)));
        out.Voxels[static_cast<std::size_t>(x + n * (y + n * z))] = static_cast<std::uint8_t>(
          std::min(255.0, std::max(0.0, smooth + static_cast<double>(noise >> 28) - 8)));
      }
    }
  }
  for (int k = 0; k < 4; ++k)
  {
    out.Table[k].resize(257);
    for (int e = 0; e < 257; ++e)
    {
      const double s = std::min(e, 255) / 255.0;
      out.Table[k][e] = static_cast<float>(k == 3 ? 0.02 * s * s : (k + 1) * s / 3.0);
    }
  }
  Scene& s = out.Rays;
  s.Voxels = out.Voxels.data();
  s.N = n;
  for (int k = 0; k < 4; ++k)
  {
    s.Table[k] = out.Table[k].data();
  }
  out.Entries.resize(4 * 257);
  for (int e = 0; e < 257; ++e)
  {
    for (int k = 0; k < 4; ++k)
    {
      out.Entries[4 * e + k] = out.Table[k][e];
    }
  }
  s.Entries = out.Entries.data();
  // Direction (0.15, 0.1, 1), normalised, half a voxel a step; from z = 1 to below n - 3, and
  // x, y kept in [1, n - 3) over the whole ray: every sample's 4 × 4 × 4 neighbourhood exists.
  const double norm = std::sqrt(0.15 * 0.15 + 0.1 * 0.1 + 1.0);
  s.Dx = static_cast<float>(0.5 * 0.15 / norm);
  s.Dy = static_cast<float>(0.5 * 0.1 / norm);
  s.Dz = static_cast<float>(0.5 / norm);
  s.Z0 = 1.0f;
  s.Steps = static_cast<int>((n - 4.01 - s.Z0) / s.Dz);
  const double room = n - 4.01 - 1.0 - s.Steps * s.Dx; // the narrower (x) axis's free width
  s.RaysX = s.RaysY = raysPerAxis;
  s.Spacing = static_cast<float>(room / raysPerAxis);
  s.X0 = s.Y0 = 1.0f;
}

double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// Runs `run` until `seconds` have passed (at least twice, the first a warm-up); the checksum is
/// the timed runs' mean (every run computes the same).
template <typename Run>
Result Time(const Scene& scene, Work work, Source source, double seconds, Run run)
{
  Result r;
  r.What = work;
  r.From = source;
  r.Size = scene.N;
  run(scene, static_cast<int>(work)); // warm-up: the volume and the table touched once
  const auto start = std::chrono::steady_clock::now();
  long long runs = 0;
  double sum = 0; // kept, so the timed runs cannot be optimised away
  do
  {
    sum += run(scene, static_cast<int>(work));
    ++runs;
  } while (Seconds(start) < seconds);
  r.Checksum = sum / static_cast<double>(runs);
  const double samples = static_cast<double>(runs) * scene.RaysX * scene.RaysY * scene.Steps;
  r.SamplesPerSecond = samples / Seconds(start);
  return r;
}
} // namespace

const char* Name(Work work)
{
  switch (work)
  {
    case Work::Trilinear:
      return "trilinear";
    case Work::Table:
      return "trilinear + table + composite";
    default:
      return "+ gradient + diffuse shading";
  }
}

const char* Name(Source source)
{
  return source == Source::Cache ? "cache" : "memory";
}

std::vector<Result> Measure(double seconds, bool brief)
{
  Volume small, large;
  MakeVolume(32, 32, small);
  MakeVolume(brief ? 128 : 320, brief ? 32 : 256, large);
  std::vector<Result> results;
  for (const Source source : { Source::Cache, Source::Memory })
  {
    const Scene& scene = source == Source::Cache ? small.Rays : large.Rays;
    for (const Work work : { Work::Trilinear, Work::Table, Work::Shaded })
    {
      Result scalar = Time(scene, work, source, seconds, RunScalar);
      scalar.Path = "C++";
      results.push_back(scalar);
      for (const std::int64_t target : hwy::SupportedAndGeneratedTargets())
      {
        hwy::SetSupportedTargetsForTest(target);
        Result vector = Time(scene, work, source, seconds,
          [](const Scene& s, int w) { return HWY_DYNAMIC_DISPATCH(RunRays)(s, w); });
        vector.Path = hwy::TargetName(target);
        vector.Lanes = HWY_DYNAMIC_DISPATCH(LaneCount)();
        results.push_back(vector);
      }
      hwy::SetSupportedTargetsForTest(0);
    }
  }
  return results;
}

double WorstChecksumDifference(const std::vector<Result>& results)
{
  double worst = 0;
  for (const Result& r : results)
  {
    for (const Result& c : results)
    {
      if (c.Path == "C++" && c.What == r.What && c.From == r.From)
      {
        const double scale = std::max(std::abs(c.Checksum), 1e-30);
        worst = std::max(worst, std::abs(r.Checksum - c.Checksum) / scale);
      }
    }
  }
  return worst;
}

double Best(const std::vector<Result>& results, Work work, Source source)
{
  double best = 0;
  for (const Result& r : results)
  {
    if (r.What == work && r.From == source)
    {
      best = std::max(best, r.SamplesPerSecond);
    }
  }
  return best;
}
} // namespace vgceiling
#endif
