/**
 * @file vgTrilinear.h
 * @brief The one trilinear cell lattice and the one trilinear interpolation every reconstruction
 * uses (the scalar sampler, the RGBA caster, pre-classified colours and shading's values), and
 * the one gradient definition (CentralDifferences).
 *
 * Index space puts voxel (i, j, k) at the point (i, j, k); a volume of dims voxels occupies
 * [0, dims - 1]³ and its trilinear cells start at [0, dims - 2] (a one-voxel axis has no cell,
 * only its layer: weight 0, corner step 0). Corner c = dx + 2 dy + 4 dz of a cell is the voxel
 * at offset (dx, dy, dz) from its first voxel.
 */
#ifndef vgTrilinear_h
#define vgTrilinear_h

#include "vgTypes.h"

#include <cstdint>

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

/// a + t (b - a): exact at t = 0, and within an ulp of b at t = 1 (one product, two sums).
VG_ALWAYS_INLINE double Lerp(double a, double b, double t)
{
  return a + t * (b - a);
}
VG_ALWAYS_INLINE float Lerp(float a, float b, float t)
{
  return a + t * (b - a);
}
/// Lerp of each channel of a premultiplied colour, in float.
VG_ALWAYS_INLINE RGBA Lerp(const RGBA& a, const RGBA& b, float t)
{
  return RGBA{ Lerp(a.R, b.R, t), Lerp(a.G, b.G, t), Lerp(a.B, b.B, t), Lerp(a.A, b.A, t) };
}

/// The lerps of Trilinear along y and then z, from its four rows already interpolated along x
/// (row dy + 2 dz at weight w[0]).
template <class V, class W>
VG_ALWAYS_INLINE V TrilinearRows(
  const V& c00, const V& c10, const V& c01, const V& c11, const W w[3])
{
  return Lerp(Lerp(c00, c10, w[1]), Lerp(c01, c11, w[1]), w[2]);
}

/// Trilinear interpolation of a cell's corners c (corner k = dx + 2 dy + 4 dz) at weights w in
/// [0, 1]: x first, then y, then z. Exact for fields linear in each axis; elsewhere its error
/// is O(h²) in the field's second derivatives (the reconstruction itself, not rounding).
template <class V, class W>
VG_ALWAYS_INLINE V Trilinear(const V c[8], const W w[3])
{
  return TrilinearRows(Lerp(c[0], c[1], w[0]), Lerp(c[2], c[3], w[0]), Lerp(c[4], c[5], w[0]),
    Lerp(c[6], c[7], w[0]), w);
}

/**
 * The trilinear cells of a volume of dims voxels with `components` values per voxel (x fastest,
 * components innermost): where a point's cell starts, its weights in it, its nearest voxel and
 * the offsets of a cell's corners. Points are clamped into the volume's box, so a point a few
 * ulps outside it (rounding of a ray's entry) reads the border voxels instead of memory outside
 * the array.
 */
class CellLattice
{
public:
  CellLattice(const std::int64_t dims[3], std::int64_t components)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Dims[a] = dims[a];
      this->Last[a] = dims[a] - 1;
      this->LastCell[a] = dims[a] > 1 ? dims[a] - 2 : 0;
    }
    this->Stride[0] = components;
    this->Stride[1] = components * dims[0];
    this->Stride[2] = components * dims[0] * dims[1];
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

  const std::int64_t* GetDims() const
  {
    return this->Dims;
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
  /// Offset between neighbouring voxels along each axis (components per voxel times the
  /// voxels per step).
  const std::int64_t* GetStride() const
  {
    return this->Stride;
  }

  /// Corner c's offset from its cell's first voxel (c = dx + 2 dy + 4 dz; 0 along a one-voxel
  /// axis).
  const std::int64_t* GetCornerOffsets() const
  {
    return this->CornerOffset;
  }

  /// Offset of the voxel nearest to p (ties round up).
  template <class P>
  VG_ALWAYS_INLINE std::int64_t NearestOffset(const P& p) const
  {
    std::int64_t offset = 0;
    for (int a = 0; a < 3; ++a)
    {
      offset += ClampedCell(p[a] + 0.5, this->Last[a]) * this->Stride[a];
    }
    return offset;
  }

  /// p's cell: its first voxel per axis, each in [0, LastCell] (P: a Vec3 or a double[3]).
  template <class P>
  VG_ALWAYS_INLINE void CellIndex(const P& p, std::int64_t cell[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      cell[a] = ClampedCell(p[a], this->LastCell[a]);
    }
  }

  /// p's weights in `cell` (CellIndex), each clamped into [0, 1], and the offset of the cell's
  /// first voxel. A caller that can decide from the cell alone that it does not need the sample
  /// calls CellIndex first and this only when it does.
  template <class P>
  VG_ALWAYS_INLINE std::int64_t CellWeights(
    const P& p, const std::int64_t cell[3], double w[3]) const
  {
    std::int64_t base = 0;
    for (int a = 0; a < 3; ++a)
    {
      const double f = p[a] - static_cast<double>(cell[a]);
      // A one-voxel axis (Last 0) has no cell: its weight is 0 and its corner step 0.
      w[a] = this->Last[a] == 0 ? 0.0 : (f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f));
      base += cell[a] * this->Stride[a];
    }
    return base;
  }

  /// CellIndex and CellWeights in one call.
  template <class P>
  VG_ALWAYS_INLINE std::int64_t CellBase(const P& p, double w[3]) const
  {
    std::int64_t cell[3];
    this->CellIndex(p, cell);
    return this->CellWeights(p, cell, w);
  }

protected:
  std::int64_t Dims[3];
  std::int64_t Last[3];
  std::int64_t LastCell[3];
  std::int64_t Stride[3];
  std::int64_t CornerOffset[8];
};

/**
 * The one definition of the gradient every integrator uses (the ray caster's sampler and the
 * reference integrator): of a reconstructed field f at index point p, in index units (per voxel
 * step), by central differences (f(p + e_a) - f(p - e_a)) / 2 along each index axis, one-sided
 * (f(p + e_a) - f(p)) or (f(p) - f(p - e_a)) where p ± e_a leaves [0, last[a]], and 0 along a
 * one-voxel axis (last[a] == 0). `centre` is f(p); `field(q)` reconstructs f at q. Central
 * differences of a trilinear field are exact for fields linear in each axis; their error is
 * O(h²) in the field's third derivative elsewhere.
 */
template <typename Field>
VG_ALWAYS_INLINE Vec3 CentralDifferences(
  const Vec3& p, const std::int64_t last[3], double centre, const Field& field)
{
  Vec3 g(0.0);
  for (int a = 0; a < 3; ++a)
  {
    if (last[a] == 0)
    {
      continue;
    }
    Vec3 lo = p, hi = p;
    lo[a] -= 1.0;
    hi[a] += 1.0;
    const bool hasLo = lo[a] >= 0.0;
    const bool hasHi = hi[a] <= static_cast<double>(last[a]);
    const double fLo = hasLo ? field(lo) : centre;
    const double fHi = hasHi ? field(hi) : centre;
    g[a] = (hasLo && hasHi) ? 0.5 * (fHi - fLo) : (fHi - fLo);
  }
  return g;
}

} // namespace vg

#endif
