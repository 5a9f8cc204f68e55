#include "vgRayGeneration.h"

#include <cmath>

namespace vg
{

glm::dmat4 ViewMatrix(const CameraParameters& camera)
{
  // Rows of the rotation are the camera's side, up and backward (view plane normal) axes, as in
  // vtkPerspectiveTransform::SetupCamera; ViewUp is orthogonalised, not required orthogonal.
  const Vec3 backward = glm::normalize(camera.Position - camera.FocalPoint);
  const Vec3 side = glm::normalize(glm::cross(camera.ViewUp, backward));
  const Vec3 up = glm::cross(backward, side);

  glm::dmat4 view(1.0); // glm is column-major: view[column][row]
  for (int k = 0; k < 3; ++k)
  {
    view[k][0] = side[k];
    view[k][1] = up[k];
    view[k][2] = backward[k];
  }
  view[3][0] = -glm::dot(side, camera.Position);
  view[3][1] = -glm::dot(up, camera.Position);
  view[3][2] = -glm::dot(backward, camera.Position);
  return view;
}

glm::dmat4 ProjectionMatrix(const CameraParameters& camera, double aspect)
{
  const double nearDistance = camera.NearClip;
  const double farDistance = camera.FarClip;
  const double depthRange = farDistance - nearDistance;

  glm::dmat4 projection(0.0);
  if (camera.Parallel)
  {
    // glOrtho(-s*aspect, s*aspect, -s, s, near, far), s = ParallelScale.
    const double halfHeight = camera.ParallelScale;
    const double halfWidth = halfHeight * aspect;
    projection[0][0] = 1.0 / halfWidth;
    projection[1][1] = 1.0 / halfHeight;
    projection[2][2] = -2.0 / depthRange;
    projection[3][2] = -(farDistance + nearDistance) / depthRange;
    projection[3][3] = 1.0;
  }
  else
  {
    // glFrustum with top = near * tan(angle / 2): the VTK view angle is the vertical one.
    const double pi = 3.14159265358979323846;
    const double tanHalfAngle = std::tan(camera.ViewAngleDegrees * (pi / 360.0));
    projection[0][0] = 1.0 / (tanHalfAngle * aspect);
    projection[1][1] = 1.0 / tanHalfAngle;
    projection[2][2] = -(farDistance + nearDistance) / depthRange;
    projection[2][3] = -1.0;
    projection[3][2] = -2.0 * farDistance * nearDistance / depthRange;
  }
  return projection;
}

RayGenerator::RayGenerator(const glm::dmat4& viewProjection,
  const glm::dmat4& inverseViewProjection,
  int width,
  int height)
  : ViewProjection(viewProjection)
  , InverseViewProjection(inverseViewProjection)
  , Width(width)
  , Height(height)
{
}

RayGenerator RayGenerator::FromInverseViewProjection(const glm::dmat4& inverseViewProjection,
  int width,
  int height)
{
  return RayGenerator(glm::inverse(inverseViewProjection), inverseViewProjection, width, height);
}

RayGenerator RayGenerator::FromCamera(const CameraParameters& camera, int width, int height)
{
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  const glm::dmat4 viewProjection = ProjectionMatrix(camera, aspect) * ViewMatrix(camera);
  // Keep the forward matrix as built rather than re-inverting the inverse.
  return RayGenerator(viewProjection, glm::inverse(viewProjection), width, height);
}

Ray RayGenerator::PixelRay(int i, int j, Interval* clipRange) const
{
  const double xNDC = 2.0 * (i + 0.5) / this->Width - 1.0;
  const double yNDC = 2.0 * (j + 0.5) / this->Height - 1.0;
  return this->NDCRay(xNDC, yNDC, clipRange);
}

Ray RayGenerator::NDCRay(double xNDC, double yNDC, Interval* clipRange) const
{
  const glm::dmat4& m = this->InverseViewProjection;
  const glm::dvec4 nearH = m * glm::dvec4(xNDC, yNDC, -1.0, 1.0);
  const glm::dvec4 farH = m * glm::dvec4(xNDC, yNDC, 1.0, 1.0);
  const Vec3 nearWorld = Vec3(nearH) / nearH.w;
  const Vec3 farWorld = Vec3(farH) / farH.w;

  // In clip space every pixel's line is nearH + t (0, 0, 1, 0): all rays share the point whose
  // world image is the third column of the inverse, the eye, or for a parallel projection
  // (w == 0) the view direction at infinity. In that case using it (times nearH.w, for the sign)
  // makes every ray's direction bit-identical. Otherwise unit(far - near): measured more accurate
  // than the equivalent direction from the eye, whose short baseline (the near distance)
  // amplifies the rounding of the near point.
  const glm::dvec4 sharedH = m[2];
  const Vec3 direction = sharedH.w == 0.0 ? Vec3(sharedH) * nearH.w : farWorld - nearWorld;

  if (clipRange)
  {
    *clipRange = Interval{ 0.0, glm::length(farWorld - nearWorld) };
  }
  return Ray{ nearWorld, glm::normalize(direction) };
}

double RayGenerator::DistanceAtDepth(int i, int j, double depth) const
{
  const double x = 2.0 * (i + 0.5) / this->Width - 1.0;
  const double y = 2.0 * (j + 0.5) / this->Height - 1.0;
  const glm::dmat4& m = this->InverseViewProjection;
  const glm::dvec4 nearH = m * glm::dvec4(x, y, -1.0, 1.0);
  const glm::dvec4 atH = m * glm::dvec4(x, y, 2.0 * depth - 1.0, 1.0);
  return glm::length(Vec3(atH) / atH.w - Vec3(nearH) / nearH.w);
}

double RayGenerator::DepthOfPoint(const Vec3& world) const
{
  const glm::dvec4 clip = this->ViewProjection * glm::dvec4(world, 1.0);
  return 0.5 * (clip.z / clip.w + 1.0);
}

} // namespace vg
