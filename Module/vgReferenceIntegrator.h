/**
 * @file vgReferenceIntegrator.h
 * @brief The reference renderer's ray integrator: a deliberately simple, separate code path that
 * converges to the volume-rendering integral of the reconstructed field, against which every
 * fast technique's error is measured.
 *
 * What makes it a reference, and what it shares with the techniques under test:
 * - The same reconstruction (nearest or trilinear, implemented again here in double) and the same
 *   optical model: extinction μ(s) = -ln(1 - a(s)) / u from VTK's per-unit-distance opacity a,
 *   emission colour c(s), Blinn–Phong shading with the same gradient definition.
 * - None of the techniques' shortcuts: double precision, the exact exponential, no early ray
 *   termination (a ray stops only once its transmittance is below 1e-12, which bounds what is
 *   left out by 1e-12), no space leaping, no classification tables (the transfer functions are
 *   tabulated at 2^20 intervals, see ReferenceTransfer).
 * - Rays are split at the cell faces they cross (integer planes for trilinear, half-integer ones
 *   for nearest), so the integrand is smooth inside each piece except where it crosses a
 *   transfer-function node. Integrals use the midpoint rule on each piece with steps of at most
 *   the initial step h (1/16 voxel), halved per ray until no channel of the pixel changes by
 *   more than the tolerance (1e-6); the midpoint rule's error is O(h²).
 * - Maximum / minimum intensity and iso-surfaces need no refinement: along a ray inside one
 *   trilinear cell the field is a cubic polynomial, whose extremes (end points and roots of the
 *   derivative) and crossings (bisection on monotone pieces, to rounding) are found exactly;
 *   under nearest reconstruction the field is constant on each piece.
 */
#ifndef vgReferenceIntegrator_h
#define vgReferenceIntegrator_h

