// Image error metrics on image pairs whose answers are known in closed form, and SSIM against
// a direct (non-separable) evaluation of its definition. Guards against metric bugs that would
// make every speed-against-error figure of the benchmark wrong.
#include "vgImageMetrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace
{
std::vector<float> Constant(int w, int h, float v)
{
  std::vector<float> image(static_cast<std::size_t>(w) * h * 4, v);
  return image;
}

// SSIM by its definition: for every pixel, the Gaussian-weighted statistics over the 11 x 11
// window cut to the image (weights renormalised), then the mean of the SSIM map.
double DirectSSIM(const std::vector<float>& a, const std::vector<float>& b, int w, int h, int c)
{
  const double c1 = 1e-4, c2 = 9e-4;
  double total = 0;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      double sw = 0, ma = 0, mb = 0, aa = 0, bb = 0, ab = 0;
      for (int dy = -5; dy <= 5; ++dy)
      {
        for (int dx = -5; dx <= 5; ++dx)
        {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= w || yy >= h)
          {
            continue;
          }
          const double wt = std::exp(-0.5 * (dx * dx + dy * dy) / 2.25);
          const double va = a[(static_cast<std::size_t>(yy) * w + xx) * 4 + c];
          const double vb = b[(static_cast<std::size_t>(yy) * w + xx) * 4 + c];
          sw += wt;
          ma += wt * va;
          mb += wt * vb;
          aa += wt * va * va;
          bb += wt * vb * vb;
          ab += wt * va * vb;
        }
      }
      ma /= sw;
      mb /= sw;
      const double va = aa / sw - ma * ma, vb = bb / sw - mb * mb, cov = ab / sw - ma * mb;
      total += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
    }
  }
  return total / (static_cast<double>(w) * h);
}
} // namespace

TEST(ImageMetrics, IdenticalImages)
{
  const auto a = Constant(20, 13, 0.3f);
  const vg::ImageErrorMetrics m = vg::CompareImages(a.data(), a.data(), 20, 13);
  EXPECT_EQ(m.RMSE, 0.0);
  EXPECT_EQ(m.MaxAbs, 0.0);
  EXPECT_TRUE(std::isinf(m.PSNR));
  EXPECT_EQ(m.FractionOver1, 0.0);
  EXPECT_NEAR(m.SSIM, 1.0, 1e-12);
  EXPECT_EQ(m.Pixels, 260u);
}

TEST(ImageMetrics, ConstantOffset)
{
  const float base = 0.25f, delta = 2.0f / 255.0f;
  const auto a = Constant(16, 16, base);
  const auto b = Constant(16, 16, base + delta);
  const vg::ImageErrorMetrics m = vg::CompareImages(a.data(), b.data(), 16, 16);
  const double d = static_cast<double>(base + delta) - base; // the offset as stored in floats
  EXPECT_NEAR(m.RMSE, d, 1e-12);
  EXPECT_NEAR(m.MaxAbs, d, 1e-12);
  EXPECT_NEAR(m.PSNR, -20.0 * std::log10(d), 1e-9);
  EXPECT_EQ(m.FractionOver1, 1.0); // 2/255 > 1/255 everywhere
  EXPECT_EQ(m.FractionOver4, 0.0);
  // Flat images: no variance, SSIM is the luminance term alone.
  const double mu = base, nu = base + d;
  EXPECT_NEAR(m.SSIM, (2 * mu * nu + 1e-4) / (mu * mu + nu * nu + 1e-4), 1e-9);
}

