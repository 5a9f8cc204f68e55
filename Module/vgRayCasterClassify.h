/**
 * @file vgRayCasterClassify.h
 * @brief RayCaster, one sample: its reconstruction and classification (post or pre),
 * the last partial step's opacity, gradient-magnitude opacity and Blinn–Phong shading.
 *
 * Part of RayCaster (vgRayCasterCore.h); include vgRayCaster.h.
 */
#ifndef vgRayCasterClassify_h
#define vgRayCasterClassify_h

#include "vgRayCasterCore.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace vg
{

/// Premultiplied colour of sample k with its step's opacity, shaded and weighted by the
/// gradient opacity when those are on; false for an empty (non-finite) sample. The last
/// segment is shorter than Δs and gets its own opacity.
template <typename Scalar_t>
VG_ALWAYS_INLINE bool RayCaster<Scalar_t>::Classify(
  const RaySegment& s, std::int64_t k, RGBA& rgba) const
{
  const Vec3 p = s.IndexRay.Origin + this->SampleT(s, k) * s.IndexRay.Direction;
  if (this->Geometry.Cropped(p))
  {
    return false;
  }
  if (this->PreClassify)
  {
    return this->ClassifyCorners(s, k, p, rgba);
  }
  const double value = this->Volume.Sample(p, this->Settings.Linear, s.Cache);
  double c;
  if (!this->Table.Coordinate(value, c))
  {
    return false;
  }
  if (k + 1 < s.Count)
  {
    rgba = this->Table.StepColor(c);
  }
  else
  {
    const double length = s.Lattice.Length(k);
    rgba = length < this->Settings.SampleDistance
      ? this->Table.PartialStepColor(
          c, length / this->Settings.UnitDistance, this->Settings.ExactOpacity)
      : this->Table.StepColor(c);
  }
  if (this->NeedsGradient && rgba.A > 0.0f)
  {
    this->ApplyGradientTerms(rgba, p, value, s);
  }
  return true;
}

/// Pre-classification of sample k at p: the cell's voxels classified one by one (a
/// non-finite voxel is transparent), their premultiplied colours interpolated.
template <typename Scalar_t>
inline bool RayCaster<Scalar_t>::ClassifyCorners(
  const RaySegment& s, std::int64_t k, const Vec3& p, RGBA& rgba) const
{
  double w[3];
  this->Volume.Cell(p, s.Cache, w);
  const double length = s.Lattice.Length(k);
  rgba = length < this->Settings.SampleDistance
    ? this->Table.PreClassifiedPartialStepColor(
        s.Cache.Corner, w, length / this->Settings.UnitDistance, this->Settings.ExactOpacity)
    : this->Table.PreClassifiedStepColor(s.Cache.Corner, w);
  if (this->NeedsGradient && rgba.A > 0.0f)
  {
    this->ApplyGradientTerms(rgba, p, Trilinear(s.Cache.Corner, w), s);
  }
  return true;
}

/// Gradient opacity and shading of one classified sample (only samples with opacity > 0).
template <typename Scalar_t>
inline void RayCaster<Scalar_t>::ApplyGradientTerms(
  RGBA& rgba, const Vec3& p, double value, const RaySegment& s) const
{
  const Vec3& view = s.ViewDirection;
  const Vec3 gIndex = this->Volume.Gradient(p, this->Settings.Linear, value);
  const Vec3 g = this->Settings.Shading.IndexGradientToWorld * gIndex;
  const double magnitude = glm::length(g);
  const GradientOpacitySettings& go = this->Settings.GradientOpacity;
  if (go.Enabled)
  {
    const float weight = static_cast<float>(go.Table->ClassifyScalar(magnitude).A);
    rgba.R *= weight;
    rgba.G *= weight;
    rgba.B *= weight;
    rgba.A *= weight;
  }
  const ShadingSettings& shading = this->Settings.Shading;
  if (!shading.Enabled)
  {
    return;
  }
  // Ambient light is white and counted once, as VTK's GPU mapper does (vtkLight's own ambient
  // colour defaults to black, which would switch ambient off).
  Vec3 diffuse(shading.Ambient), specular(0.0);
  const bool hasNormal = magnitude >= shading.TinyGradient && magnitude > 0;
  if (hasNormal)
  {
    // n = sign · g / |g| with sign = -1 (n = -∇f/|∇f|), flipped to +1 when that n faces away
    // from the viewer (two-sided lighting: n·V > 0, i.e. g·V < 0). The dot products are taken
    // with g and scaled by sign / |g| afterwards, n·X = (g·X) · (sign / |g|), instead of
    // normalising g first: the same value up to the rounding of one product, and the dots do
    // not wait for the square root and the division.
    const double scale = (glm::dot(g, view) < 0 ? 1.0 : -1.0) / magnitude;
    for (std::size_t l = 0; l < shading.Lights.size(); ++l)
    {
      const ShadingLight& light = shading.Lights[l];
      const double nDotL = glm::dot(g, light.ToLight) * scale;
      if (nDotL > 0)
      {
        diffuse += shading.Diffuse * nDotL * light.Diffuse;
        const double nDotH =
          glm::dot(g, l < 8 ? s.Half[l] : glm::normalize(light.ToLight - view)) * scale;
        if (nDotH > 0)
        {
          specular += shading.Specular * shading.SpecularTerm(nDotH) * light.Specular;
        }
      }
    }
  }
  const double a = rgba.A;
  auto shade = [a](float premultiplied, double d, double sp)
  {
    // Premultiplied colour in [0, alpha], whatever the coefficients and lights (NaN: 0).
    const double v = d * premultiplied + sp * a;
    return static_cast<float>(v > 0 ? (v < a ? v : a) : 0.0);
  };
  rgba.R = shade(rgba.R, diffuse.x, specular.x);
  rgba.G = shade(rgba.G, diffuse.y, specular.y);
  rgba.B = shade(rgba.B, diffuse.z, specular.z);
}

} // namespace vg

#endif
