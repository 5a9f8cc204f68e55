// The per-tile entry distances and row spans (vgTileEntry.h): every ray of a tile starts no
// later than its first non-empty block, and the caster started there gives the same pixels.
#include "vgBlockGrid.h"
#include "vgCoreTestVolumes.h"
#include "vgRayBox.h"
#include "vgRayCaster.h"
#include "vgRayGeneration.h"
#include "vgTileEntry.h"
#include "vgTransferTable.h"
#include "vgVolumeSampler.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

using namespace vgcoretest;

TEST(TileEntry, BoundsEveryRayAndChangesNoPixel)
{
  // Guards the per-tile entry distances against a bound beyond where a ray of the tile meets a
  // non-empty block (a projection rectangle too small, the wrong distance, a missed block: the
  // caster would then drop samples that contribute) and the caster's start step against
  // changing any pixel; checks that the bound skips most of the empty space in front of the
  // data, and that a near plane through the volume turns it off. Anisotropic spacing, a
  // rotation and a distant origin; orthographic and perspective cameras from several sides,
  // half of them with the near plane just outside the volume; tiles that do not divide the
  // image.
  std::mt19937 rng(23);
  const std::int64_t dims[3] = { 90, 70, 83 };
  for (bool cores : { false, true })
  {
    const std::vector<unsigned char> v = cores ? BlockCoreVolume(dims, rng) : BlobVolume(dims, rng);
    const vg::VolumeSampler<unsigned char> volume(v.data(), dims);
    vg::BlockGrid grid = BuildBlocks(v, dims);
    const vg::TransferTable table = RampTable(100.0, 1.3);
    grid.Classify(table);
    ASSERT_FALSE(grid.GetSurfaceBlocks().empty());
    const glm::dmat4 indexToWorld =
      glm::translate(glm::dmat4(1.0), vg::Vec3(1000.0, -500.0, 250.0)) *
      glm::rotate(glm::dmat4(1.0), 0.4, glm::normalize(vg::Vec3(1.0, 2.0, 0.5))) *
      glm::scale(glm::dmat4(1.0), vg::Vec3(0.9, 1.3, 2.1));
    vg::RayCastGeometry geometry = WholeVolume(dims);
    geometry.WorldToIndex = glm::inverse(indexToWorld);
    geometry.WorldToIndexLinear = glm::dmat3(geometry.WorldToIndex);
    vg::RayCastGeometry general = geometry; // cropping with every region visible: no direct loop
    general.CropRegions = true;
    general.CropPlanes[1] = general.CropPlanes[3] = general.CropPlanes[5] = 1e6;
    general.CropFlags = (1 << 27) - 1;
    vg::RayCastSettings settings;
    settings.SampleDistance = 1.3;
    settings.TerminationOpacity = 0.95;
    const vg::RayCaster<unsigned char> direct(volume, table, &grid, settings, geometry);
    const vg::RayCaster<unsigned char> walking(volume, table, &grid, settings, general);

    const vg::Vec3 centre(indexToWorld *
      glm::dvec4(0.5 * (dims[0] - 1), 0.5 * (dims[1] - 1), 0.5 * (dims[2] - 1), 1.0));
    const double radius = 0.5 * glm::length(vg::Vec3(0.9 * dims[0], 1.3 * dims[1], 2.1 * dims[2]));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int c = 0; c < 8; ++c)
    {
      vg::CameraParameters camera;
      camera.Parallel = c % 2 == 0;
      const vg::Vec3 view = glm::normalize(vg::Vec3(u(rng), u(rng), u(rng)));
      const double distance = 3.0 * radius;
      camera.FocalPoint = centre + 0.2 * radius * vg::Vec3(u(rng), u(rng), u(rng));
      camera.Position = camera.FocalPoint - distance * view;
      camera.ViewUp = glm::normalize(glm::cross(view, vg::Vec3(u(rng), u(rng), u(rng))));
      camera.ViewAngleDegrees = 30;
      camera.ParallelScale = 1.1 * radius;
      camera.NearClip = distance - 1.5 * radius;
      camera.FarClip = distance + 1.5 * radius;
      if (c >= 4)
      {
        // The near plane hugging the volume: 3 world units (1.4–3.3 voxels) before its nearest
        // corner, as vtkRenderer::ResetCameraClippingRange places it.
        double nearest = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 8; ++k)
        {
          const glm::dvec4 corner = indexToWorld *
            glm::dvec4(
              k & 1 ? dims[0] - 1 : 0, k & 2 ? dims[1] - 1 : 0, k & 4 ? dims[2] - 1 : 0, 1);
          nearest = std::min(nearest, glm::dot(vg::Vec3(corner) - camera.Position, view));
        }
        camera.NearClip = nearest - 3.0;
      }
      const int width = 90, height = 70, tile = 16;
      const vg::RayGenerator rays = vg::RayGenerator::FromCamera(camera, width, height);
      std::vector<double> start;
      ASSERT_TRUE(vg::TileEntryDistances(rays, indexToWorld, grid, tile, start)) << "camera " << c;
      const int tilesX = (width + tile - 1) / tile;
      ASSERT_EQ(start.size(), static_cast<std::size_t>(tilesX * ((height + tile - 1) / tile)));
      double skipped = 0, empty = 0; // over rays that meet a non-empty block
      for (int j = 0; j < height; ++j)
      {
        for (int i = 0; i < width; ++i)
        {
          vg::Interval clip;
          const vg::Ray ray = rays.PixelRay(i, j, &clip);
          const double bound = start[static_cast<std::size_t>((j / tile) * tilesX + i / tile)];
          const vg::Ray indexRay{ vg::Vec3(geometry.WorldToIndex * glm::dvec4(ray.Origin, 1.0)),
            geometry.WorldToIndexLinear * ray.Direction };
          double first = std::numeric_limits<double>::infinity();
          const std::int64_t* n = grid.GetDims();
          for (std::int64_t id = 0; id < static_cast<std::int64_t>(grid.GetNumberOfBlocks()); ++id)
          {
            if (grid.IsEmpty(id))
            {
              continue;
            }
            const std::int64_t b[3] = { id % n[0], (id / n[0]) % n[1], id / (n[0] * n[1]) };
            const vg::Vec3 lo(8.0 * b[0], 8.0 * b[1], 8.0 * b[2]);
            const vg::Interval hit = vg::IntersectRayBox(indexRay, lo, lo + 8.0, 0.0, 1e300);
            if (!hit.IsEmpty())
            {
              first = std::min(first, hit.Near);
            }
          }
          ASSERT_LE(bound, first) << "camera " << c << " pixel " << i << "," << j;
          if (std::isfinite(first))
          {
            skipped += std::max(bound, 0.0);
            empty += first;
          }
          for (const vg::RayCaster<unsigned char>* caster : { &direct, &walking })
          {
            vg::RayScratch sa, sb;
            std::int64_t na = 0, nb = 0;
            const vg::RGBA a = caster->Cast(ray, clip, na, sa, bound);
            const vg::RGBA b = caster->Cast(ray, clip, nb, sb);
            ASSERT_EQ(a.R, b.R) << "camera " << c << " pixel " << i << "," << j;
            ASSERT_EQ(a.G, b.G);
            ASSERT_EQ(a.B, b.B);
            ASSERT_EQ(a.A, b.A);
            ASSERT_TRUE((std::isnan(sa.HitT) && std::isnan(sb.HitT)) || sa.HitT == sb.HitT);
            ASSERT_LE(na, nb);
            if (!std::isnan(sb.HitT))
            {
              // The tightest start that changes nothing: the first contributing sample itself
              // (every sample before it adds zero). Guards the caster's first step.
              const vg::RGBA tight = caster->Cast(ray, clip, na, sa, sb.HitT);
              ASSERT_EQ(tight.R, b.R) << "camera " << c << " pixel " << i << "," << j;
              ASSERT_EQ(tight.A, b.A);
              ASSERT_EQ(sa.HitT, sb.HitT);
            }
          }
        }
      }
      // Orthographic bounds are exact up to the grown blocks and the tiles' rectangles; the
      // perspective ones lose the cosine of the ray angle as well. Measured on the blobs: 73-88 %
      // of the empty distance in front of the data skipped with the near plane further out,
      // 36-80 % with it hugging the volume (the grown boundary blocks' rectangles then take a
      // larger share of a short distance). The block-core volume has non-empty blocks at the
      // box faces, so there is next to no empty distance to skip, and no such check.
      if (!cores)
      {
        EXPECT_GT(skipped, 0.3 * empty) << "camera " << c << ": the bound skips too little";
      }
    }

    // A near plane through the volume: no bound.
    vg::CameraParameters inside;
    inside.Position = centre - vg::Vec3(0, 0, 3.0 * radius);
    inside.FocalPoint = centre;
    inside.ViewUp = vg::Vec3(0, 1, 0);
    inside.NearClip = 3.0 * radius;
    inside.FarClip = 5.0 * radius;
    std::vector<double> start{ 1.0 };
    EXPECT_FALSE(vg::TileEntryDistances(
      vg::RayGenerator::FromCamera(inside, 40, 30), indexToWorld, grid, 16, start));
    EXPECT_TRUE(start.empty());
  }
}

