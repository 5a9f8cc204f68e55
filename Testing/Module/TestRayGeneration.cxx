#include "vgRayGeneration.h"

#include <gtest/gtest.h>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

#include <cmath>
#include <initializer_list>

namespace
{

using vg::CameraParameters;
using vg::Interval;
using vg::Ray;
using vg::RayGenerator;
using vg::Vec3;

const double Pi = 3.14159265358979323846;

// A camera in a general orientation (not axis aligned) so that exact-looking results are not an
// accident of zeros in the matrices; ViewUp is deliberately not orthogonal to the view direction.
CameraParameters GeneralCamera(bool parallel)
{
  CameraParameters camera;
  camera.Position = Vec3(3.0, -2.0, 7.0);
  camera.FocalPoint = Vec3(0.5, 1.0, -1.0);
  camera.ViewUp = Vec3(0.2, 1.0, 0.1);
  camera.ViewAngleDegrees = 40.0;
  camera.Parallel = parallel;
  camera.ParallelScale = 2.5;
  camera.NearClip = 1.0;
  camera.FarClip = 30.0;
  return camera;
}

Vec3 ViewDirection(const CameraParameters& camera)
{
  return glm::normalize(camera.FocalPoint - camera.Position);
}

// The orthonormal side and up axes of the camera, as vtkCamera defines them.
Vec3 SideAxis(const CameraParameters& camera)
{
  return glm::normalize(glm::cross(ViewDirection(camera), camera.ViewUp));
}

Vec3 UpAxis(const CameraParameters& camera)
{
  return glm::cross(SideAxis(camera), ViewDirection(camera));
}

double DistanceToLine(const Vec3& point, const Ray& ray)
{
  return glm::length(glm::cross(point - ray.Origin, glm::normalize(ray.Direction)));
}

double MaxAbsDifference(const glm::dmat4& a, const glm::dmat4& b)
{
  double worst = 0.0;
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      worst = std::fmax(worst, std::fabs(a[c][r] - b[c][r]));
    }
  }
  return worst;
}

TEST(RayGeneration, ViewMatrixIsLookAt)
{
  // Guards against a transposed or mis-signed view matrix (the camera must look down -z, up +y).
  const CameraParameters camera = GeneralCamera(false);
  const glm::dmat4 view = vg::ViewMatrix(camera);
  EXPECT_LT(
    MaxAbsDifference(view, glm::lookAtRH(camera.Position, camera.FocalPoint, camera.ViewUp)),
    1e-14);
  const glm::dvec4 eye = view * glm::dvec4(camera.Position, 1.0);
  EXPECT_NEAR(glm::length(Vec3(eye)), 0.0, 1e-14);
  const double distance = glm::length(camera.FocalPoint - camera.Position);
  const glm::dvec4 focal = view * glm::dvec4(camera.FocalPoint, 1.0);
  EXPECT_NEAR(focal.x, 0.0, 1e-14);
  EXPECT_NEAR(focal.y, 0.0, 1e-14);
  EXPECT_NEAR(focal.z, -distance, 1e-14);
  const glm::dvec4 up = view * glm::dvec4(UpAxis(camera), 0.0);
  EXPECT_NEAR(up.y, 1.0, 1e-15);
}

