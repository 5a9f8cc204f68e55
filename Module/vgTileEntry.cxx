#include "vgTileEntry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vg
{

namespace
{
/// A clip-space point's pixel coordinates: the centre of pixel (i, j) is at (i, j), i.e. NDC
/// 2 (i + 0.5) / width - 1.
void PixelCoordinates(const glm::dvec4& clip, int width, int height, double& px, double& py)
{
  px = 0.5 * (clip.x / clip.w + 1.0) * width - 0.5;
  py = 0.5 * (clip.y / clip.w + 1.0) * height - 0.5;
}

/// The x extent [lo, hi] of the box's 12 projected edges (corner pixel coordinates px, py)
/// clipped to the rows [bandLo, bandHi]; lo > hi when no edge meets them.
void BandExtent(
  const double px[8], const double py[8], double bandLo, double bandHi, double& lo, double& hi)
{
  lo = std::numeric_limits<double>::infinity();
  hi = -std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    for (int corner = 0; corner < 8; ++corner)
    {
      if (corner & (1 << a))
      {
        continue;
      }
      const int other = corner | (1 << a);
      const double x0 = px[corner], y0 = py[corner], x1 = px[other], y1 = py[other];
      double t0 = 0.0, t1 = 1.0;
      if (y0 == y1)
      {
        if (y0 < bandLo || y0 > bandHi)
        {
          continue;
        }
      }
      else
      {
        const double ta = (bandLo - y0) / (y1 - y0), tb = (bandHi - y0) / (y1 - y0);
        t0 = std::max(t0, std::min(ta, tb));
        t1 = std::min(t1, std::max(ta, tb));
        if (t0 > t1)
        {
          continue;
        }
      }
      const double xa = x0 + t0 * (x1 - x0), xb = x0 + t1 * (x1 - x0);
      lo = std::min(lo, std::min(xa, xb));
      hi = std::max(hi, std::max(xa, xb));
    }
  }
}

/// Distance from the camera's near plane, affine in index coordinates: Gradient · c + Offset.
struct NearPlaneDepth
{
  Vec3 Gradient{ 0.0 };
  double Offset = 0;
  double operator()(const Vec3& c) const
  {
    return glm::dot(this->Gradient, c) + this->Offset;
  }
};

/// The near plane through three of its corners, its unit normal towards the far plane, as a
/// depth in index coordinates; false for a degenerate projection.
bool NearPlane(const RayGenerator& rays, const glm::dmat4& indexToWorld, NearPlaneDepth& depth)
{
  const glm::dmat4& inverse = rays.GetInverseViewProjection();
  auto unproject = [&](double x, double y, double z)
  {
    const glm::dvec4 h = inverse * glm::dvec4(x, y, z, 1.0);
    return Vec3(h) / h.w;
  };
  const Vec3 p0 = unproject(-1, -1, -1);
  Vec3 normal = glm::cross(unproject(1, -1, -1) - p0, unproject(-1, 1, -1) - p0);
  if (glm::dot(normal, unproject(0, 0, 1) - p0) < 0)
  {
    normal = -normal;
  }
  const double length = glm::length(normal);
  if (!(length > 0) || !std::isfinite(length))
  {
    return false;
  }
  normal /= length;
  const glm::dmat3 linear(indexToWorld);
  depth.Gradient = glm::transpose(linear) * normal;
  depth.Offset = glm::dot(Vec3(indexToWorld[3]) - p0, normal);
  return true;
}

/**
 * The footprint of block b grown by one voxel on each side: its corners' nearest depth and the
 * bounds of their pixel coordinates (the centre of pixel i at NDC 2 (i + 0.5) / size - 1).
 * False when a corner lies behind the eye or anything is not finite.
 */
bool BlockFootprint(const std::int64_t b[3], const NearPlaneDepth& depth,
  const glm::dmat4& indexToClip, int width, int height, double& nearest, double lo[2], double hi[2])
{
  constexpr int B = BlockGrid::BlockSize;
  nearest = std::numeric_limits<double>::infinity();
  lo[0] = lo[1] = std::numeric_limits<double>::infinity();
  hi[0] = hi[1] = -std::numeric_limits<double>::infinity();
  for (int corner = 0; corner < 8; ++corner)
  {
    Vec3 c;
    for (int a = 0; a < 3; ++a)
    {
      // The block owns [bB, (b + 1)B]; one voxel more on each side.
      c[a] = static_cast<double>(((corner >> a) & 1 ? (b[a] + 1) * B + 1 : b[a] * B - 1));
    }
    nearest = std::min(nearest, depth(c));
    const glm::dvec4 clip = indexToClip * glm::dvec4(c, 1.0);
    if (!(clip.w > 0))
    {
      return false;
    }
    double px, py;
    PixelCoordinates(clip, width, height, px, py);
    lo[0] = std::min(lo[0], px);
    hi[0] = std::max(hi[0], px);
    lo[1] = std::min(lo[1], py);
    hi[1] = std::max(hi[1], py);
  }
  return std::isfinite(nearest) && std::isfinite(lo[0] + lo[1] + hi[0] + hi[1]);
}
} // namespace

