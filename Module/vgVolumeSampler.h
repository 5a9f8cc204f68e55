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

#include <array>
#include <cstdint>
#include <type_traits>

namespace vg
{

/// Integer part of x clamped to [0, last]: truncation equals floor for x >= 0, and x < 0 clamps
/// to 0 anyway, so no call to floor() (a libm call on baseline x86-64) is needed.
VG_ALWAYS_INLINE std::int64_t ClampedCell(double x, std::int64_t last)
{
  if (!(x > 0.0))
  {
    return 0;
  }
  const std::int64_t i = static_cast<std::int64_t>(x);
  return i < last ? i : last;
}

/// -255 … 255 as doubles (entry 255 + d holds d): a byte voxel, or the difference of two, is
/// converted by one load from this table instead of an integer-to-double conversion (two
/// micro-operations, on the port the loop's shuffles also use); the values are exact, so the
/// result is the conversion's bit for bit.
constexpr std::array<double, 511> MakeByteDifferences()
{
  std::array<double, 511> t{};
  for (int i = 0; i < 511; ++i)
  {
    t[static_cast<std::size_t>(i)] = static_cast<double>(i - 255);
  }
  return t;
}
// Internal linkage (a namespace-scope constexpr variable, not inline), on purpose: an inline
// variable would be one STB_GNU_UNIQUE symbol across the shared libraries that include this
// header, which keeps them from unloading and broke the ParaView plugin's teardown under X.
constexpr std::array<double, 511> ByteDifferences = MakeByteDifferences();

/// The eight corner values of the last trilinear cell a ray read: consecutive samples less than
/// a voxel apart often fall in the same cell, and then reuse them instead of reloading.
struct CellCache
{
  std::int64_t Base = -1;
  double Corner[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };
  /// Range of the corners, which bounds every trilinear value in the cell: computed on demand
  /// (UpdateRange), only by the modes that use it.
  double Min = 0, Max = 0;
  bool RangeValid = false;

