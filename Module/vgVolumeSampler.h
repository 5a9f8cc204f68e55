/**
 * @file vgVolumeSampler.h
 * @brief Reconstruction of a one-component scalar volume at continuous index-space points:
 * nearest neighbour and trilinear, and central-difference gradients of the reconstruction.
 *
 * The volume is a raw x-fastest array of any arithmetic type, indexed with 64-bit integers.
 * Index space puts voxel (i, j, k) at the point (i, j, k); the volume occupies [0, dims - 1]³.
 * Points are clamped into that box, so a point a few ulps outside it (rounding of a ray's
 * entry) reads the border voxels instead of memory outside the array.
 */
#ifndef vgVolumeSampler_h
#define vgVolumeSampler_h

#include "vgTypes.h"

#include <cstdint>

namespace vg
{

/// Integer part of x clamped to [0, last]: truncation equals floor for x >= 0, and x < 0 clamps
/// to 0 anyway, so no call to floor() (a libm call on baseline x86-64) is needed.
inline std::int64_t ClampedCell(double x, std::int64_t last)
{
  if (!(x > 0.0))
  {
    return 0;
  }
  const std::int64_t i = static_cast<std::int64_t>(x);
  return i < last ? i : last;
}

template <typename T>
class VolumeSampler
{
public:
  VolumeSampler(const T* data, const std::int64_t dims[3])
    : Data(data)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Dims[a] = dims[a];
      this->Last[a] = dims[a] - 1;
      // Trilinear cells start at [0, dims - 2]; a one-voxel axis has no cell, only its layer.
      this->LastCell[a] = dims[a] > 1 ? dims[a] - 2 : 0;
    }
    this->Stride[0] = 1;
    this->Stride[1] = dims[0];
    this->Stride[2] = dims[0] * dims[1];
  }

  const T* GetData() const { return this->Data; }
  const std::int64_t* GetDims() const { return this->Dims; }

  double Voxel(std::int64_t i, std::int64_t j, std::int64_t k) const
  {
    return static_cast<double>(this->Data[i + this->Stride[1] * j + this->Stride[2] * k]);
  }

  /// The voxel nearest to p (ties round up).
  double Nearest(const Vec3& p) const
  {
    std::int64_t index = 0;
    for (int a = 0; a < 3; ++a)
    {
      index += ClampedCell(p[a] + 0.5, this->Last[a]) * this->Stride[a];
    }
    return static_cast<double>(this->Data[index]);
  }

  /// Trilinear interpolation of the 8 voxels around p. Exact for fields linear in each axis.
  double Trilinear(const Vec3& p) const
  {
    std::int64_t base = 0;
    double w[3];
    std::int64_t step[3];
    for (int a = 0; a < 3; ++a)
    {
      const std::int64_t i = ClampedCell(p[a], this->LastCell[a]);
      if (this->Last[a] == 0)
      {
        w[a] = 0.0;
        step[a] = 0;
      }
      else
      {
        const double f = p[a] - static_cast<double>(i);
        w[a] = f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f);
        step[a] = this->Stride[a];
      }
      base += i * this->Stride[a];
    }
    const T* v = this->Data + base;
    const double c000 = v[0], c100 = v[step[0]];
    const double c010 = v[step[1]], c110 = v[step[0] + step[1]];
    const double c001 = v[step[2]], c101 = v[step[0] + step[2]];
    const double c011 = v[step[1] + step[2]], c111 = v[step[0] + step[1] + step[2]];
    const double c00 = c000 + w[0] * (c100 - c000);
    const double c10 = c010 + w[0] * (c110 - c010);
    const double c01 = c001 + w[0] * (c101 - c001);
    const double c11 = c011 + w[0] * (c111 - c011);
    const double c0 = c00 + w[1] * (c10 - c00);
    const double c1 = c01 + w[1] * (c11 - c01);
    return c0 + w[2] * (c1 - c0);
  }

  double Sample(const Vec3& p, bool linear) const
  {
    return linear ? this->Trilinear(p) : this->Nearest(p);
  }

  /**
   * Gradient of the reconstructed field in index units (per voxel step) by central differences
   * (f(p + e_a) - f(p - e_a)) / 2 along each index axis, one-sided (f(p + e_a) - f(p)) or
   * (f(p) - f(p - e_a)) where p ± e_a leaves the volume, 0 along a one-voxel axis. Central
   * differences of a trilinear field are exact for fields linear in each axis; their error is
   * O(h²) in the field's third derivative elsewhere.
   */
  Vec3 Gradient(const Vec3& p, bool linear, double centre) const
  {
    Vec3 g(0.0);
    for (int a = 0; a < 3; ++a)
    {
      if (this->Last[a] == 0)
      {
        continue;
      }
      Vec3 lo = p, hi = p;
      lo[a] -= 1.0;
      hi[a] += 1.0;
      const bool hasLo = lo[a] >= 0.0;
      const bool hasHi = hi[a] <= static_cast<double>(this->Last[a]);
      const double fLo = hasLo ? this->Sample(lo, linear) : centre;
      const double fHi = hasHi ? this->Sample(hi, linear) : centre;
      g[a] = (hasLo && hasHi) ? 0.5 * (fHi - fLo) : (fHi - fLo);
    }
    return g;
  }

private:
  const T* Data;
  std::int64_t Dims[3];
  std::int64_t Last[3];
  std::int64_t LastCell[3];
  std::int64_t Stride[3];
};

} // namespace vg

#endif
