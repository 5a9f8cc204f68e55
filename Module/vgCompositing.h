/**
 * @file vgCompositing.h
 * @brief Premultiplied-RGBA compositing operators and opacity models (the hot loop; header-only).
 *
 * Colours are premultiplied (R, G, B <= A for a physically meaningful sample), so "over" is one
 * multiply-add per channel in either order.
 */
#ifndef vgCompositing_h
#define vgCompositing_h

#include "vgTypes.h"

#include <cmath>
#include <cstddef>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace vg
{

/**
 * A ray's running pixel, accumulated in double: samples stay float (table precision), but the
 * sum over 10⁵–10⁶ steps of a tiny sample distance keeps its accuracy (in float, 10⁶ steps of
 * α ≈ 1e-6 drift by ~4e-4; in double by < 1e-9).
 */
struct AccumulatedRGBA
{
  double R = 0, G = 0, B = 0, A = 0;
  RGBA ToFloat() const
  {
    return RGBA{ static_cast<float>(this->R), static_cast<float>(this->G),
      static_cast<float>(this->B), static_cast<float>(this->A) };
  }
};

/**
 * Front-to-back "under": dst is everything nearer than src. dst += (1 - dst.A) src. Pixel is
 * RGBA (float) or AccumulatedRGBA (double); the arithmetic is in the pixel's precision.
 */
template <class Pixel>
inline void CompositeFrontToBack(Pixel& dst, const RGBA& src)
{
  using Real = decltype(dst.A);
  const Real transparency = Real(1) - dst.A;
  dst.R += transparency * src.R;
  dst.G += transparency * src.G;
  dst.B += transparency * src.B;
  dst.A += transparency * src.A;
}

/**
 * A front-to-back accumulator for a hot loop: CompositeFrontToBack on an AccumulatedRGBA, with
 * the four channels in two SSE2 registers where the target has them (any x86-64), so that one
 * step is two multiplies and two adds instead of four each and the pixel stays out of memory.
 * Per channel it computes exactly CompositeFrontToBack's (1 - A) · src + dst in double (the
 * same operations, no fused multiply-add), so the pixel is the same bit for bit.
 */
class FrontToBackAccumulator
{
public:
  VG_ALWAYS_INLINE explicit FrontToBackAccumulator(const AccumulatedRGBA& p)
  {
#if defined(__SSE2__)
    this->RG = _mm_set_pd(p.G, p.R);
    this->BA = _mm_set_pd(p.A, p.B);
#else
    this->P = p;
#endif
  }
  VG_ALWAYS_INLINE double Alpha() const
  {
#if defined(__SSE2__)
    return _mm_cvtsd_f64(_mm_unpackhi_pd(this->BA, this->BA));
#else
    return this->P.A;
#endif
  }
  VG_ALWAYS_INLINE void Under(const RGBA& src)
  {
#if defined(__SSE2__)
    const __m128 colour = _mm_loadu_ps(&src.R);
    const __m128d transparency = _mm_set1_pd(1.0 - this->Alpha());
    this->RG = _mm_add_pd(this->RG, _mm_mul_pd(transparency, _mm_cvtps_pd(colour)));
    this->BA =
      _mm_add_pd(this->BA, _mm_mul_pd(transparency, _mm_cvtps_pd(_mm_movehl_ps(colour, colour))));
#else
    CompositeFrontToBack(this->P, src);
#endif
  }
  VG_ALWAYS_INLINE AccumulatedRGBA Get() const
  {
#if defined(__SSE2__)
    AccumulatedRGBA p;
    _mm_storel_pd(&p.R, this->RG);
    _mm_storeh_pd(&p.G, this->RG);
    _mm_storel_pd(&p.B, this->BA);
    _mm_storeh_pd(&p.A, this->BA);
    return p;
#else
    return this->P;
#endif
  }

private:
#if defined(__SSE2__)
  __m128d RG, BA; // (R, G) and (B, A), low lane first
#else
  AccumulatedRGBA P;
#endif
};

/// Back-to-front "over": dst is everything farther than src. dst = src + (1 - src.A) dst.
template <class Pixel>
inline void CompositeBackToFront(Pixel& dst, const RGBA& src)
{
  using Real = decltype(dst.A);
  const Real transparency = Real(1) - static_cast<Real>(src.A);
  dst.R = src.R + transparency * dst.R;
  dst.G = src.G + transparency * dst.G;
  dst.B = src.B + transparency * dst.B;
  dst.A = src.A + transparency * dst.A;
}

/**
 * Composites samples[0] (nearest) to samples[n - 1], stopping right after the sample that brings
 * the accumulated A to terminationOpacity or above. A threshold >= 1 (or NaN) disables early
 * termination. Everything left out is weighted by at most 1 - A <= 1 - terminationOpacity, so for
 * valid premultiplied samples the error in every channel is at most 1 - terminationOpacity.
 * *samplesUsed (if not null) receives how many samples were composited.
 */
inline RGBA CompositeSequenceFrontToBack(
  const RGBA* samples, std::size_t n, double terminationOpacity, std::size_t* samplesUsed)
{
  RGBA accumulated{ 0.0f, 0.0f, 0.0f, 0.0f };
  std::size_t used = 0;
  if (terminationOpacity < 1.0)
  {
    while (used < n)
    {
      CompositeFrontToBack(accumulated, samples[used++]);
      // Compared in double: a float copy of the threshold could round below it.
      if (accumulated.A >= terminationOpacity)
      {
        break;
      }
    }
  }
  else
  {
    for (; used < n; ++used)
    {
      CompositeFrontToBack(accumulated, samples[used]);
    }
  }
  if (samplesUsed)
  {
    *samplesUsed = used;
  }
  return accumulated;
}

/// Composites samples[n - 1] (farthest) first, then towards samples[0]; no early termination.
inline RGBA CompositeSequenceBackToFront(const RGBA* samples, std::size_t n)
{
  RGBA accumulated{ 0.0f, 0.0f, 0.0f, 0.0f };
  for (std::size_t k = n; k > 0; --k)
  {
    CompositeBackToFront(accumulated, samples[k - 1]);
  }
  return accumulated;
}

/**
 * mu * u = -log(1 - a): the extinction coefficient mu times the unit distance u, from the opacity
 * a that the transfer function gives over the unit distance (VTK's ScalarOpacityUnitDistance
 * convention). a is clamped to [0, 1]; a == 1 gives +inf; NaN gives 0 (a NaN sample is treated as
 * empty space rather than poisoning the ray).
 */
inline double ExtinctionFromUnitOpacity(double opacityPerUnitLength)
{
  if (!(opacityPerUnitLength > 0.0)) // also NaN
  {
    return 0.0;
  }
  if (opacityPerUnitLength >= 1.0)
  {
    return std::numeric_limits<double>::infinity();
  }
  // log1p keeps full relative precision for tiny a, where log(1 - a) would round 1 - a.
  return -std::log1p(-opacityPerUnitLength);
}

/**
 * Exact opacity of a step of length stepOverUnitDistance * u: 1 - (1 - a)^(step / u) =
 * 1 - exp(-mu step), evaluated as -expm1(log1p(-a) step / u) so tiny opacities and tiny steps keep
 * full relative precision. Composing N steps of step / N gives exactly (in exact arithmetic) one
 * step of step, so the image does not depend on the sample distance through this model.
 * a is clamped to [0, 1]; NaN a gives 0. a == 0 → 0; a == 1 → 1 for any step > 0. A step that is
 * not > 0 (or NaN) gives 0.
 */
inline double OpacityExact(double opacityPerUnitLength, double stepOverUnitDistance)
{
  if (!(opacityPerUnitLength > 0.0) || !(stepOverUnitDistance > 0.0))
  {
    return 0.0;
  }
  if (opacityPerUnitLength >= 1.0)
  {
    return 1.0;
  }
  return -std::expm1(std::log1p(-opacityPerUnitLength) * stepOverUnitDistance);
}

/**
 * First-order opacity mu step (the Taylor term of 1 - exp(-x), x = mu step), clamped to [0, 1].
 * It always overestimates: 0 <= Taylor - Exact <= x^2 / 2 (the truncation error is
 * x^2/2 - x^3/6 + ..., and after clamping at 1 the error exp(-x) is still below x^2 / 2).
 * Same input conventions as OpacityExact.
 */
inline double OpacityTaylor(double opacityPerUnitLength, double stepOverUnitDistance)
{
  if (!(opacityPerUnitLength > 0.0) || !(stepOverUnitDistance > 0.0))
  {
    return 0.0;
  }
  const double opticalDepth =
    ExtinctionFromUnitOpacity(opacityPerUnitLength) * stepOverUnitDistance;
  return opticalDepth < 1.0 ? opticalDepth : 1.0;
}

} // namespace vg

#endif