  void UpdateRange()
  {
    if (this->RangeValid)
    {
      return;
    }
    double lo = this->Corner[0], hi = lo;
    for (int c = 1; c < 8; ++c)
    {
      lo = this->Corner[c] < lo ? this->Corner[c] : lo;
      hi = this->Corner[c] > hi ? this->Corner[c] : hi;
    }
    this->Min = lo;
    this->Max = hi;
    this->RangeValid = true;
  }
};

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
    // Corner c = x + 2y + 4z of a cell, as an offset from its first voxel.
    for (int c = 0; c < 8; ++c)
    {
      this->CornerOffset[c] = 0;
      for (int a = 0; a < 3; ++a)
      {
        if ((c >> a) & 1)
        {
          this->CornerOffset[c] += this->Last[a] == 0 ? 0 : this->Stride[a];
        }
      }
    }
  }

  const T* GetData() const
  {
    return this->Data;
  }
  const std::int64_t* GetDims() const
  {
    return this->Dims;
  }

  double Voxel(std::int64_t i, std::int64_t j, std::int64_t k) const
  {
    return static_cast<double>(this->Data[i + this->Stride[1] * j + this->Stride[2] * k]);
  }

  /// The voxel nearest to p (ties round up).
  VG_ALWAYS_INLINE double Nearest(const Vec3& p) const
  {
    std::int64_t index = 0;
    for (int a = 0; a < 3; ++a)
    {
      index += ClampedCell(p[a] + 0.5, this->Last[a]) * this->Stride[a];
    }
    return static_cast<double>(this->Data[index]);
  }

  /// Trilinear interpolation of the 8 voxels around p. Exact for fields linear in each axis.
  VG_ALWAYS_INLINE double Trilinear(const Vec3& p) const
  {
    CellCache cache;
    return this->Trilinear(p, cache);
  }

  /// As Trilinear(p), reusing the corners in `cache` when p lies in the same cell.
  VG_ALWAYS_INLINE double Trilinear(const Vec3& p, CellCache& cache) const
  {
    double w[3];
    this->Cell(p, cache, w);
    return Interpolate(cache.Corner, w);
  }

  /// Loads the cell around p into `cache` (corner k = dx + 2dy + 4dz, reused when unchanged)
  /// and returns p's weights in it, each in [0, 1]: what pre-classification interpolates with.
  VG_ALWAYS_INLINE void Cell(const Vec3& p, CellCache& cache, double w[3]) const
  {
    const std::int64_t base = this->CellBase(p, w);
    if (base != cache.Base)
    {
      const T* v = this->Data + base;
      for (int c = 0; c < 8; ++c)
      {
        cache.Corner[c] = static_cast<double>(v[this->CornerOffset[c]]);
      }
      cache.RangeValid = false;
      cache.Base = base;
    }
  }

  /**
   * Trilinear(p) without a cell cache, in two steps: CellOf finds the cell of (x, y, z) (its
   * first voxel per axis, each in [0, LastCell]), p's weights in it and the cell's offset;
   * CornersAt interpolates the cell's 8 corners. The same weights, loads and arithmetic as
   * Trilinear (so the same value, bit for bit), but nothing is stored: in a loop that writes
   * only its own locals the compiler can keep a local copy's fields in registers instead of
   * reloading them after every store into a cache it cannot prove distinct from them. Between
   * the two steps a caller can decide from the cell alone that the sample is not needed (its
   * value is a convex combination of the cell's corners) and skip the loads.
   */
  VG_ALWAYS_INLINE std::int64_t CellOf(
    double x, double y, double z, double w[3], std::int64_t cell[3]) const
  {
    const double p[3] = { x, y, z };
    return this->CellBase(p, w, cell);
  }
  VG_ALWAYS_INLINE double CornersAt(std::int64_t base, const double w[3]) const
  {
    const T* v = this->Data + base;
    if constexpr (ExactIntegerDifferences)
    {
      // Interpolate's first lerps take c[2k + 1] - c[2k], the exact difference of two integers;
      // here it is taken in 64-bit integers and converted once (exact as well), so the value
      // is Interpolate's bit for bit with 4 floating-point subtractions fewer.
      double c[4], d[4];
      for (int k = 0; k < 4; ++k)
      {
        const T a = v[this->CornerOffset[2 * k]];
        c[k] = ExactValue(a);
        d[k] = ExactDifference(v[this->CornerOffset[2 * k + 1]], a);
      }
      return InterpolateRows(
        c[0] + w[0] * d[0], c[1] + w[0] * d[1], c[2] + w[0] * d[2], c[3] + w[0] * d[3], w);
    }
    double c[8];
    for (int k = 0; k < 8; ++k)
    {
      c[k] = static_cast<double>(v[this->CornerOffset[k]]);
    }
    return Interpolate(c, w);
  }

  /**
   * CellOf in two steps, for a caller that can decide from the cell alone that it does not
   * need the sample: CellIndex finds p's cell (its first voxel per axis, each in [0, LastCell]),
   * CellWeights p's weights in it and the cell's offset. Together they are CellOf, bit for bit.
   */
  template <class P>
  VG_ALWAYS_INLINE void CellIndex(const P& p, std::int64_t cell[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      cell[a] = ClampedCell(p[a], this->LastCell[a]);
    }
  }
  template <class P>
  VG_ALWAYS_INLINE std::int64_t CellWeights(
    const P& p, const std::int64_t cell[3], double w[3]) const
  {
    std::int64_t base = 0;
    for (int a = 0; a < 3; ++a)
    {
      const double f = p[a] - static_cast<double>(cell[a]);
      // A one-voxel axis (Last 0) has no cell: its weight is 0 and its step 0 (CornerStep).
      w[a] = this->Last[a] == 0 ? 0.0 : (f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f));
      base += cell[a] * this->Stride[a];
    }
    return base;
  }

  const std::int64_t* GetLast() const
  {
    return this->Last;
  }
  /// The first voxel index of the last trilinear cell along each axis (0 on a one-voxel axis).
  const std::int64_t* GetLastCell() const
  {
    return this->LastCell;
  }

  /// The eight corners of trilinear cell `cell` (each index in [0, LastCell]), corner
  /// k = dx + 2dy + 4dz, as Cell loads them.
  VG_ALWAYS_INLINE void CellCorners(const std::int64_t cell[3], double c[8]) const
  {
    const T* v = this->Data + cell[0] * this->Stride[0] + cell[1] * this->Stride[1] +
      cell[2] * this->Stride[2];
    for (int k = 0; k < 8; ++k)
    {
      c[k] = static_cast<double>(v[this->CornerOffset[k]]);
    }
  }

  /// The eight corners of the cell whose first voxel has linear index `base` (as CellCorners).
  VG_ALWAYS_INLINE void CornersFrom(std::int64_t base, double c[8]) const
  {
    const T* v = this->Data + base;
    for (int k = 0; k < 8; ++k)
    {
      c[k] = static_cast<double>(v[this->CornerOffset[k]]);
    }
  }
  /// Linear-index step between neighbouring voxels along each axis.
  const std::int64_t* GetStride() const
  {
    return this->Stride;
  }

  /// Trilinear interpolation of corners c (corner k = dx + 2dy + 4dz) at weights w in [0, 1].
  VG_ALWAYS_INLINE static double Interpolate(const double c[8], const double w[3])
  {
    const double c00 = c[0] + w[0] * (c[1] - c[0]);
    const double c10 = c[2] + w[0] * (c[3] - c[2]);
    const double c01 = c[4] + w[0] * (c[5] - c[4]);
    const double c11 = c[6] + w[0] * (c[7] - c[6]);
    return InterpolateRows(c00, c10, c01, c11, w);
  }

  /// Interpolate's lerps along y and then z, from its four rows already interpolated along x
  /// (row dy + 2dz at weight w[0]).
  VG_ALWAYS_INLINE static double InterpolateRows(
    double c00, double c10, double c01, double c11, const double w[3])
  {
    const double c0 = c00 + w[1] * (c10 - c00);
    const double c1 = c01 + w[1] * (c11 - c01);
    return c0 + w[2] * (c1 - c0);
  }

  VG_ALWAYS_INLINE double Sample(const Vec3& p, bool linear) const
  {
    return linear ? this->Trilinear(p) : this->Nearest(p);
  }
  VG_ALWAYS_INLINE double Sample(const Vec3& p, bool linear, CellCache& cache) const
  {
    return linear ? this->Trilinear(p, cache) : this->Nearest(p);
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
    if (linear)
    {
      Vec3 g;
      if (this->InteriorGradient(p, g))
      {
        return g;
      }
    }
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
  /// The linear index of the first voxel of p's trilinear cell, and p's weights in it, each in
  /// [0, 1] (P: anything indexable by axis, a Vec3 or a double[3]).
  template <class P>
  VG_ALWAYS_INLINE std::int64_t CellBase(const P& p, double w[3]) const
  {
    std::int64_t cell[3];
    return this->CellBase(p, w, cell);
  }

  /// As CellBase(p, w), also returning the cell's first voxel per axis.
  template <class P>
  VG_ALWAYS_INLINE std::int64_t CellBase(const P& p, double w[3], std::int64_t cell[3]) const
  {
    this->CellIndex(p, cell);
    return this->CellWeights(p, cell, w);
  }

  /**
   * The same central differences (up to rounding), for a trilinear sample at least one cell
   * away from every face: p ± e_a then lies in the neighbouring cell with the same weights,
   * which shares a face (4 voxels) with p's own cell, so each of the 6 neighbour samples loads
   * 4 voxels, not 8, and each axis's pair is one interpolation of corner differences.
   * Returns false near the faces (the general path handles them).
   */
  bool InteriorGradient(const Vec3& p, Vec3& g) const
  {
    std::int64_t cell[3];
    double w[3];
    std::int64_t base = 0;
    for (int a = 0; a < 3; ++a)
    {
      if (!(p[a] >= 1.0) || !(p[a] + 2.0 <= static_cast<double>(this->Last[a])))
      {
        return false;
      }
      cell[a] = static_cast<std::int64_t>(p[a]);
      w[a] = p[a] - static_cast<double>(cell[a]);
      base += cell[a] * this->Stride[a];
    }
    const T* v = this->Data + base;
    double own[8];
    if constexpr (!ExactIntegerDifferences)
    {
      for (int c = 0; c < 8; ++c)
      {
        own[c] = static_cast<double>(v[this->CornerOffset[c]]);
      }
    }
    // Interpolation is linear in the corners, so the difference of the two neighbour samples
    // is the interpolation of their corners' differences: one interpolation instead of two
    // (the same value up to the rounding of 7 lerps). The three axes are written out
    // (AxisDifferences<A>, a compile-time axis) so that their independent chains of loads and
    // lerps interleave, which a loop over the axes would keep apart.
    g[0] = 0.5 * Interpolate(this->AxisDifferences<0>(v, own).data(), w);
    g[1] = 0.5 * Interpolate(this->AxisDifferences<1>(v, own).data(), w);
    g[2] = 0.5 * Interpolate(this->AxisDifferences<2>(v, own).data(), w);
    return true;
  }

  /// The 8 corner differences of InteriorGradient along axis A: for each corner c of the cell,
  /// the voxel at c + e_A minus the voxel at c - e_A (one of the two is a corner of the cell
  /// itself, already in `own`).
  template <int A>
  VG_ALWAYS_INLINE std::array<double, 8> AxisDifferences(const T* v, const double own[8]) const
  {
    constexpr int bit = 1 << A;
    const std::int64_t step = this->Stride[A];
    std::array<double, 8> difference;
    if constexpr (ExactIntegerDifferences)
    {
      // The difference of two voxels taken in 64-bit integers and converted once: both
      // conversions to double and their difference are exact for these types (|difference| <
      // 2^33), so this is the double subtraction below bit for bit, with one conversion per
      // difference instead of two and no floating-point subtraction (own is not loaded).
      (void)own;
      for (int c = 0; c < 8; ++c)
      {
        const std::int64_t offset = this->CornerOffset[c];
        difference[c] = ExactDifference(v[offset + step], v[offset - step]);
      }
      return difference;
    }
    for (int c = 0; c < 8; ++c)
    {
      const std::int64_t offset = this->CornerOffset[c & ~bit];
      difference[c] = (c & bit)
        ? static_cast<double>(v[offset + 2 * step]) - own[c & ~bit] // new far face - near face
        : own[c | bit] - static_cast<double>(v[offset - step]);     // far face - new near face
    }
    return difference;
  }

  /// Integer voxels of at most 32 bits: their differences are exact in 64-bit integers and
  /// their conversion to double exact (AxisDifferences).
  static constexpr bool ExactIntegerDifferences = std::is_integral<T>::value && sizeof(T) <= 4;

  /// static_cast<double>(a), exact for these types; a table load for bytes (ByteDifferences).
  VG_ALWAYS_INLINE static double ExactValue(T a)
  {
    if constexpr (std::is_same<T, unsigned char>::value)
    {
      return ByteDifferences[255 + static_cast<std::size_t>(a)];
    }
    return static_cast<double>(a);
  }
  /// b - a as a double, exactly (ExactIntegerDifferences types): taken in 64-bit integers and
  /// converted once, or one table load for bytes.
  VG_ALWAYS_INLINE static double ExactDifference(T b, T a)
  {
    if constexpr (std::is_same<T, unsigned char>::value)
    {
      return ByteDifferences[static_cast<std::size_t>(
        255 + static_cast<int>(b) - static_cast<int>(a))];
    }
    return static_cast<double>(static_cast<std::int64_t>(b) - static_cast<std::int64_t>(a));
  }

  const T* Data;
  std::int64_t Dims[3];
  std::int64_t Last[3];
  std::int64_t LastCell[3];
  std::int64_t Stride[3];
  std::int64_t CornerOffset[8];
};

} // namespace vg

#endif