TEST(RayGeneration, ProjectionMatchesOpenGLConvention)
{
  // Guards against a horizontal-vs-vertical view angle mix-up, inverted aspect, or z in [0, 1]
  // (vtkCamera's composite projection with (aspect, -1, 1) is glFrustum / glOrtho).
  CameraParameters camera = GeneralCamera(false);
  const double aspect = 1.6;
  const glm::dmat4 perspective = vg::ProjectionMatrix(camera, aspect);
  EXPECT_LT(MaxAbsDifference(perspective,
              glm::perspectiveRH_NO(
                camera.ViewAngleDegrees * Pi / 180.0, aspect, camera.NearClip, camera.FarClip)),
    1e-14);
  // Top of the near plane at the vertical half angle maps to NDC y = 1, the right edge to x = 1.
  const double halfHeightNear = camera.NearClip * std::tan(camera.ViewAngleDegrees * Pi / 360.0);
  const glm::dvec4 top = perspective * glm::dvec4(0.0, halfHeightNear, -camera.NearClip, 1.0);
  EXPECT_NEAR(top.y / top.w, 1.0, 1e-15);
  EXPECT_NEAR(top.z / top.w, -1.0, 1e-15);
  const glm::dvec4 right =
    perspective * glm::dvec4(halfHeightNear * aspect, 0.0, -camera.NearClip, 1.0);
  EXPECT_NEAR(right.x / right.w, 1.0, 1e-15);
  const glm::dvec4 farCentre = perspective * glm::dvec4(0.0, 0.0, -camera.FarClip, 1.0);
  EXPECT_NEAR(farCentre.z / farCentre.w, 1.0, 1e-14);

  camera.Parallel = true;
  const glm::dmat4 ortho = vg::ProjectionMatrix(camera, aspect);
  const double halfHeight = camera.ParallelScale;
  EXPECT_LT(MaxAbsDifference(ortho,
              glm::orthoRH_NO(-halfHeight * aspect,
                halfHeight * aspect,
                -halfHeight,
                halfHeight,
                camera.NearClip,
                camera.FarClip)),
    1e-15);
  const glm::dvec4 far = ortho * glm::dvec4(halfHeight * aspect, halfHeight, -camera.FarClip, 1.0);
  EXPECT_NEAR(far.x, 1.0, 1e-15);
  EXPECT_NEAR(far.y, 1.0, 1e-15);
  EXPECT_NEAR(far.z, 1.0, 1e-15);
}

TEST(RayGeneration, OrthographicRaysAreParallelAndCoverTheViewport)
{
  // Guards against perspective-style divergence in parallel projection, a half-pixel offset (rays
  // through pixel corners instead of centres) and a wrong ParallelScale (half height, not height).
  const CameraParameters camera = GeneralCamera(true);
  const int width = 41;
  const int height = 31; // odd: the centre pixel's centre is NDC (0, 0)
  const double aspect = double(width) / height;
  const RayGenerator rays = RayGenerator::FromCamera(camera, width, height);
  const Vec3 viewDirection = ViewDirection(camera);
  const Vec3 side = SideAxis(camera);
  const Vec3 up = UpAxis(camera);
  const Ray reference = rays.PixelRay(0, 0, nullptr);

  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      Interval clip;
      const Ray ray = rays.PixelRay(i, j, &clip);
      EXPECT_LT(glm::length(ray.Direction - viewDirection), 1e-15);
      EXPECT_EQ(ray.Direction.x, reference.Direction.x);
      EXPECT_EQ(ray.Direction.y, reference.Direction.y);
      EXPECT_EQ(ray.Direction.z, reference.Direction.z);
      EXPECT_EQ(clip.Near, 0.0);
      EXPECT_NEAR(clip.Far, camera.FarClip - camera.NearClip, 1e-13);
      // Starts on the near plane, at the pixel centre's offset from the view axis.
      const Vec3 offset = ray.Origin - camera.Position;
      EXPECT_NEAR(glm::dot(offset, viewDirection), camera.NearClip, 1e-13);
      const double xNDC = (2.0 * i + 1.0) / width - 1.0;
      const double yNDC = (2.0 * j + 1.0) / height - 1.0;
      EXPECT_NEAR(glm::dot(offset, side), xNDC * camera.ParallelScale * aspect, 1e-13);
      EXPECT_NEAR(glm::dot(offset, up), yNDC * camera.ParallelScale, 1e-13);
    }
  }

  const Ray centre = rays.PixelRay(width / 2, height / 2, nullptr);
  EXPECT_LT(DistanceToLine(camera.FocalPoint, centre), 1e-13);

  // Edge pixels sit half a pixel inside the viewport: ±ParallelScale (1 - 1/height) vertically.
  const Ray top = rays.PixelRay(width / 2, height - 1, nullptr);
  const Ray bottom = rays.PixelRay(width / 2, 0, nullptr);
  const Ray left = rays.PixelRay(0, height / 2, nullptr);
  EXPECT_NEAR(
    glm::dot(top.Origin - centre.Origin, up), camera.ParallelScale * (1.0 - 1.0 / height), 1e-13);
  EXPECT_NEAR(glm::dot(bottom.Origin - centre.Origin, up),
    -camera.ParallelScale * (1.0 - 1.0 / height),
    1e-13);
  EXPECT_NEAR(glm::dot(left.Origin - centre.Origin, side),
    -camera.ParallelScale * aspect * (1.0 - 1.0 / width),
    1e-13);
}

