/**
 * @file vgRayBox.h
 * @brief Ray / axis-aligned box intersection (slab test) for the closed box [boxMin, boxMax].
 */
#ifndef vgRayBox_h
#define vgRayBox_h

#include "vgTypes.h"

#include <cmath>

namespace vg
{

/**
 * The parameter interval [max(tMin, entry), min(tMax, exit)] over which ray.Origin +
 * t * ray.Direction lies inside the closed box [boxMin, boxMax]; empty if the ray misses.
 *
 * - A zero (or -0) direction component never divides: the ray is inside that slab for all t when
 *   the origin's coordinate lies in [min, max] inclusive, and misses otherwise.
 * - The box is closed: a ray lying in a face plane hits; a ray touching only an edge or a corner
 *   gives Near == Far. A flat box (min == max on an axis) is intersectable.
 * - boxMin > boxMax on any axis, or NaN anywhere in the ray, the box or [tMin, tMax], gives an
 *   empty interval.
 *
 * Defined here, inline: every ray of every frame calls it.
 *
 * Why this is exact where it matters:
 * - Inside/outside decisions for axes the ray does not move along are IEEE comparisons of the
 *   stored coordinates, which are exact: a ray lying in a face plane (origin == min or max) hits,
 *   one ulp outside misses. No 0 * inf or 0 / 0 can arise because a zero component never divides.
 * - Along the other axes each slab parameter is (bound - origin) / direction with a nonzero
 *   divisor. IEEE subtraction and division are each correctly rounded, so a parameter is within
 *   about one ulp of the true value; it is exactly 0 when the origin lies on the bound, and
 *   exactly the true value when the difference and the quotient are representable (axis rays,
 *   small-integer geometry).
 * - Combining the slabs takes max of entries and min of exits: comparisons only, no rounding. So
 *   the same float parameters bound every slab, and a ray through an edge or corner gets
 *   Near == Far rather than a spurious miss from a rounded sum.
 */
inline Interval IntersectRayBox(const Ray& ray,
  const Vec3& boxMin,
  const Vec3& boxMax,
  double tMin,
  double tMax)
{
  double tNear = tMin;
  double tFar = tMax;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double origin = ray.Origin[axis];
    const double direction = ray.Direction[axis];
    const double slabMin = boxMin[axis];
    const double slabMax = boxMax[axis];
    // Also rejects NaN bounds.
    if (!(slabMin <= slabMax) || std::isnan(origin) || std::isnan(direction))
    {
      return Interval::Empty();
    }
    if (direction == 0.0)
    {
      if (!(slabMin <= origin && origin <= slabMax))
      {
        return Interval::Empty();
      }
      continue;
    }
    double tEntry = (slabMin - origin) / direction;
    double tExit = (slabMax - origin) / direction;
    if (direction < 0.0)
    {
      const double swap = tEntry;
      tEntry = tExit;
      tExit = swap;
    }
    // inf - inf (an infinite origin on an infinite slab) is the only way to get NaN here.
    if (std::isnan(tEntry) || std::isnan(tExit))
    {
      return Interval::Empty();
    }
    tNear = tEntry > tNear ? tEntry : tNear;
    tFar = tExit < tFar ? tExit : tFar;
  }
  // A NaN tMin or tMax survives the comparisons above and makes the result empty here.
  if (!(tNear <= tFar))
  {
    return Interval::Empty();
  }
  return Interval{ tNear, tFar };
}

} // namespace vg

#endif
