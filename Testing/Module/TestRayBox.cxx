#include "vgCoreTestNumbers.h"
#include "vgRayBox.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{

using vg::IntersectRayBox;
using vg::Interval;
using vg::Ray;
using vg::Vec3;

using vgcoretest::Inf;
using vgcoretest::NaN;

// The box [-1, 2]^3 used by most tests: its bounds and the slab parameters below are exact.
const Vec3 BoxMin(-1.0, -1.0, -1.0);
const Vec3 BoxMax(2.0, 2.0, 2.0);

Interval Hit(const Vec3& origin, const Vec3& direction, double tMin = 0.0, double tMax = Inf)
{
  return IntersectRayBox(Ray{ origin, direction }, BoxMin, BoxMax, tMin, tMax);
}

/// The interval is exactly [near, far].
void ExpectInterval(const Interval& hit, double near, double far)
{
  EXPECT_EQ(hit.Near, near);
  EXPECT_EQ(hit.Far, far);
}

TEST(RayBox, AxisRaysGiveExactParameters)
{
  // Guards against entry/exit computed with the wrong bound or a lost factor of the direction.
  const Interval x = Hit(Vec3(-5.0, 0.5, 0.5), Vec3(1.0, 0.0, 0.0));
  ExpectInterval(x, 4.0, 7.0);
  EXPECT_EQ(x.Length(), 3.0);

  const Interval y = Hit(Vec3(0.5, -5.0, 0.5), Vec3(0.0, 2.0, 0.0));
  ExpectInterval(y, 2.0, 3.5);

  const Interval z = Hit(Vec3(0.5, 0.5, -3.0), Vec3(0.0, 0.0, 0.5));
  ExpectInterval(z, 4.0, 10.0);
}

TEST(RayBox, DiagonalRayEntersAtTheLastSlab)
{
  // Guards against combining slabs with min/max swapped (entry must be the latest entry).
  // Slabs: x in [2, 5], y in [1, 4], z in [0.5, 3.5].
  const Interval hit = Hit(Vec3(-3.0, -2.0, -1.5), Vec3(1.0, 1.0, 1.0));
  ExpectInterval(hit, 2.0, 3.5);
}

TEST(RayBox, NegativeDirections)
{
  // Guards against not swapping entry and exit when a direction component is negative.
  const Interval x = Hit(Vec3(5.0, 0.5, 0.5), Vec3(-1.0, 0.0, 0.0));
  ExpectInterval(x, 3.0, 6.0);

  const Interval all = Hit(Vec3(4.0, 5.0, 6.0), Vec3(-1.0, -1.0, -1.0));
  ExpectInterval(all, 4.0, 5.0);
}

TEST(RayBox, ZeroComponentInsideTheSlab)
{
  // Guards against 0 * inf = NaN (or 0/0) poisoning the interval for axis-parallel rays.
  const Interval hit = Hit(Vec3(-5.0, 0.25, 1.75), Vec3(1.0, 0.0, 0.0));
  ExpectInterval(hit, 4.0, 7.0);

  // -0.0 compares equal to 0 and must be handled the same way (x / -0 would be -inf).
  const Interval negativeZero = Hit(Vec3(-5.0, 0.25, 1.75), Vec3(1.0, -0.0, -0.0));
  ExpectInterval(negativeZero, 4.0, 7.0);
}

TEST(RayBox, ZeroComponentOutsideTheSlab)
{
  // Guards against a parallel ray outside a slab being reported as a hit.
  EXPECT_TRUE(Hit(Vec3(-5.0, 3.0, 0.5), Vec3(1.0, 0.0, 0.0)).IsEmpty());
  EXPECT_TRUE(Hit(Vec3(-5.0, 0.5, -1.5), Vec3(1.0, 0.0, 0.0)).IsEmpty());
  // One ulp outside the face still misses.
  EXPECT_TRUE(Hit(Vec3(-5.0, std::nextafter(2.0, Inf), 0.5), Vec3(1.0, 0.0, 0.0)).IsEmpty());
  EXPECT_TRUE(Hit(Vec3(-5.0, std::nextafter(-1.0, -Inf), 0.5), Vec3(1.0, 0.0, 0.0)).IsEmpty());
}

TEST(RayBox, ZeroComponentExactlyOnTheSlabBoundary)
{
  // Guards against an open (strict) comparison dropping rays on the boundary of a closed box.
  const Interval onMax = Hit(Vec3(-5.0, 2.0, 0.5), Vec3(1.0, 0.0, 0.0));
  ExpectInterval(onMax, 4.0, 7.0);
  const Interval onMin = Hit(Vec3(-5.0, -1.0, 0.5), Vec3(1.0, 0.0, 0.0));
  ExpectInterval(onMin, 4.0, 7.0);
}