TEST(RayGeneration, OrthographicDepthIsLinear)
{
  // Guards against a depth convention other than OpenGL's window depth (z_ndc + 1) / 2, which the
  // intermixing with opaque geometry compares against.
  const CameraParameters camera = GeneralCamera(true);
  const RayGenerator rays = RayGenerator::FromCamera(camera, 64, 48);
  const double distance = glm::length(camera.FocalPoint - camera.Position);
  EXPECT_NEAR(rays.DepthOfPoint(camera.FocalPoint),
    (distance - camera.NearClip) / (camera.FarClip - camera.NearClip),
    1e-14);
  Interval clip;
  const Ray ray = rays.PixelRay(5, 40, &clip);
  EXPECT_NEAR(rays.DepthOfPoint(ray.Origin), 0.0, 1e-14);
  EXPECT_NEAR(rays.DepthOfPoint(ray.Origin + clip.Far * ray.Direction), 1.0, 1e-14);
  EXPECT_NEAR(rays.DepthOfPoint(ray.Origin + 0.25 * clip.Far * ray.Direction), 0.25, 1e-14);
}

TEST(RayGeneration, PerspectiveRaysStartOnTheNearPlaneAndComeFromTheEye)
{
  // Guards against rays that do not share the eye (e.g. parallel rays under perspective, or
  // directions that wander with rounding), and clip ranges that ignore the ray's slant.
  CameraParameters camera = GeneralCamera(false);
  // The default clipping range: far / near = 1e5 is the hard case for the far point's precision.
  camera.NearClip = 0.01;
  camera.FarClip = 1000.0;
  const int width = 37;
  const int height = 23;
  const RayGenerator rays = RayGenerator::FromCamera(camera, width, height);
  const Vec3 viewDirection = ViewDirection(camera);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      Interval clip;
      const Ray ray = rays.PixelRay(i, j, &clip);
      EXPECT_NEAR(glm::length(ray.Direction), 1.0, 1e-15);
      const Vec3 fromEye = ray.Origin - camera.Position;
      EXPECT_NEAR(glm::dot(fromEye, viewDirection) / camera.NearClip, 1.0, 1e-12);
      EXPECT_LT(DistanceToLine(camera.Position, ray) / glm::length(fromEye), 1e-12);
      // Pointing away from the eye, not back through it.
      EXPECT_GT(glm::dot(ray.Direction, fromEye), 0.0);
      const double cosine = glm::dot(ray.Direction, viewDirection);
      EXPECT_EQ(clip.Near, 0.0);
      // The far point's w = 1/far comes from cancelling terms ~1/near: ~log10(far/near) digits go.
      EXPECT_NEAR(clip.Far / ((camera.FarClip - camera.NearClip) / cosine), 1.0, 1e-10);
    }
  }
}

TEST(RayGeneration, PerspectiveEdgeAnglesMatchTheViewAngle)
{
  // Guards against treating the view angle as horizontal, as the half angle, or forgetting that
  // the top row's pixel centres sit half a pixel below the edge of the frustum.
  const CameraParameters camera = GeneralCamera(false);
  const int width = 81; // odd: the middle column's centre is NDC x = 0
  const int height = 50;
  const double aspect = double(width) / height;
  const RayGenerator rays = RayGenerator::FromCamera(camera, width, height);
  const Vec3 viewDirection = ViewDirection(camera);
  const double tanHalfAngle = std::tan(camera.ViewAngleDegrees * Pi / 360.0);

  const Ray top = rays.PixelRay(width / 2, height - 1, nullptr);
  const double tanTop =
    glm::length(glm::cross(top.Direction, viewDirection)) / glm::dot(top.Direction, viewDirection);
  EXPECT_NEAR(tanTop / ((1.0 - 1.0 / height) * tanHalfAngle), 1.0, 1e-12);
  EXPECT_GT(glm::dot(top.Direction, UpAxis(camera)), 0.0);

  // The frustum edge itself (NDC y = 1) is at exactly half the view angle.
  const Ray edge = rays.NDCRay(0.0, 1.0, nullptr);
  EXPECT_NEAR(std::acos(glm::dot(edge.Direction, viewDirection)) * 360.0 / Pi,
    camera.ViewAngleDegrees,
    1e-11);

  // Horizontally the half-width is aspect times larger (non-square image).
  const Ray right = rays.PixelRay(width - 1, 25, nullptr);
  const Vec3 rightInPlane = right.Direction -
    glm::dot(right.Direction, UpAxis(camera)) *
      UpAxis(camera); // drop the half-pixel vertical offset of row 25 of 50
  const double tanRight =
    glm::dot(rightInPlane, SideAxis(camera)) / glm::dot(rightInPlane, viewDirection);
  EXPECT_NEAR(tanRight / ((1.0 - 1.0 / width) * aspect * tanHalfAngle), 1.0, 1e-12);
}