bool TileEntryDistances(const RayGenerator& rays, const glm::dmat4& indexToWorld,
  const BlockGrid& blocks, int tileSize, std::vector<double>& start)
{
  start.clear();
  const int width = rays.GetWidth(), height = rays.GetHeight();
  NearPlaneDepth depth;
  if (width <= 0 || height <= 0 || tileSize <= 0 || !NearPlane(rays, indexToWorld, depth))
  {
    return false;
  }
  // Every ray must start outside the volume's index box [0, dims - 1], grown by a voxel against
  // rounding: a ray then enters the box through a block on the grid's boundary, and reaches any
  // other non-empty block only after crossing a surface block (BlockGrid::GetSurfaceBlocks).
  const std::int64_t* voxels = blocks.GetVoxelDims();
  for (int corner = 0; corner < 8; ++corner)
  {
    Vec3 c;
    for (int a = 0; a < 3; ++a)
    {
      c[a] = (corner >> a) & 1 ? static_cast<double>(voxels[a]) : -1.0;
    }
    if (!(depth(c) > 0))
    {
      return false;
    }
  }

  const glm::dmat4 indexToClip = rays.GetViewProjection() * indexToWorld;
  const int tilesX = (width + tileSize - 1) / tileSize;
  const int tilesY = (height + tileSize - 1) / tileSize;
  start.assign(static_cast<std::size_t>(tilesX) * tilesY, std::numeric_limits<double>::infinity());
  const std::int64_t* n = blocks.GetDims();
  const std::int64_t nx = n[0], nxy = n[0] * n[1];
  for (const std::int64_t id : blocks.GetSurfaceBlocks())
  {
    const std::int64_t b[3] = { id % nx, (id / nx) % n[1], id / nxy };
    double nearest, lo[2], hi[2];
    if (!BlockFootprint(b, depth, indexToClip, width, height, nearest, lo, hi))
    {
      start.clear();
      return false;
    }
    // The pixels whose centres can lie in the projection (one pixel of slack each way).
    const int size[2] = { width, height };
    int first[2], last[2];
    bool visible = true;
    for (int a = 0; a < 2; ++a)
    {
      const double f = std::floor(lo[a]) - 1.0, l = std::ceil(hi[a]) + 1.0;
      if (l < 0.0 || f > size[a] - 1.0)
      {
        visible = false;
        break;
      }
      first[a] = static_cast<int>(std::max(f, 0.0)) / tileSize;
      last[a] = static_cast<int>(std::min(l, size[a] - 1.0)) / tileSize;
    }
    if (!visible)
    {
      continue;
    }
    for (int ty = first[1]; ty <= last[1]; ++ty)
    {
      double* row = start.data() + static_cast<std::size_t>(ty) * tilesX;
      for (int tx = first[0]; tx <= last[0]; ++tx)
      {
        row[tx] = std::min(row[tx], nearest);
      }
    }
  }
  return true;
}

bool BoxRowSpans(const RayGenerator& rays, const glm::dmat4& indexToWorld, const Vec3& boxMin,
  const Vec3& boxMax, std::vector<int>& first, std::vector<int>& last)
{
  first.clear();
  last.clear();
  const int width = rays.GetWidth(), height = rays.GetHeight();
  if (width <= 0 || height <= 0 ||
    !(boxMin.x <= boxMax.x && boxMin.y <= boxMax.y && boxMin.z <= boxMax.z))
  {
    return false;
  }
  // The corners in pixel coordinates (PixelCoordinates).
  const glm::dmat4 indexToClip = rays.GetViewProjection() * indexToWorld;
  double px[8], py[8];
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::dvec4 c(corner & 1 ? boxMax.x : boxMin.x, corner & 2 ? boxMax.y : boxMin.y,
      corner & 4 ? boxMax.z : boxMin.z, 1.0);
    const glm::dvec4 clip = indexToClip * c;
    if (!(clip.w > 0))
    {
      return false;
    }
    PixelCoordinates(clip, width, height, px[corner], py[corner]);
    if (!std::isfinite(px[corner]) || !std::isfinite(py[corner]))
    {
      return false;
    }
  }
  first.assign(static_cast<std::size_t>(height), 0);
  last.assign(static_cast<std::size_t>(height), -1);
  for (int j = 0; j < height; ++j)
  {
    // The hull's extent within the rows [j - 1, j + 1]: that of the 12 edges clipped to them.
    double lo, hi;
    BandExtent(px, py, j - 1.0, j + 1.0, lo, hi);
    if (lo <= hi)
    {
      // A pixel whose centre lies within a pixel of the extent is kept.
      const double f = std::max(std::floor(lo) - 1.0, 0.0);
      const double l = std::min(std::ceil(hi) + 1.0, width - 1.0);
      if (f <= l)
      {
        first[static_cast<std::size_t>(j)] = static_cast<int>(f);
        last[static_cast<std::size_t>(j)] = static_cast<int>(l);
      }
    }
  }
  return true;
}

} // namespace vg
