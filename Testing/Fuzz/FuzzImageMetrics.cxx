// libFuzzer target: vg::CompareImages and vg::CompareHitMaps on random images (1 … 32 pixels a
// side, any channel count and stride, NaN, ±Inf, denormal and huge values). Guards against
// non-finite metrics where the inputs are finite, metrics outside their ranges, identical
// images that do not compare as identical, and counts that do not add up.
#include "vgFuzzInput.h"
#include "vgImageMetrics.h"

#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size)
{
  vgfuzz::Input in(bytes, size);
  const int width = static_cast<int>(in.Int(0, 32));
  const int height = static_cast<int>(in.Int(0, 32));
  const int stride = static_cast<int>(in.Int(1, 6));
  const int channels = static_cast<int>(in.Int(1, stride));
  const std::size_t n = static_cast<std::size_t>(width) * height * stride;
  std::vector<float> a(n), b(n);
  const bool unit = in.Bool(); // images in [0, 1] (what the mappers write) or anything
  for (std::size_t k = 0; k < n; ++k)
  {
    a[k] = static_cast<float>(unit ? in.Unit() : in.Maybe(-2, 2, 6));
    b[k] = in.Int(0, 3) == 0 ? a[k] : static_cast<float>(unit ? in.Unit() : in.Maybe(-2, 2, 6));
  }
  bool finite = true;
  for (std::size_t k = 0; k < n; ++k)
  {
    finite = finite && std::isfinite(a[k]) && std::isfinite(b[k]);
  }
  const vg::ImageErrorMetrics m =
    vg::CompareImages(a.data(), b.data(), width, height, stride, channels);
  VGFUZZ_CHECK(m.Pixels == static_cast<std::size_t>(width) * height);
  VGFUZZ_CHECK(m.NonFinite <= m.Pixels);
  VGFUZZ_CHECK(m.FractionOver1 >= 0 && m.FractionOver1 <= 1);
  VGFUZZ_CHECK(m.FractionOver4 >= 0 && m.FractionOver4 <= m.FractionOver1);
  VGFUZZ_CHECK(m.RMSE >= 0 && m.MaxAbs >= 0 && !std::isnan(m.PSNR));
  VGFUZZ_CHECK(m.RMSE <= m.MaxAbs * (1 + 1e-9) + 1e-300 || !std::isfinite(m.MaxAbs));
  if (finite)
  {
    VGFUZZ_CHECK(m.NonFinite == 0);
    VGFUZZ_CHECK(std::isfinite(m.RMSE) && std::isfinite(m.MaxAbs));
  }
  if (unit)
  {
    VGFUZZ_CHECK(std::isfinite(m.SSIM) && m.SSIM >= -1 - 1e-9 && m.SSIM <= 1 + 1e-9);
  }
  const vg::ImageErrorMetrics same =
    vg::CompareImages(a.data(), a.data(), width, height, stride, channels);
  if (finite)
  {
    VGFUZZ_CHECK(same.RMSE == 0 && same.MaxAbs == 0 && same.FractionOver1 == 0);
    VGFUZZ_CHECK(same.PSNR == INFINITY);
    VGFUZZ_CHECK(!unit || std::fabs(same.SSIM - 1) <= 1e-9);
  }

  // Hit maps: ray distances in voxels (NaN or ±Inf for no hit).
  const std::size_t count = static_cast<std::size_t>(in.Int(0, 256));
  std::vector<double> ha(count), hb(count);
  for (std::size_t k = 0; k < count; ++k)
  {
    ha[k] = in.Maybe(0, 1000, 4);
    hb[k] = in.Int(0, 3) == 0 ? ha[k] : in.Maybe(0, 1000, 4);
  }
  const vg::HitMapMetrics h = vg::CompareHitMaps(ha.data(), hb.data(), count);
  VGFUZZ_CHECK(h.Pixels == count && h.BothHit <= count);
  VGFUZZ_CHECK(h.MaskMismatch >= 0 && h.MaskMismatch <= 1);
  VGFUZZ_CHECK(h.FractionOtherSurface >= 0 && h.FractionOtherSurface <= 1);
  VGFUZZ_CHECK(!std::isnan(h.DepthRMS) && !std::isnan(h.DepthMax));
  VGFUZZ_CHECK(!std::isnan(h.SameSurfaceDepthRMS) && h.SameSurfaceDepthRMS <= 0.1 + 1e-12);
  return 0;
}
