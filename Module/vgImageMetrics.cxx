#include "vgImageMetrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace vg
{
namespace
{
constexpr int SSIMRadius = 5; // 11 x 11 window
constexpr double SSIMSigma = 1.5;
constexpr double C1 = 0.01 * 0.01; // (K1 L)², L = 1
constexpr double C2 = 0.03 * 0.03; // (K2 L)²

/// One pass of Blur along x (dx = 1) or y (dx = 0): the window cut at the border and
/// renormalised.
void BlurPass(const std::vector<double>& in, std::vector<double>& out, int w, int h,
  const double* kernel, bool alongX)
{
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      double sum = 0, weight = 0;
      for (int d = -SSIMRadius; d <= SSIMRadius; ++d)
      {
        const int xx = alongX ? x + d : x, yy = alongX ? y : y + d;
        if (xx >= 0 && xx < w && yy >= 0 && yy < h)
        {
          sum += kernel[d + SSIMRadius] * in[static_cast<std::size_t>(yy) * w + xx];
          weight += kernel[d + SSIMRadius];
        }
      }
      out[static_cast<std::size_t>(y) * w + x] = sum / weight;
    }
  }
}

/// Separable Gaussian blur of one plane with the window cut at the border and renormalised
/// (each output is a weighted mean over the part of the window inside the image).
void Blur(
  const std::vector<double>& in, std::vector<double>& out, int w, int h, const double* kernel)
{
  std::vector<double> tmp(in.size());
  BlurPass(in, tmp, w, h, kernel, true);
  out.assign(in.size(), 0.0);
  BlurPass(tmp, out, w, h, kernel, false);
}

/// Mean SSIM of one channel (non-finite values replaced by 0 in a copy, already counted).
double ChannelSSIM(const float* a, const float* b, int w, int h, int stride, int channel)
{
  const std::size_t n = static_cast<std::size_t>(w) * h;
  double kernel[2 * SSIMRadius + 1];
  for (int d = -SSIMRadius; d <= SSIMRadius; ++d)
  {
    kernel[d + SSIMRadius] = std::exp(-0.5 * d * d / (SSIMSigma * SSIMSigma));
  }
  std::vector<double> x(n), y(n), xx(n), yy(n), xy(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double va = a[i * stride + channel], vb = b[i * stride + channel];
    x[i] = std::isfinite(va) ? va : 0.0;
    y[i] = std::isfinite(vb) ? vb : 0.0;
    xx[i] = x[i] * x[i];
    yy[i] = y[i] * y[i];
    xy[i] = x[i] * y[i];
  }
  std::vector<double> mx, my, mxx, myy, mxy;
  Blur(x, mx, w, h, kernel);
  Blur(y, my, w, h, kernel);
  Blur(xx, mxx, w, h, kernel);
  Blur(yy, myy, w, h, kernel);
  Blur(xy, mxy, w, h, kernel);
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double sxx = std::max(mxx[i] - mx[i] * mx[i], 0.0); // rounding can make it < 0
    const double syy = std::max(myy[i] - my[i] * my[i], 0.0);
    const double sxy = mxy[i] - mx[i] * my[i];
    sum += ((2 * mx[i] * my[i] + C1) * (2 * sxy + C2)) /
      ((mx[i] * mx[i] + my[i] * my[i] + C1) * (sxx + syy + C2));
  }
  return sum / static_cast<double>(n);
}
} // namespace

ImageErrorMetrics CompareImages(
  const float* a, const float* b, int width, int height, int stride, int channels)
{
  ImageErrorMetrics m;
  if (width <= 0 || height <= 0 || channels <= 0)
  {
    m.PSNR = std::numeric_limits<double>::infinity();
    return m;
  }
  const std::size_t n = static_cast<std::size_t>(width) * height;
  m.Pixels = n;
  double squares = 0;
  std::size_t over1 = 0, over4 = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    double worst = 0;
    bool finite = true;
    for (int c = 0; c < channels; ++c)
    {
      const double va = a[i * stride + c], vb = b[i * stride + c];
      double d = std::abs(va - vb);
      if (!std::isfinite(d))
      {
        finite = false;
        d = 1.0;
      }
      squares += d * d;
      worst = std::max(worst, d);
    }
    m.NonFinite += finite ? 0 : 1;
    m.MaxAbs = std::max(m.MaxAbs, worst);
    over1 += worst > 1.0 / 255.0 ? 1 : 0;
    over4 += worst > 4.0 / 255.0 ? 1 : 0;
  }
  const double mse = squares / static_cast<double>(n * channels);
  m.RMSE = std::sqrt(mse);
  m.PSNR = mse > 0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
  m.FractionOver1 = static_cast<double>(over1) / static_cast<double>(n);
  m.FractionOver4 = static_cast<double>(over4) / static_cast<double>(n);
  double ssim = 0;
  for (int c = 0; c < channels; ++c)
  {
    ssim += ChannelSSIM(a, b, width, height, stride, c);
  }
  m.SSIM = ssim / channels;
  return m;
}

HitMapMetrics CompareHitMaps(const double* a, const double* b, std::size_t count)
{
  HitMapMetrics m;
  m.Pixels = count;
  std::size_t mismatch = 0;
  double squares = 0, sameSquares = 0;
  std::size_t other = 0;
  for (std::size_t i = 0; i < count; ++i)
  {
    const bool ha = std::isfinite(a[i]), hb = std::isfinite(b[i]);
    if (ha != hb)
    {
      ++mismatch;
    }
    else if (ha)
    {
      const double d = std::abs(a[i] - b[i]);
      squares += d * d;
      m.DepthMax = std::max(m.DepthMax, d);
      ++m.BothHit;
      if (d > 0.1)
      {
        ++other;
      }
      else
      {
        sameSquares += d * d;
      }
    }
  }
  m.MaskMismatch = count ? static_cast<double>(mismatch) / static_cast<double>(count) : 0.0;
  m.DepthRMS = m.BothHit ? std::sqrt(squares / static_cast<double>(m.BothHit)) : 0.0;
  m.FractionOtherSurface = m.BothHit ? static_cast<double>(other) / m.BothHit : 0.0;
  const std::size_t same = m.BothHit - other;
  m.SameSurfaceDepthRMS = same ? std::sqrt(sameSquares / static_cast<double>(same)) : 0.0;
  return m;
}

} // namespace vg