TEST(RayBox, GrazingAlongAFace)
{
  // Guards against a ray lying in a face plane (two coordinates on bounds) being lost.
  const Interval edge = Hit(Vec3(-5.0, 2.0, -1.0), Vec3(1.0, 0.0, 0.0));
  ExpectInterval(edge, 4.0, 7.0);

  // In the face z = 2, moving diagonally: still inside for [entry, exit] of x and y.
  const Interval face = Hit(Vec3(-2.0, -3.0, 2.0), Vec3(1.0, 1.0, 0.0));
  ExpectInterval(face, 2.0, 4.0);
}

TEST(RayBox, TouchingAnEdgeOrACornerGivesAPoint)
{
  // Guards against rounding or strict comparisons turning a single touching point into a miss.
  // The ray passes the corner (2, 2, 2) at t = 1 from outside (x decreases, y and z increase).
  const Interval corner = Hit(Vec3(3.0, 1.0, 1.0), Vec3(-1.0, 1.0, 1.0));
  ExpectInterval(corner, 1.0, 1.0);
  EXPECT_FALSE(corner.IsEmpty());
  EXPECT_EQ(corner.Length(), 0.0);

  // The edge x = y = 2, touched at (2, 2, 0.5).
  const Interval edge = Hit(Vec3(3.0, 1.0, 0.5), Vec3(-1.0, 1.0, 0.0));
  ExpectInterval(edge, 1.0, 1.0);

  // Shifted off the corner, the same direction misses.
  EXPECT_TRUE(Hit(Vec3(3.0, 1.5, 1.0), Vec3(-1.0, 1.0, 1.0)).IsEmpty());
  EXPECT_TRUE(Hit(Vec3(3.0, std::nextafter(1.0, Inf), 0.5), Vec3(-1.0, 1.0, 0.0)).IsEmpty());
}

TEST(RayBox, RayStartingInside)
{
  // Guards against returning the backward entry (t < tMin) for a ray that starts in the box.
  const Interval hit = Hit(Vec3(0.5, 0.5, 0.5), Vec3(1.0, 0.0, 0.0));
  ExpectInterval(hit, 0.0, 1.5);

  const Interval onFace = Hit(Vec3(-1.0, 0.5, 0.5), Vec3(-1.0, 0.0, 0.0));
  ExpectInterval(onFace, 0.0, 0.0);
}

TEST(RayBox, RayStartingPastTheBox)
{
  // Guards against reporting a box that lies entirely behind the ray's origin.
  EXPECT_TRUE(Hit(Vec3(5.0, 0.5, 0.5), Vec3(1.0, 0.0, 0.0)).IsEmpty());
  EXPECT_TRUE(Hit(Vec3(-5.0, 0.5, 0.5), Vec3(-1.0, 0.0, 0.0)).IsEmpty());
  // Without the tMin = 0 restriction the same line hits behind the origin.
  const Interval behind = Hit(Vec3(5.0, 0.5, 0.5), Vec3(1.0, 0.0, 0.0), -Inf, Inf);
  ExpectInterval(behind, -6.0, -3.0);
}

TEST(RayBox, ClippedByTMinAndTMax)
{
  // Guards against ignoring the caller's parameter range (e.g. the camera clipping range).
  const Vec3 origin(-5.0, 0.5, 0.5);
  const Vec3 direction(1.0, 0.0, 0.0);
  const Interval inner = Hit(origin, direction, 4.5, 5.0);
  ExpectInterval(inner, 4.5, 5.0);
  const Interval clipNear = Hit(origin, direction, 5.0, Inf);
  ExpectInterval(clipNear, 5.0, 7.0);
  const Interval clipFar = Hit(origin, direction, 0.0, 6.0);
  ExpectInterval(clipFar, 4.0, 6.0);
  EXPECT_TRUE(Hit(origin, direction, 0.0, 3.5).IsEmpty());
  EXPECT_TRUE(Hit(origin, direction, 7.5, 9.0).IsEmpty());
  const Interval touchEntry = Hit(origin, direction, 0.0, 4.0);
  ExpectInterval(touchEntry, 4.0, 4.0);
  // An inverted range is empty even when the ray only moves along no axis.
  EXPECT_TRUE(Hit(Vec3(0.0, 0.0, 0.0), Vec3(0.0, 0.0, 0.0), 1.0, 0.0).IsEmpty());
  const Interval still = Hit(Vec3(0.0, 0.0, 0.0), Vec3(0.0, 0.0, 0.0), 1.0, 2.0);
  ExpectInterval(still, 1.0, 2.0);
}

