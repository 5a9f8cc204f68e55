/**
 * @file vgShading.h
 * @brief How a sample is lit: directional lights, Blinn–Phong coefficients with a tabulated
 * specular power, and the optional gradient-magnitude opacity.
 *
 * The ray caster applies it (vgRayCasterClassify.h); the reference integrator has its own
 * exact implementation of the same model (vgReferenceIntegrator.h), so that it checks this
 * one instead of sharing its arithmetic. Plain data, no kernel.
 */
#ifndef vgShading_h
#define vgShading_h

#include "vgTypes.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace vg
{

class TransferTable;

/// A light as the shading sees it: directional, world space, colours already times intensity.
struct ShadingLight
{
  Vec3 ToLight{ 0.0, 0.0, 1.0 }; ///< unit vector from the scene towards the light
  Vec3 Diffuse{ 0.0 };
  Vec3 Specular{ 0.0 };
};

/**
 * Blinn–Phong shading with vtkVolumeProperty's coefficients, as VTK's CPU mapper defines it:
 * for a sample of premultiplied colour (c·a, a) and unit normal n facing the viewer (two-sided
 * lighting), colour' = D·(c·a) + S·a with D = ka + Σ kd·max(n·L, 0)·Ld and
 * S = Σ ks·max(n·H, 0)^p·Ls, H = normalize(L - V), V the ray direction (the ambient light is
 * white, counted once, as in VTK's GPU mapper). n = -∇f/|∇f| from the
 * reconstruction's central differences (world units); a gradient whose magnitude is below
 * TinyGradient is not normalised (that would amplify noise into a random normal): such a
 * sample gets the ambient term only.
 */
struct ShadingSettings
{
  bool Enabled = false;
  double Ambient = 0.1, Diffuse = 0.7, Specular = 0.2, SpecularPower = 10;
  std::vector<ShadingLight> Lights;
  /// ∇_world f = IndexGradientToWorld · ∇_index f (the transpose of world → index).
  glm::dmat3 IndexGradientToWorld{ 1.0 };
  /// Gradient magnitudes (scalar units per world unit) below this give no normal.
  double TinyGradient = 0;
  /// x^SpecularPower at x = i / (N - 1), interpolated linearly: replaces a pow() per sample and
  /// light. With N = 2049 the error is at most p(p-1)/8 · (1/2048)² (2.7e-6 for p = 10).
  std::vector<float> SpecularTable;

  /// Fills SpecularTable for the current SpecularPower.
  void BuildSpecularTable(std::size_t n = 2049)
  {
    this->SpecularTable.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      this->SpecularTable[i] =
        static_cast<float>(std::pow(static_cast<double>(i) / (n - 1), this->SpecularPower));
    }
  }

  double SpecularTerm(double nDotH) const
  {
    if (this->SpecularTable.size() < 2)
    {
      return std::pow(nDotH, this->SpecularPower);
    }
    const double x = (nDotH < 1 ? nDotH : 1) * static_cast<double>(this->SpecularTable.size() - 1);
    const std::size_t i = static_cast<std::size_t>(static_cast<std::int64_t>(x)); // x >= 0
    if (i + 1 >= this->SpecularTable.size())
    {
      return this->SpecularTable.back();
    }
    const double f = x - static_cast<double>(i);
    return this->SpecularTable[i] + f * (this->SpecularTable[i + 1] - this->SpecularTable[i]);
  }
};

/**
 * Optional gradient-magnitude opacity: the property's gradient opacity function at |∇f| (scalar
 * units per world unit) multiplies each sample's opacity. Table is the one the classification
 * filter uses (vtkVGTransferTable::GetGradientOpacityTable: its unit opacity is the factor).
 */
struct GradientOpacitySettings
{
  bool Enabled = false;
  const TransferTable* Table = nullptr;
};

} // namespace vg

#endif