TEST(TileEntry, RowSpansHoldEveryRayThatMeetsTheBox)
{
  // vg::BoxRowSpans: a pixel left out of its row's span must have a ray that misses the box
  // (the whole line, not only its clipped part). Guards the hull's extent (a wrong edge, a band
  // without its slack, a sign of the pixel mapping) with small boxes, flat boxes and a point,
  // orthographic and perspective cameras; and the spans must be tight enough to matter.
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int width = 97, height = 71;
  int cameras = 0;
  for (int c = 0; c < 24; ++c)
  {
    // Boxes: ordinary, one voxel thick (flat), a single point (c % 6 == 5).
    vg::Vec3 boxMin(0.0), boxMax(40.0, 30.0, 25.0);
    if (c % 6 == 4)
    {
      boxMax.z = 0.0;
    }
    if (c % 6 == 5)
    {
      boxMax = boxMin;
    }
    const glm::dmat4 indexToWorld =
      glm::translate(glm::dmat4(1.0), vg::Vec3(1000.0 * u(rng), -500.0, 250.0)) *
      glm::rotate(glm::dmat4(1.0), 3.0 * u(rng), glm::normalize(vg::Vec3(u(rng), u(rng), 0.5))) *
      glm::scale(glm::dmat4(1.0), vg::Vec3(0.9, 1.3, 2.1));
    const vg::Vec3 centre(indexToWorld * glm::dvec4(0.5 * (boxMin + boxMax), 1.0));
    const double radius = std::max(1.0, 0.5 * glm::length(vg::Vec3(36.0, 39.0, 52.5)));
    vg::CameraParameters camera;
    camera.Parallel = c % 2 == 0;
    const vg::Vec3 view = glm::normalize(vg::Vec3(u(rng), u(rng), u(rng)));
    const double distance = (2.0 + 2.0 * std::abs(u(rng))) * radius;
    // Off-centre, so that the box also leaves the image on some sides.
    camera.FocalPoint = centre + 0.8 * radius * vg::Vec3(u(rng), u(rng), u(rng));
    camera.Position = camera.FocalPoint - distance * view;
    camera.ViewUp = glm::normalize(glm::cross(view, vg::Vec3(u(rng), u(rng), u(rng))));
    camera.ViewAngleDegrees = 40;
    camera.ParallelScale = 1.1 * radius;
    camera.NearClip = 0.1 * radius;
    camera.FarClip = distance + 3.0 * radius;
    const vg::RayGenerator rays = vg::RayGenerator::FromCamera(camera, width, height);
    std::vector<int> first, last;
    ASSERT_TRUE(vg::BoxRowSpans(rays, indexToWorld, boxMin, boxMax, first, last)) << c;
    ASSERT_EQ(first.size(), static_cast<std::size_t>(height));
    ASSERT_EQ(last.size(), static_cast<std::size_t>(height));
    ++cameras;
    const glm::dmat4 worldToIndex = glm::inverse(indexToWorld);
    int kept = 0, hits = 0;
    for (int j = 0; j < height; ++j)
    {
      ASSERT_GE(first[j], 0);
      ASSERT_LE(last[j], width - 1);
      for (int i = 0; i < width; ++i)
      {
        const vg::Ray ray = rays.PixelRay(i, j, nullptr);
        const vg::Ray indexRay{ vg::Vec3(worldToIndex * glm::dvec4(ray.Origin, 1.0)),
          glm::dmat3(worldToIndex) * ray.Direction };
        const vg::Interval hit = vg::IntersectRayBox(indexRay, boxMin, boxMax, -1e300, 1e300);
        const bool in = first[j] <= i && i <= last[j];
        kept += in ? 1 : 0;
        hits += hit.IsEmpty() ? 0 : 1;
        ASSERT_TRUE(in || hit.IsEmpty()) << "camera " << c << " pixel " << i << "," << j;
      }
    }
    // At most the slack (a pixel each way, a row each way, rounding to whole pixels) beyond the
    // pixels that hit: measured up to 4-6 pixels a row on these cameras.
    EXPECT_LE(kept, hits + 8 * height) << "camera " << c;
  }
  EXPECT_EQ(cameras, 24);

  // A camera inside the box: no bound.
  vg::CameraParameters inside;
  inside.Position = vg::Vec3(20.0, 15.0, 12.0);
  inside.FocalPoint = vg::Vec3(20.0, 15.0, 40.0);
  inside.ViewUp = vg::Vec3(0, 1, 0);
  std::vector<int> first{ 1 }, last{ 2 };
  EXPECT_FALSE(vg::BoxRowSpans(vg::RayGenerator::FromCamera(inside, 40, 30), glm::dmat4(1.0),
    vg::Vec3(0.0), vg::Vec3(40.0, 30.0, 25.0), first, last));
  EXPECT_TRUE(first.empty() && last.empty());
}