#include "vgBlendMode.h"
#include "vgShading.h"
#include "vgTrilinear.h" // CentralDifferences
#include "vgTypes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace vg
{

/**
 * A transfer function tabulated finely in double: straight colour (R, G, B) and opacity per unit
 * distance A at Count + 1 equally spaced scalars over [Min, Max], interpolated linearly. For the
 * piecewise-linear functions VTK uses the interpolation is exact except in the Count-th of the
 * range around each node, where it is off by at most |Δslope|·(Max - Min) / (4 Count).
 */
struct ReferenceTransfer
{
  double Min = 0, Max = 0;
  std::vector<double> Values; ///< 4 per entry

  void Lookup(double s, double out[4]) const
  {
    const std::size_t last = this->Values.size() / 4 - 1;
    double x = this->Max > this->Min ? (s - this->Min) / (this->Max - this->Min) * last : 0.0;
    x = x < 0 ? 0 : (x > static_cast<double>(last) ? static_cast<double>(last) : x);
    std::size_t i = static_cast<std::size_t>(x);
    i = i >= last ? (last > 0 ? last - 1 : 0) : i;
    const double w = last > 0 ? x - static_cast<double>(i) : 0.0;
    const double* a = &this->Values[4 * i];
    const double* b = last > 0 ? a + 4 : a;
    for (int c = 0; c < 4; ++c)
    {
      out[c] = a[c] + w * (b[c] - a[c]);
    }
  }
};

struct ReferenceSettings
{
  BlendMode Mode = BlendMode::Composite;
  bool Linear = true;
  double UnitDistance = 1;       ///< u, world units
  double InitialStep = 1.0 / 16; ///< h, world units
  double Tolerance = 1e-6;       ///< largest change of a channel that counts as converged
  int MaxRefinements = 6;        ///< halvings of h per ray at most
  /// No pass steps finer than this (world units; vg::MaxReferenceSamplesPerRay): a halving
  /// below it is not made, and the pixel is unconverged. InitialStep must not be below it.
  double LeastStep = 0;
  double ScalarRange[2] = { 0, 1 };
  double AverageRange[2] = { -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  std::vector<double> IsoValues;                      ///< ascending
  const ReferenceTransfer* GradientOpacity = nullptr; ///< opacity (A) of |∇f|, or null
  /// The ray caster's shading settings (vgShading.h), applied here with the exact pow() (the
  /// SpecularTable is not read).
  ShadingSettings Shading;
};

/// One pixel of the reference.
struct ReferenceResult
{
  double RGBA[4] = { 0, 0, 0, 0 };                        ///< premultiplied
  double HitT = std::numeric_limits<double>::quiet_NaN(); ///< first contribution, NaN: none
  bool Converged = true;
  int Refinements = 0;
  std::int64_t Samples = 0;
};

/// What shading needs of a ray, computed once per ray: its unit world direction and the
/// Blinn half vector normalize(L - V) of every light.
struct ReferenceRayView
{
  Vec3 View;
  std::vector<Vec3> Half;
};

template <typename T>
class ReferenceIntegrator
{
public:
  ReferenceIntegrator(const T* data, const std::int64_t dims[3], const ReferenceTransfer& transfer,
    const ReferenceSettings& settings)
    : Data(data)
    , Transfer(transfer)
    , Settings(settings)
  {
    std::int64_t stride = 1;
    for (int a = 0; a < 3; ++a)
    {
      this->Dims[a] = dims[a];
      this->Last[a] = dims[a] - 1;
      this->Stride[a] = stride;
      stride *= dims[a];
    }
    const double span = settings.ScalarRange[1] - settings.ScalarRange[0];
    this->NormalisedScale = InverseScalarSpan(span); // 0 (every value 1) for a zero range
  }

  /**
   * Integrates along indexRay (t in world units, the direction the index-space image of a unit
   * world direction) over inside = [t_entry, t_exit]; viewDirection is the unit world direction.
   */
  ReferenceResult Cast(const Ray& indexRay, const Interval& inside, const Vec3& viewDirection) const
  {
    ReferenceResult result;
    if (inside.IsEmpty() || !(inside.Far > inside.Near))
    {
      return result;
    }
    std::vector<double> cuts = this->Pieces(indexRay, inside);
    ReferenceRayView view{ viewDirection, {} };
    for (const ShadingLight& light : this->Settings.Shading.Lights)
    {
      view.Half.push_back(glm::normalize(light.ToLight - viewDirection));
    }
    switch (this->Settings.Mode)
    {
      case BlendMode::MaximumIntensity:
      case BlendMode::MinimumIntensity:
        this->Extremum(indexRay, cuts, result);
        return result;
      case BlendMode::Isosurface:
        this->Isosurface(indexRay, cuts, view, result);
        return result;
      default:
        break;
    }
    // Integrals: midpoint rule at step h, halved until the pixel stops changing.
    double h = this->Settings.InitialStep;
    ReferenceResult previous;
    this->Integrate(indexRay, cuts, view, h, previous);
    std::int64_t samples = previous.Samples;
    for (int level = 1; level <= this->Settings.MaxRefinements; ++level)
    {
      if (0.5 * h < this->Settings.LeastStep)
      {
        break; // the bound on a pass's samples: unconverged
      }
      h *= 0.5;
      ReferenceResult next;
      this->Integrate(indexRay, cuts, view, h, next);
      samples += next.Samples;
      double change = 0;
      for (int c = 0; c < 4; ++c)
      {
        change = std::max(change, std::abs(next.RGBA[c] - previous.RGBA[c]));
      }
      previous = next;
      previous.Refinements = level;
      if (change <= this->Settings.Tolerance)
      {
        previous.Converged = true;
        previous.Samples = samples;
        return previous;
      }
    }
    previous.Converged = this->Settings.MaxRefinements == 0;
    previous.Samples = samples;
    return previous;
  }

  /// The reconstructed field at index-space point p, clamped to the volume (NaN if a voxel it
  /// uses is NaN: the weighted sum is written so that 0 · NaN stays NaN, as in the techniques).
  double Field(const Vec3& p) const
  {
    std::int64_t base = 0;
    if (!this->Settings.Linear)
    {
      for (int a = 0; a < 3; ++a)
      {
        const double x = std::floor(p[a] + 0.5);
        const std::int64_t i = x < 0
          ? 0
          : (x > static_cast<double>(this->Last[a]) ? this->Last[a] : static_cast<std::int64_t>(x));
        base += i * this->Stride[a];
      }
      return static_cast<double>(this->Data[base]);
    }
    double w[3];
    std::int64_t step[3];
    for (int a = 0; a < 3; ++a)
    {
      const double last = static_cast<double>(this->Last[a]);
      const double x = p[a] < 0 ? 0.0 : (p[a] > last ? last : p[a]);
      std::int64_t i = static_cast<std::int64_t>(x);
      i = i >= this->Last[a] && i > 0 ? this->Last[a] - 1 : i;
      w[a] = x - static_cast<double>(i);
      base += i * this->Stride[a];
      step[a] = this->Last[a] > 0 ? this->Stride[a] : 0; // a one-voxel axis has no neighbour
    }
    const T* v = this->Data + base;
    auto at = [v](std::int64_t offset)
    {
      return static_cast<double>(v[offset]);
    };
    auto lerp = [](double a, double b, double t)
    {
      return a + t * (b - a);
    };
    const double x00 = lerp(at(0), at(step[0]), w[0]);
    const double x10 = lerp(at(step[1]), at(step[1] + step[0]), w[0]);
    const double x01 = lerp(at(step[2]), at(step[2] + step[0]), w[0]);
    const double x11 = lerp(at(step[2] + step[1]), at(step[2] + step[1] + step[0]), w[0]);
    return lerp(lerp(x00, x10, w[1]), lerp(x01, x11, w[1]), w[2]);
  }

private:
  /// Ray parameters where indexRay crosses a cell face (or a nearest-voxel boundary), with the
  /// two ends of `inside`, ascending.
  std::vector<double> Pieces(const Ray& ray, const Interval& inside) const
  {
    std::vector<double> cuts{ inside.Near, inside.Far };
    const double offset = this->Settings.Linear ? 0.0 : 0.5;
    for (int a = 0; a < 3; ++a)
    {
      const double d = ray.Direction[a];
      if (d == 0)
      {
        continue;
      }
      const double x0 = ray.Origin[a] + inside.Near * d, x1 = ray.Origin[a] + inside.Far * d;
      const double lo = std::min(x0, x1), hi = std::max(x0, x1);
      for (double plane = std::ceil(lo - offset) + offset; plane < hi; plane += 1.0)
      {
        const double t = (plane - ray.Origin[a]) / d;
        if (t > inside.Near && t < inside.Far)
        {
          cuts.push_back(t);
        }
      }
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    return cuts;
  }

  Vec3 At(const Ray& ray, double t) const
  {
    return ray.Origin + t * ray.Direction;
  }

  double Normalised(double v) const
  {
    return this->NormalisedScale > 0 ? (v - this->Settings.ScalarRange[0]) * this->NormalisedScale
                                     : 1.0;
  }

  /// The gradient of the reconstruction in index units: vg::CentralDifferences, the ray
  /// caster's definition, of this integrator's own field.
  Vec3 IndexGradient(const Vec3& p, double centre) const
  {
    return CentralDifferences(
      p, this->Last, centre, [this](const Vec3& q) { return this->Field(q); });
  }

  /// Gradient-opacity weight and Blinn–Phong shading of a straight colour (the ray caster's
  /// model: white ambient, two-sided normal, shaded colour clamped to 1), exact pow().
  void GradientTerms(const Vec3& p, double value, const ReferenceRayView& view, double rgb[3],
    double& extinctionWeight) const
  {
    const ReferenceSettings& settings = this->Settings;
    const ShadingSettings& s = settings.Shading;
    const Vec3 g = s.IndexGradientToWorld * this->IndexGradient(p, value);
    const double magnitude = glm::length(g);
    if (settings.GradientOpacity)
    {
      double go[4];
      settings.GradientOpacity->Lookup(magnitude, go);
      extinctionWeight = go[3];
    }
    if (!s.Enabled)
    {
      return;
    }
    Vec3 diffuse(s.Ambient), specular(0.0);
    const bool hasNormal = magnitude >= s.TinyGradient && magnitude > 0;
    Vec3 n = hasNormal ? -g / magnitude : Vec3(0.0);
    if (glm::dot(n, view.View) > 0)
    {
      n = -n;
    }
    for (std::size_t l = 0; l < s.Lights.size(); ++l)
    {
      const ShadingLight& light = s.Lights[l];
      const double nDotL = hasNormal ? glm::dot(n, light.ToLight) : 0.0;
      if (nDotL > 0)
      {
        diffuse += s.Diffuse * nDotL * light.Diffuse;
        const double nDotH = glm::dot(n, view.Half[l]);
        if (nDotH > 0)
        {
          specular += s.Specular * std::pow(nDotH, s.SpecularPower) * light.Specular;
        }
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      const double v = diffuse[c] * rgb[c] + specular[c];
      rgb[c] = v > 0 ? std::min(v, 1.0) : 0.0; // in [0, 1] whatever the lights (NaN: 0)
    }
  }

  /// One midpoint-rule pass at step h: composite, additive or average intensity.
  void Integrate(const Ray& ray, const std::vector<double>& cuts, const ReferenceRayView& view,
    double h, ReferenceResult& out) const
  {
    const ReferenceSettings& s = this->Settings;
    const bool gradient = s.Shading.Enabled || s.GradientOpacity;
    double colour[3] = { 0, 0, 0 };
    double opticalDepth = 0; // τ: transmittance exp(-τ), accumulated as a sum for accuracy
    double sum = 0, weight = 0;
    for (std::size_t piece = 0; piece + 1 < cuts.size(); ++piece)
    {
      const double ta = cuts[piece], length = cuts[piece + 1] - ta;
      const std::int64_t n =
        std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(length / h)));
      const double step = length / static_cast<double>(n);
      for (std::int64_t m = 0; m < n; ++m)
      {
        const double t = ta + (static_cast<double>(m) + 0.5) * step;
        const Vec3 p = this->At(ray, t);
        const double v = this->Field(p);
        ++out.Samples;
        if (!std::isfinite(v))
        {
          continue; // non-finite samples are empty, as in the techniques
        }
        double tf[4];
        this->Transfer.Lookup(v, tf);
        if (s.Mode == BlendMode::Additive)
        {
          sum += tf[3] * (step / s.UnitDistance) * this->Normalised(v);
          continue;
        }
        if (s.Mode == BlendMode::AverageIntensity)
        {
          if (v >= s.AverageRange[0] && v <= s.AverageRange[1])
          {
            sum += tf[3] * this->Normalised(v) * step;
            weight += step;
          }
          continue;
        }
        if (!(tf[3] > 0))
        {
          continue;
        }
        double extinctionWeight = 1;
        if (gradient)
        {
          this->GradientTerms(p, v, view, tf, extinctionWeight);
        }
        // μ ℓ = -(ℓ / u) ln(1 - a): a = 1 gives +inf (this step is opaque), never NaN (ℓ > 0).
        const double mu =
          -(step / s.UnitDistance) * std::log1p(-std::min(tf[3], 1.0)) * extinctionWeight;
        if (!(mu > 0))
        {
          continue;
        }
        const double alpha = -std::expm1(-mu); // exact 1 - exp(-μℓ), accurate for μℓ → 0
        const double transmittance = std::exp(-opticalDepth);
        for (int c = 0; c < 3; ++c)
        {
          colour[c] += transmittance * alpha * tf[c];
        }
        if (std::isnan(out.HitT))
        {
          out.HitT = t;
        }
        opticalDepth += mu;
        if (opticalDepth > 27.7) // exp(-27.7) < 1e-12: the rest of the ray adds less than that
        {
          piece = cuts.size();
          break;
        }
      }
    }
    this->Finish(sum, weight, colour, opticalDepth, out);
  }

  /// Integrate's pixel from its sums: additive and average intensity as opaque grey in
  /// [0, 1] (an average over no kept sample stays transparent), composite as colour and
  /// opacity 1 - exp(-τ).
  void Finish(double sum, double weight, const double colour[3], double opticalDepth,
    ReferenceResult& out) const
  {
    const BlendMode mode = this->Settings.Mode;
    if (mode == BlendMode::Additive || mode == BlendMode::AverageIntensity)
    {
      if (mode == BlendMode::Additive || weight > 0)
      {
        const double value = mode == BlendMode::Additive ? sum : sum / weight;
        const double grey = std::max(0.0, std::min(value, 1.0));
        out.RGBA[0] = out.RGBA[1] = out.RGBA[2] = grey;
        out.RGBA[3] = 1;
      }
      return;
    }
    for (int c = 0; c < 3; ++c)
    {
      out.RGBA[c] = colour[c];
    }
    out.RGBA[3] = -std::expm1(-opticalDepth);
  }

  /// The field along piece [ta, tb] as the cubic c0 + c1 u + c2 u² + c3 u³, u in [0, 1]
  /// (exact for trilinear reconstruction inside one cell), from samples at u = 0, 1/3, 2/3, 1.
  void Cubic(const Ray& ray, double ta, double tb, double c[4]) const
  {
    double f[4];
    for (int q = 0; q < 4; ++q)
    {
      f[q] = this->Field(this->At(ray, ta + (tb - ta) * q / 3.0));
    }
    c[0] = f[0];
    c[1] = (-11 * f[0] + 18 * f[1] - 9 * f[2] + 2 * f[3]) / 2;
    c[2] = (18 * f[0] - 45 * f[1] + 36 * f[2] - 9 * f[3]) / 2;
    c[3] = (-9 * f[0] + 27 * f[1] - 27 * f[2] + 9 * f[3]) / 2;
  }

  /// u in (0, 1) where the cubic's derivative vanishes, ascending, appended to u.
  static void CriticalPoints(const double c[4], std::vector<double>& u)
  {
    // c1 + 2 c2 u + 3 c3 u² = 0, solved without cancellation.
    const double a = 3 * c[3], b = 2 * c[2], k = c[1];
    const double scale = std::abs(a) + std::abs(b) + std::abs(k);
    std::vector<double> roots;
    if (!(scale > 0))
    {
      return;
    }
    if (std::abs(a) <= 1e-14 * scale)
    {
      if (std::abs(b) > 1e-14 * scale)
      {
        roots.push_back(-k / b);
      }
    }
    else
    {
      const double disc = b * b - 4 * a * k;
      if (disc >= 0)
      {
        const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
        roots.push_back(q / a);
        if (q != 0)
        {
          roots.push_back(k / q);
        }
      }
    }
    std::sort(roots.begin(), roots.end());
    for (double r : roots)
    {
      if (r > 0 && r < 1)
      {
        u.push_back(r);
      }
    }
  }

  /// Points of [ta, tb] splitting it into pieces where the field is monotone (ends included).
  std::vector<double> MonotonePieces(const Ray& ray, double ta, double tb) const
  {
    std::vector<double> u{ 0.0 };
    if (this->Settings.Linear)
    {
      double c[4];
      this->Cubic(ray, ta, tb, c);
      CriticalPoints(c, u);
    }
    u.push_back(1.0);
    for (double& x : u)
    {
      x = ta + x * (tb - ta);
    }
    return u;
  }

  void Extremum(const Ray& ray, const std::vector<double>& cuts, ReferenceResult& out) const
  {
    const bool maximum = this->Settings.Mode == BlendMode::MaximumIntensity;
    double best =
      maximum ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    bool found = false;
    for (std::size_t piece = 0; piece + 1 < cuts.size(); ++piece)
    {
      const double ta = cuts[piece], tb = cuts[piece + 1];
      // Nearest: constant on the piece (its midpoint); trilinear: the cubic's extremes lie at
      // its ends or where its derivative vanishes.
      std::vector<double> ts;
      if (this->Settings.Linear)
      {
        ts = this->MonotonePieces(ray, ta, tb);
      }
      else
      {
        ts.push_back(0.5 * (ta + tb));
      }
      for (double t : ts)
      {
        const double v = this->Field(this->At(ray, t));
        ++out.Samples;
        if (std::isfinite(v) && (maximum ? v > best : v < best))
        {
          best = v;
          out.HitT = t;
          found = true;
        }
      }
    }
    if (!found)
    {
      out.HitT = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    double tf[4];
    this->Transfer.Lookup(best, tf);
    const double a = std::min(tf[3], 1.0);
    out.RGBA[0] = tf[0] * a;
    out.RGBA[1] = tf[1] * a;
    out.RGBA[2] = tf[2] * a;
    out.RGBA[3] = a;
  }

  /// Every crossing of every iso value in ray order, composited front to back with the
  /// transfer function's unit colour and opacity at the value, shaded at the hit.
  void Isosurface(const Ray& ray, const std::vector<double>& cuts, const ReferenceRayView& view,
    ReferenceResult& out) const
  {
    const std::vector<double>& iso = this->Settings.IsoValues;
    double colour[3] = { 0, 0, 0 }, transmittance = 1;
    struct Hit
    {
      double Distance, Value;
    };
    std::vector<Hit> hits;
    for (std::size_t piece = 0; piece + 1 < cuts.size() && transmittance > 0; ++piece)
    {
      const std::vector<double> ts = this->Settings.Linear
        ? this->MonotonePieces(ray, cuts[piece], cuts[piece + 1])
        : std::vector<double>{ cuts[piece], cuts[piece + 1] };
      hits.clear();
      for (std::size_t q = 0; q + 1 < ts.size(); ++q)
      {
        double ta = ts[q], tb = ts[q + 1];
        double fa, fb;
        if (this->Settings.Linear)
        {
          fa = this->Field(this->At(ray, ta));
          fb = this->Field(this->At(ray, tb));
        }
        else
        {
          // Nearest: the value jumps at the piece boundary; this piece's value holds inside.
          fa = piece > 0 ? this->Field(this->At(ray, 0.5 * (cuts[piece - 1] + ta)))
                         : std::numeric_limits<double>::quiet_NaN();
          fb = this->Field(this->At(ray, 0.5 * (ta + tb)));
          tb = ta; // the crossing, if any, is at the boundary itself
        }
        out.Samples += 2;
        if (!std::isfinite(fa) || !std::isfinite(fb))
        {
          continue;
        }
        for (double v : iso)
        {
          const double ga = fa - v, gb = fb - v;
          if (!((ga < 0 && gb > 0) || (ga > 0 && gb < 0) || (gb == 0 && ga != 0)))
          {
            continue;
          }
          hits.push_back(Hit{ this->Settings.Linear ? this->Bisect(ray, ta, ga, tb, v) : tb, v });
        }
      }
      std::sort(hits.begin(), hits.end(),
        [](const Hit& a, const Hit& b) { return a.Distance < b.Distance; });
      for (const Hit& hit : hits)
      {
        double tf[4];
        this->Transfer.Lookup(hit.Value, tf);
        const double a = std::min(tf[3], 1.0);
        if (!(a > 0))
        {
          continue;
        }
        double extinctionWeight = 1;
        if (this->Settings.Shading.Enabled || this->Settings.GradientOpacity)
        {
          this->GradientTerms(this->At(ray, hit.Distance), hit.Value, view, tf, extinctionWeight);
        }
        const double alpha = a * extinctionWeight;
        for (int c = 0; c < 3; ++c)
        {
          colour[c] += transmittance * alpha * tf[c];
        }
        if (std::isnan(out.HitT))
        {
          out.HitT = hit.Distance;
        }
        transmittance *= 1 - alpha;
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      out.RGBA[c] = colour[c];
    }
    out.RGBA[3] = 1 - transmittance;
  }

  /// The crossing of v on a monotone piece [ta, tb] (ga = f(ta) - v), bisected to rounding.
  double Bisect(const Ray& ray, double ta, double ga, double tb, double v) const
  {
    for (int i = 0; i < 200; ++i)
    {
      const double tm = 0.5 * (ta + tb);
      if (!(tm > ta && tm < tb))
      {
        break; // the interval is down to adjacent doubles
      }
      const double gm = this->Field(this->At(ray, tm)) - v;
      if ((gm < 0) == (ga < 0) && gm != 0)
      {
        ta = tm;
        ga = gm;
      }
      else
      {
        tb = tm;
      }
    }
    return tb;
  }

  const T* Data;
  std::int64_t Dims[3];
  std::int64_t Last[3];
  std::int64_t Stride[3];
  const ReferenceTransfer& Transfer;
  const ReferenceSettings& Settings;
  double NormalisedScale;
};

} // namespace vg

#endif
