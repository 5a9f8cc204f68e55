/**
 * @file vgRayGeneration.h
 * @brief Camera → rays in double precision: VTK-compatible view and projection matrices and a
 * per-pixel ray generator for orthographic and perspective cameras.
 */
#ifndef vgRayGeneration_h
#define vgRayGeneration_h

#include "vgTypes.h"

namespace vg
{

/**
 * A camera with vtkCamera's meaning of every field: ViewAngleDegrees is the full vertical view
 * angle; ParallelScale is half the viewport height in world units; NearClip and FarClip are
 * distances from Position measured along the view direction (FocalPoint - Position). Window
 * centre, view shear and stereo are VTK's defaults (centred, none, off).
 */
struct CameraParameters
{
  Vec3 Position;
  Vec3 FocalPoint;
  Vec3 ViewUp;
  double ViewAngleDegrees = 30;
  bool Parallel = false;
  double ParallelScale = 1;
  double NearClip = 0.01;
  double FarClip = 1000;
};

/// World → eye (camera looking down -z, ViewUp orthogonalised onto +y), as vtkCamera's view
/// transform.
glm::dmat4 ViewMatrix(const CameraParameters& camera);

/// Eye → clip in the OpenGL convention (NDC z in [-1, 1], near → -1), as
/// vtkCamera::GetProjectionTransformMatrix(aspect, -1, 1). aspect = width / height.
glm::dmat4 ProjectionMatrix(const CameraParameters& camera, double aspect);

/**
 * Generates one ray per pixel centre by unprojecting the near (NDC z = -1) and far (z = +1)
 * points through an inverse view-projection matrix. Works unchanged for orthographic cameras
 * (all directions equal) and perspective ones (all rays pass through the eye).
 */
class RayGenerator
{
public:
  /// The forward matrix (for DepthOfPoint) is the inverse of the one given.
  static RayGenerator FromInverseViewProjection(const glm::dmat4& inverseViewProjection,
    int width,
    int height);
  /// Builds ProjectionMatrix(camera, width / height) * ViewMatrix(camera) and inverts it.
  static RayGenerator FromCamera(const CameraParameters& camera, int width, int height);

  /**
   * The ray through the centre of pixel (i, j): i in [0, width) left to right, j in [0, height)
   * bottom to top, NDC x = 2 (i + 0.5) / width - 1. Origin is the point on the near clipping
   * plane, Direction the unit vector towards the point on the far plane, and *clipRange (if not
   * null) is [0, |far - near|], so t in *clipRange spans exactly the clipping range.
   */
  Ray PixelRay(int i, int j, Interval* clipRange) const;

  /// As PixelRay, for any NDC (x, y), e.g. to supersample within a pixel.
  Ray NDCRay(double xNDC, double yNDC, Interval* clipRange) const;

  /// Distance along PixelRay(i, j) from its origin to the point at window depth `depth` (what
  /// a depth buffer stores): where opaque geometry stops the ray.
  double DistanceAtDepth(int i, int j, double depth) const;

  /// Window depth in [0, 1] of a world point ((z_ndc + 1) / 2, OpenGL convention): near plane
  /// → 0, far plane → 1. Used to intermix with opaque geometry's depth buffer.
  double DepthOfPoint(const Vec3& world) const;

  int GetWidth() const
  {
    return this->Width;
  }
  int GetHeight() const
  {
    return this->Height;
  }
  const glm::dmat4& GetViewProjection() const
  {
    return this->ViewProjection;
  }
  const glm::dmat4& GetInverseViewProjection() const
  {
    return this->InverseViewProjection;
  }

private:
  RayGenerator(const glm::dmat4& viewProjection,
    const glm::dmat4& inverseViewProjection,
    int width,
    int height);

  glm::dmat4 ViewProjection;
  glm::dmat4 InverseViewProjection;
  int Width;
  int Height;
};

} // namespace vg

#endif
