/**
 * @file vgVolumeSampler.h
 * @brief Reconstruction of a one-component scalar volume at continuous index-space points:
 * nearest neighbour and trilinear, and central-difference gradients of the reconstruction.
 *
 * The volume is a raw x-fastest array of any arithmetic type, indexed with 64-bit integers;
 * its cells, weights and clamping are CellLattice's (vgTrilinear.h), its interpolation
 * Trilinear.
 */
#ifndef vgVolumeSampler_h
#define vgVolumeSampler_h

#include "vgTrilinear.h"
#include "vgTypes.h"

#include <array>
#include <cstdint>
#include <type_traits>

namespace vg
{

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

/**
 * Reads a one-component volume at continuous index-space points: the voxel values on
 * CellLattice's cells, loaded and interpolated.
 */
template <typename T>
class VolumeSampler : public CellLattice
{
public:
  VolumeSampler(const T* data, const std::int64_t dims[3])
    : CellLattice(dims, 1)
    , Data(data)
  {
  }

  /// The voxel nearest to p (ties round up).
  VG_ALWAYS_INLINE double Nearest(const Vec3& p) const
  {
    return static_cast<double>(this->Data[this->NearestOffset(p)]);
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
    return vg::Trilinear(cache.Corner, w);
  }

  /// Loads the cell around p into `cache` (corner k = dx + 2dy + 4dz, reused when unchanged)
  /// and returns p's weights in it, each in [0, 1]: what pre-classification interpolates with.
  VG_ALWAYS_INLINE void Cell(const Vec3& p, CellCache& cache, double w[3]) const
  {
    const std::int64_t base = this->CellBase(p, w);
    if (base != cache.Base)
    {
      this->CornersFrom(base, cache.Corner);
      cache.RangeValid = false;
      cache.Base = base;
    }
  }

  /**
   * Trilinear(p) without a cell cache: CornersAt interpolates the corners of the cell whose
   * first voxel is at `base` (CellBase, or CellIndex then CellWeights) with p's weights w. The
   * same weights, loads and arithmetic as Trilinear(p, cache) (so the same value, bit for bit),
   * but nothing is stored: in a loop that writes only its own locals the compiler can keep a
   * local copy's fields in registers instead of reloading them after every store into a cache
   * it cannot prove distinct from them. Between CellIndex and CellWeights a caller can decide
   * from the cell alone that the sample is not needed (its value is a convex combination of
   * the cell's corners) and skip the loads.
   */
  VG_ALWAYS_INLINE double CornersAt(std::int64_t base, const double w[3]) const
  {
    const T* v = this->Data + base;
    if constexpr (ExactIntegerDifferences)
    {
      // Trilinear's first lerps take c[2k + 1] - c[2k], the exact difference of two integers;
      // here it is taken in 64-bit integers and converted once (exact as well), so the value
      // is Trilinear's bit for bit with 4 floating-point subtractions fewer.
      double c[4], d[4];
      for (int k = 0; k < 4; ++k)
      {
        const T a = v[this->CornerOffset[2 * k]];
        c[k] = ExactValue(a);
        d[k] = ExactDifference(v[this->CornerOffset[2 * k + 1]], a);
      }
      return TrilinearRows(
        c[0] + w[0] * d[0], c[1] + w[0] * d[1], c[2] + w[0] * d[2], c[3] + w[0] * d[3], w);
    }
    double c[8];
    for (int k = 0; k < 8; ++k)
    {
      c[k] = static_cast<double>(v[this->CornerOffset[k]]);
    }
    return vg::Trilinear(c, w);
  }

  /// The eight corners of the cell whose first voxel has linear index `base`, as Cell loads
  /// them.
  VG_ALWAYS_INLINE void CornersFrom(std::int64_t base, double c[8]) const
  {
    const T* v = this->Data + base;
    for (int k = 0; k < 8; ++k)
    {
      c[k] = static_cast<double>(v[this->CornerOffset[k]]);
    }
  }

  VG_ALWAYS_INLINE double Sample(const Vec3& p, bool linear) const
  {
    return linear ? this->Trilinear(p) : this->Nearest(p);
  }
  VG_ALWAYS_INLINE double Sample(const Vec3& p, bool linear, CellCache& cache) const
  {
    return linear ? this->Trilinear(p, cache) : this->Nearest(p);
  }

  /// Gradient of the reconstructed field in index units: vg::CentralDifferences of the
  /// trilinear or nearest reconstruction (`centre` is its value at p).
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
    return CentralDifferences(
      p, this->Last, centre, [this, linear](const Vec3& q) { return this->Sample(q, linear); });
  }

private:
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
    g[0] = 0.5 * vg::Trilinear(this->AxisDifferences<0>(v, own).data(), w);
    g[1] = 0.5 * vg::Trilinear(this->AxisDifferences<1>(v, own).data(), w);
    g[2] = 0.5 * vg::Trilinear(this->AxisDifferences<2>(v, own).data(), w);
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
};

} // namespace vg

#endif