TEST(RayGeneration, PerspectiveDepth)
{
  // Guards against a linear depth under perspective: OpenGL's depth is affine in 1/distance.
  const CameraParameters camera = GeneralCamera(false);
  const RayGenerator rays = RayGenerator::FromCamera(camera, 64, 48);
  const double distance = glm::length(camera.FocalPoint - camera.Position);
  const double n = camera.NearClip;
  const double f = camera.FarClip;
  EXPECT_NEAR(
    rays.DepthOfPoint(camera.FocalPoint), (1.0 / n - 1.0 / distance) / (1.0 / n - 1.0 / f), 1e-14);
  Interval clip;
  const Ray ray = rays.PixelRay(63, 0, &clip);
  EXPECT_NEAR(rays.DepthOfPoint(ray.Origin), 0.0, 1e-14);
  EXPECT_NEAR(rays.DepthOfPoint(ray.Origin + clip.Far * ray.Direction), 1.0, 1e-13);
}

TEST(RayGeneration, FromCameraMatchesTheMatrixRoute)
{
  // Guards against FromCamera and the inverse-matrix constructor (used by the VTK adapter with
  // vtkCamera's own matrix) drifting apart, e.g. in the aspect ratio or the pixel convention.
  for (bool parallel : { false, true })
  {
    const CameraParameters camera = GeneralCamera(parallel);
    const int width = 30;
    const int height = 17;
    const glm::dmat4 viewProjection =
      vg::ProjectionMatrix(camera, double(width) / height) * vg::ViewMatrix(camera);
    const RayGenerator fromCamera = RayGenerator::FromCamera(camera, width, height);
    const RayGenerator fromMatrix =
      RayGenerator::FromInverseViewProjection(glm::inverse(viewProjection), width, height);
    EXPECT_EQ(fromMatrix.GetWidth(), width);
    EXPECT_EQ(fromMatrix.GetHeight(), height);
    EXPECT_LT(MaxAbsDifference(fromMatrix.GetViewProjection(), viewProjection), 1e-13);
    for (int j = 0; j < height; j += 4)
    {
      for (int i = 0; i < width; i += 3)
      {
        Interval clipA;
        Interval clipB;
        const Ray a = fromCamera.PixelRay(i, j, &clipA);
        const Ray b = fromMatrix.PixelRay(i, j, &clipB);
        EXPECT_LT(glm::length(a.Origin - b.Origin), 1e-13);
        EXPECT_LT(glm::length(a.Direction - b.Direction), 1e-14);
        EXPECT_NEAR(clipA.Far, clipB.Far, 1e-12);
        const Vec3 p = a.Origin + 0.5 * clipA.Far * a.Direction;
        EXPECT_NEAR(fromCamera.DepthOfPoint(p), fromMatrix.DepthOfPoint(p), 1e-14);
      }
    }
  }
}

TEST(RayGeneration, ScaledInverseMatrixGivesTheSameRays)
{
  // Guards against depending on the homogeneous scale (or its sign) of the matrix passed in.
  const CameraParameters camera = GeneralCamera(false);
  const glm::dmat4 inverse =
    glm::inverse(vg::ProjectionMatrix(camera, 2.0) * vg::ViewMatrix(camera));
  const RayGenerator plain = RayGenerator::FromInverseViewProjection(inverse, 20, 10);
  const RayGenerator scaled = RayGenerator::FromInverseViewProjection(-3.0 * inverse, 20, 10);
  Interval clipA;
  Interval clipB;
  const Ray a = plain.PixelRay(3, 8, &clipA);
  const Ray b = scaled.PixelRay(3, 8, &clipB);
  EXPECT_LT(glm::length(a.Origin - b.Origin), 1e-14);
  EXPECT_LT(glm::length(a.Direction - b.Direction), 1e-15);
  EXPECT_NEAR(clipA.Far, clipB.Far, 1e-13);
}

} // namespace
