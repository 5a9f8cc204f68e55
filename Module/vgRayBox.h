/**
 * @file vgRayBox.h
 * @brief Ray / axis-aligned box intersection (slab test) for the closed box [boxMin, boxMax].
 */
#ifndef vgRayBox_h
#define vgRayBox_h

#include "vgTypes.h"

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
 */
Interval IntersectRayBox(const Ray& ray,
  const Vec3& boxMin,
  const Vec3& boxMax,
  double tMin,
  double tMax);

} // namespace vg

#endif
