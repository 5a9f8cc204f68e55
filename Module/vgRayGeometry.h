/**
 * @file vgRayGeometry.h
 * @brief Where the volume is and which part of a ray a frame samples: the world → index map,
 * the (cropped) index box, clipping planes, and the ray interval they leave.
 *
 * Shared by the ray caster, the RGBA caster and the reference mapper, so that all of them
 * sample exactly the same part of every ray.
 */
#ifndef vgRayGeometry_h
#define vgRayGeometry_h

#include "vgRayBox.h"
#include "vgTypes.h"

#include <algorithm>
#include <vector>

namespace vg
{

/// Where the volume is: the affine world → index map and the index box [0, BoxMax].
struct RayCastGeometry
{
  glm::dmat4 WorldToIndex{ 1.0 };
  glm::dmat3 WorldToIndexLinear{ 1.0 };
  /// The part of the index box rays traverse: [0, dims-1]³, or a cropping sub-volume.
  Vec3 BoxMin{ 0.0 };
  Vec3 BoxMax{ 0.0 };
  /// Clipping planes in world space, (n, d): the half-space n·x + d >= 0 is kept. Each narrows
  /// every ray's interval exactly (no per-sample test).
  std::vector<glm::dvec4> ClipPlanes;
  /// General cropping (vtkVolumeMapper's 27 regions): region (i, j, k) of the index-space planes
  /// CropPlanes (x0, x1, y0, y1, z0, z1) is visible when bit i + 3j + 9k of CropFlags is set;
  /// samples in hidden regions are empty space.
  bool CropRegions = false;
  double CropPlanes[6] = { 0, 0, 0, 0, 0, 0 };
  int CropFlags = 0;

  /// True when p (index space) lies in a hidden cropping region.
  VG_ALWAYS_INLINE bool Cropped(const Vec3& p) const
  {
    if (!this->CropRegions)
    {
      return false;
    }
    int region = 0, weight = 1;
    for (int a = 0; a < 3; ++a, weight *= 3)
    {
      region += weight *
        (p[a] < this->CropPlanes[2 * a] ? 0 : (p[a] > this->CropPlanes[2 * a + 1] ? 2 : 1));
    }
    return ((this->CropFlags >> region) & 1) == 0;
  }
};

/// Restricts [near, far] to the part of the ray o + t d (world) where n·x + d_plane >= 0.
inline Interval ClipByPlane(const Ray& ray, const glm::dvec4& plane, Interval range)
{
  const Vec3 n(plane);
  const double start = glm::dot(n, ray.Origin) + plane.w; // value at t = 0
  const double rate = glm::dot(n, ray.Direction);
  if (rate == 0)
  {
    return start >= 0 ? range : Interval::Empty();
  }
  const double t = -start / rate;
  if (rate > 0)
  {
    range.Near = std::max(range.Near, t);
  }
  else
  {
    range.Far = std::min(range.Far, t);
  }
  return range;
}

/**
 * The part of a world ray (unit direction, t in world units) that a frame samples: the clipping
 * interval, narrowed by every clipping plane, intersected with the index box. Sets indexRay to
 * the same ray in index space (t unchanged: the map is affine). Empty when the ray misses.
 */
inline Interval RayInterval(
  const RayCastGeometry& geometry, const Ray& worldRay, const Interval& clip, Ray& indexRay)
{
  indexRay = Ray{ Vec3(geometry.WorldToIndex * glm::dvec4(worldRay.Origin, 1.0)),
    geometry.WorldToIndexLinear * worldRay.Direction };
  Interval range = clip;
  for (const glm::dvec4& plane : geometry.ClipPlanes)
  {
    range = ClipByPlane(worldRay, plane, range);
  }
  return range.IsEmpty()
    ? range
    : IntersectRayBox(indexRay, geometry.BoxMin, geometry.BoxMax, range.Near, range.Far);
}

} // namespace vg

#endif
