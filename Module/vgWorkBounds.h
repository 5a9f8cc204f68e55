/**
 * @file vgWorkBounds.h
 * @brief The bounds on the work of one frame (docs/input-policy.md): no setting, however
 * small a step it asks for, makes a ray or a tile take more than these many samples or sheets.
 * A step below the bound is raised to it, so a frame always ends; the mappers warn when that
 * happens.
 */
#ifndef vgWorkBounds_h
#define vgWorkBounds_h

#include <glm/glm.hpp>

#include <algorithm>
#include <cstdint>

namespace vg
{

/// The ray caster's samples along the longest chord of the volume's box, and the splatter's
/// image-aligned sheets across it: 2^16 (a 0.5-voxel step reaches it only for boxes whose
/// diagonal is 32768 voxels).
constexpr std::int64_t MaxSamplesPerRay = std::int64_t(1) << 16;

/**
 * The splatter's image-aligned slabs one kernel is cut into: 256. A kernel of radius R voxels
 * spans 2R / spacing slabs, each of which draws its whole footprint again, so a large kernel
 * with fine sheets (R = 100, spacing 0.05: 4000 slabs) multiplies a frame's work without
 * bound; the default (R = 3, spacing 1) takes 6, and R = 3 at the finest spacing, 0.05, 120.
 */
constexpr std::int64_t MaxSlabsPerSplat = 256;

/// The reference's samples along the longest chord in one pass of its refinement: 2^20, room for
/// its default finest step (1/1024 voxel) along a 1024-voxel diagonal. A halving that would
/// pass it is not made, and the pixel counts as unconverged.
constexpr std::int64_t MaxReferenceSamplesPerRay = std::int64_t(1) << 20;

/**
 * The longest chord of the box [0, dims - 1] (index space) under the affine indexToWorld, in
 * world units: the longest of the parallelepiped's four diagonals. A box of one voxel has none
 * (0).
 */
inline double LongestChord(const glm::dmat4& indexToWorld, const std::int64_t dims[3])
{
  const glm::dmat3 linear(indexToWorld);
  const glm::dvec3 edge[3] = { linear[0] *
      static_cast<double>(std::max<std::int64_t>(dims[0] - 1, 0)),
    linear[1] * static_cast<double>(std::max<std::int64_t>(dims[1] - 1, 0)),
    linear[2] * static_cast<double>(std::max<std::int64_t>(dims[2] - 1, 0)) };
  double longest = 0;
  for (const double sy : { 1.0, -1.0 })
  {
    for (const double sz : { 1.0, -1.0 })
    {
      longest = std::max(longest, glm::length(edge[0] + sy * edge[1] + sz * edge[2]));
    }
  }
  return longest;
}

/// The smallest step that keeps a chord of `chord` world units within `maxSteps` steps.
inline double LeastStep(double chord, std::int64_t maxSteps)
{
  return chord / static_cast<double>(maxSteps);
}

} // namespace vg

#endif
