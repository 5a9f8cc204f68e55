/**
 * @file vgTileEntry.h
 * @brief Per image tile, a distance before which no ray of the tile meets a non-empty block:
 * where compositing can start without stepping through the empty space in front of the data;
 * per image row, the pixels whose rays can meet the volume's box at all.
 */
#ifndef vgTileEntry_h
#define vgTileEntry_h

#include "vgBlockGrid.h"
#include "vgRayGeneration.h"
#include "vgTypes.h"

#include <vector>

namespace vg
{

/**
 * For every tile of tileSize × tileSize pixels of `rays`' image (row-major, tiles along x
 * first), a distance t along each of the tile's rays (RayGenerator::PixelRay: world units from
 * the ray's origin on the near plane) such that no point of the ray before t lies within a
 * voxel of a non-empty block of `blocks`; +infinity for a tile whose rays meet none.
 *
 * How: every surface block (BlockGrid::GetSurfaceBlocks), grown by one voxel on each side, is
 * projected; the tiles its projected corners' bounding rectangle covers get at most the
 * smallest distance of its corners from the near plane. That distance bounds the ray parameter
 * from below because a ray's origin lies on the near plane and its direction makes an angle
 * θ with the plane's normal: a point at distance h from the plane lies at t = h / cos θ >= h.
 * The bound is exact for an orthographic camera and loose by the factor cos θ (about 3 % at
 * the corners of a 20° view) for a perspective one; the ray caster's block leaping covers the
 * rest. Growing the blocks by a voxel covers the rounding of sample positions and the blocks'
 * one-voxel overlap, so skipping the samples before t is lossless.
 *
 * Returns false (and clears `start`) when the bound does not hold: the near plane meets the
 * volume's index box grown by a voxel (a ray could start inside a non-empty block, which is
 * then not necessarily entered through a surface block), or the matrices are not finite.
 */
bool TileEntryDistances(const RayGenerator& rays, const glm::dmat4& indexToWorld,
  const BlockGrid& blocks, int tileSize, std::vector<double>& start);

/**
 * For every pixel row j of `rays`' image, the columns [first[j], last[j]] (first > last: none)
 * outside which no pixel ray (RayGenerator::PixelRay) meets the index box [boxMin, boxMax],
 * mapped to world by indexToWorld: every other pixel of the row is transparent whatever the
 * mode, and needs no ray at all.
 *
 * Why it is a bound: a pixel ray is the line of the points that project onto the pixel's
 * centre. Where every box corner lies in front of the eye (clip w > 0), the projection maps the
 * box, the convex hull of its corners, into the convex hull of the corners' projections, whose
 * boundary is made of projected box edges. So a ray meets the box only if its pixel centre
 * lies in that hull, and the hull's extent within a band of rows is that of the 12 projected
 * edges clipped to the band. A pixel is left out only when the hull misses the square of
 * ±1 pixel around its centre, which absorbs the rounding of the rays and of the projection.
 *
 * Returns false (and clears both vectors) when the projection is no bound: a corner on or
 * behind the eye plane (a camera inside or beside the box), or non-finite matrices.
 */
bool BoxRowSpans(const RayGenerator& rays, const glm::dmat4& indexToWorld, const Vec3& boxMin,
  const Vec3& boxMax, std::vector<int>& first, std::vector<int>& last);

} // namespace vg

#endif