TEST(ImageMetrics, OnePixelAndChannelSelection)
{
  auto a = Constant(10, 10, 0.5f);
  auto b = a;
  b[(3 * 10 + 4) * 4 + 1] += 0.1f; // green of pixel (4, 3)
  b[(7 * 10 + 2) * 4 + 3] += 0.5f; // alpha of pixel (2, 7): ignored with 3 channels
  const vg::ImageErrorMetrics rgb = vg::CompareImages(a.data(), b.data(), 10, 10);
  const double d = static_cast<double>(0.5f + 0.1f) - 0.5;
  EXPECT_NEAR(rgb.MaxAbs, d, 1e-12);
  EXPECT_NEAR(rgb.RMSE, std::sqrt(d * d / 300.0), 1e-12);
  EXPECT_NEAR(rgb.FractionOver4, 0.01, 1e-15);
  const vg::ImageErrorMetrics rgba = vg::CompareImages(a.data(), b.data(), 10, 10, 4, 4);
  EXPECT_NEAR(rgba.MaxAbs, 0.5, 1e-12);
  EXPECT_NEAR(rgba.FractionOver4, 0.02, 1e-15);
}

TEST(ImageMetrics, NonFiniteCountsAsFullError)
{
  auto a = Constant(4, 4, 0.0f);
  auto b = a;
  b[0] = std::numeric_limits<float>::quiet_NaN();
  const vg::ImageErrorMetrics m = vg::CompareImages(a.data(), b.data(), 4, 4);
  EXPECT_EQ(m.NonFinite, 1u);
  EXPECT_EQ(m.MaxAbs, 1.0);
  EXPECT_TRUE(std::isfinite(m.SSIM));
}

TEST(ImageMetrics, SSIMMatchesItsDefinition)
{
  // Random images, smaller than the window in one direction: exercises the cut window.
  const int w = 23, h = 9;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::vector<float> a(static_cast<std::size_t>(w) * h * 4), b(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    a[i] = u(rng);
    b[i] = 0.7f * a[i] + 0.3f * u(rng);
  }
  const vg::ImageErrorMetrics m = vg::CompareImages(a.data(), b.data(), w, h);
  const double expected =
    (DirectSSIM(a, b, w, h, 0) + DirectSSIM(a, b, w, h, 1) + DirectSSIM(a, b, w, h, 2)) / 3.0;
  EXPECT_NEAR(m.SSIM, expected, 1e-12);
  EXPECT_LT(m.SSIM, 0.99);
  EXPECT_GT(m.SSIM, 0.3);
}

TEST(ImageMetrics, InvertedCheckerboardIsAnticorrelated)
{
  const int w = 32, h = 32;
  std::vector<float> a(static_cast<std::size_t>(w) * h * 4), b(a.size());
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      for (int c = 0; c < 4; ++c)
      {
        const float v = ((x + y) & 1) ? 1.0f : 0.0f;
        a[(static_cast<std::size_t>(y) * w + x) * 4 + c] = v;
        b[(static_cast<std::size_t>(y) * w + x) * 4 + c] = 1.0f - v;
      }
    }
  }
  const vg::ImageErrorMetrics m = vg::CompareImages(a.data(), b.data(), w, h);
  EXPECT_LT(m.SSIM, -0.9);
  EXPECT_EQ(m.MaxAbs, 1.0);
}

TEST(ImageMetrics, HitMaps)
{
  const double none = std::numeric_limits<double>::quiet_NaN();
  const double a[5] = { 1.0, 2.0, none, 4.0, none };
  const double b[5] = { 1.5, 2.0, 3.0, 3.0, none };
  const vg::HitMapMetrics m = vg::CompareHitMaps(a, b, 5);
  EXPECT_EQ(m.BothHit, 3u);
  EXPECT_NEAR(m.MaskMismatch, 0.2, 1e-15);
  EXPECT_NEAR(m.DepthMax, 1.0, 1e-15);
  EXPECT_NEAR(m.DepthRMS, std::sqrt((0.25 + 0.0 + 1.0) / 3.0), 1e-15);
  EXPECT_NEAR(m.FractionOtherSurface, 2.0 / 3.0, 1e-15); // pixels 0 and 3 are > 0.1 off
  EXPECT_EQ(m.SameSurfaceDepthRMS, 0.0);                  // pixel 1 agrees exactly
}