TEST(RayBox, NaNGivesEmpty)
{
  // Guards against NaN slipping through max/min comparisons and producing a non-empty interval.
  EXPECT_TRUE(Hit(Vec3(NaN, 0.5, 0.5), Vec3(1.0, 0.0, 0.0)).IsEmpty());
  EXPECT_TRUE(Hit(Vec3(-5.0, NaN, 0.5), Vec3(1.0, 0.0, 0.0)).IsEmpty()); // on a zero component
  EXPECT_TRUE(Hit(Vec3(-5.0, 0.5, 0.5), Vec3(1.0, NaN, 0.0)).IsEmpty());
  EXPECT_TRUE(Hit(Vec3(-5.0, 0.5, 0.5), Vec3(NaN, 0.0, 0.0)).IsEmpty());
  EXPECT_TRUE(Hit(Vec3(-5.0, 0.5, 0.5), Vec3(1.0, 0.0, 0.0), NaN, Inf).IsEmpty());
  EXPECT_TRUE(Hit(Vec3(-5.0, 0.5, 0.5), Vec3(1.0, 0.0, 0.0), 0.0, NaN).IsEmpty());
  EXPECT_TRUE(Hit(Vec3(0.5, 0.5, 0.5), Vec3(0.0, 0.0, 0.0), NaN, Inf).IsEmpty());
  EXPECT_TRUE(IntersectRayBox(
    Ray{ Vec3(-5.0, 0.5, 0.5), Vec3(1.0, 0.0, 0.0) }, Vec3(NaN, -1.0, -1.0), BoxMax, 0.0, Inf)
                .IsEmpty());
  const Interval nanInterval{ NaN, 1.0 };
  EXPECT_TRUE(nanInterval.IsEmpty());
  EXPECT_EQ(nanInterval.Length(), 0.0);
}

TEST(RayBox, FlatBoxIsIntersectable)
{
  // Guards against treating a zero-thickness box (a 2D image slice) as empty.
  const Vec3 flatMin(1.0, 0.0, 0.0);
  const Vec3 flatMax(1.0, 1.0, 1.0);
  const Interval through =
    IntersectRayBox(Ray{ Vec3(-1.0, 0.5, 0.5), Vec3(2.0, 0.0, 0.0) }, flatMin, flatMax, 0.0, Inf);
  ExpectInterval(through, 1.0, 1.0);
  const Interval inPlane =
    IntersectRayBox(Ray{ Vec3(1.0, -1.0, 0.5), Vec3(0.0, 1.0, 0.0) }, flatMin, flatMax, 0.0, Inf);
  ExpectInterval(inPlane, 1.0, 2.0);
  const Vec3 pointBox(1.0, 1.0, 1.0);
  const Interval point = IntersectRayBox(
    Ray{ Vec3(-1.0, -1.0, -1.0), Vec3(1.0, 1.0, 1.0) }, pointBox, pointBox, 0.0, Inf);
  ExpectInterval(point, 2.0, 2.0);
}

TEST(RayBox, InvertedBoxIsEmpty)
{
  // Guards against an uninitialised (min > max) bounding box being intersected as if swapped.
  const Ray ray{ Vec3(-5.0, 0.5, 0.5), Vec3(1.0, 0.0, 0.0) };
  EXPECT_TRUE(
    IntersectRayBox(ray, Vec3(2.0, -1.0, -1.0), Vec3(-1.0, 2.0, 2.0), 0.0, Inf).IsEmpty());
  EXPECT_TRUE(IntersectRayBox(ray, Vec3(-1.0, -1.0, 1.0), Vec3(2.0, 2.0, 0.0), 0.0, Inf).IsEmpty());
  EXPECT_TRUE(
    IntersectRayBox(ray, Vec3(Inf, Inf, Inf), Vec3(-Inf, -Inf, -Inf), -Inf, Inf).IsEmpty());
}

TEST(RayBox, InfiniteBoundsAndRanges)
{
  // Guards against inf - inf = NaN producing a hit, and against infinite slabs being rejected.
  const Vec3 slabMin(-Inf, -Inf, 0.0);
  const Vec3 slabMax(Inf, Inf, 1.0);
  const Interval slab =
    IntersectRayBox(Ray{ Vec3(3.0, 4.0, -1.0), Vec3(0.0, 0.0, 1.0) }, slabMin, slabMax, -Inf, Inf);
  ExpectInterval(slab, 1.0, 2.0);
  const Interval sideways =
    IntersectRayBox(Ray{ Vec3(3.0, 4.0, 0.5), Vec3(1.0, 0.0, 0.0) }, slabMin, slabMax, -Inf, Inf);
  ExpectInterval(sideways, -Inf, Inf);
  EXPECT_TRUE(
    IntersectRayBox(Ray{ Vec3(Inf, 4.0, 0.5), Vec3(1.0, 0.0, 0.0) }, slabMin, slabMax, -Inf, Inf)
      .IsEmpty());
}

} // namespace
