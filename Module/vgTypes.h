/**
 * @file vgTypes.h
 * @brief Small value types shared by the VolumeGraphics core: vectors, rays, parameter
 * intervals and premultiplied colours. Passed by value; no VTK types.
 */
#ifndef vgTypes_h
#define vgTypes_h

#include <glm/glm.hpp>

#include <limits>

/// For the few small functions of the per-sample hot loop whose results are returned in
/// registers only when inlined (a 4-float struct returned through the stack costs a store-
/// forwarding stall per sample).
#if defined(__GNUC__) || defined(__clang__)
#define VG_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define VG_ALWAYS_INLINE inline
#endif

namespace vg
{

using Vec3 = glm::dvec3;

/// A ray Origin + t * Direction. Direction need not be unit length unless a function says so.
struct Ray
{
  Vec3 Origin;
  Vec3 Direction;
};

/// A closed interval [Near, Far] of ray parameters. Empty when !(Near <= Far), so an interval
/// with a NaN end is empty too.
struct Interval
{
  double Near;
  double Far;

  bool IsEmpty() const
  {
    return !(this->Near <= this->Far);
  }
  /// Far - Near, or 0 for an empty interval.
  double Length() const
  {
    return this->IsEmpty() ? 0.0 : this->Far - this->Near;
  }

  /// The canonical empty interval [+inf, -inf].
  static Interval Empty()
  {
    return Interval{ std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity() };
  }
};

/// A premultiplied colour: R, G and B are already multiplied by A.
struct RGBA
{
  float R;
  float G;
  float B;
  float A;
};

} // namespace vg

#endif
