/**
 * @file vgImageMetrics.h
 * @brief Error metrics between two rendered images (and between two iso-surface hit maps):
 * the numbers the benchmark plots speed against.
 *
 * Images are interleaved float channels in [0, 1] (the mappers' premultiplied RGBA, which is the
 * colour shown over a black background). Every metric runs over the first `channels` channels of
 * each pixel (3 by default: the displayed colour; 4 includes alpha).
 */
#ifndef vgImageMetrics_h
#define vgImageMetrics_h

#include <cstddef>

namespace vg
{

/// Image differences, all in the images' own units (1 = full scale).
struct ImageErrorMetrics
{
  double RMSE = 0;          ///< root mean square difference over all pixels and channels
  double PSNR = 0;          ///< 10 log10(1 / MSE) in dB; +infinity for identical images
  double MaxAbs = 0;        ///< largest absolute difference of any channel
  double FractionOver1 = 0; ///< fraction of pixels with some channel off by more than 1/255
  double FractionOver4 = 0; ///< fraction of pixels with some channel off by more than 4/255
  /// Mean structural similarity (Wang et al. 2004): 11 x 11 Gaussian window, σ = 1.5,
  /// C1 = (0.01)², C2 = (0.03)² for a dynamic range of 1, averaged over pixels and channels.
  /// Near the image border the window is cut to the image and renormalised, so every pixel
  /// counts and images smaller than the window work.
  double SSIM = 1;
  std::size_t Pixels = 0;
  std::size_t NonFinite = 0; ///< pixels with a NaN/Inf channel in either image (count as error 1)
};

/**
 * Compares two width x height images of `stride` floats per pixel (row-major, any row order, as
 * long as both agree). Channel values are used as given (not clamped). A pixel with a
 * non-finite value in either image counts as off by 1 in every compared channel and is counted
 * in NonFinite. width or height 0 gives the metrics of identical images with Pixels = 0.
 */
ImageErrorMetrics CompareImages(const float* a, const float* b, int width, int height,
  int stride = 4, int channels = 3);

/// Iso-surface hit maps: per pixel the ray distance of the first hit in voxels, NaN for none.
struct HitMapMetrics
{
  double MaskMismatch = 0; ///< fraction of pixels where exactly one of the two hit
  double DepthRMS = 0;     ///< RMS distance difference over pixels where both hit, voxels
  double DepthMax = 0;     ///< largest distance difference over pixels where both hit, voxels
  /// Fraction of the pixels where both hit whose distances differ by more than 0.1 voxel: a
  /// different surface (or layer of it) was hit first, e.g. a grazing ray that one missed.
  double FractionOtherSurface = 0;
  /// RMS distance difference over the pixels where both hit the same surface (within 0.1
  /// voxel): the accuracy of the hit positions themselves.
  double SameSurfaceDepthRMS = 0;
  std::size_t BothHit = 0;
  std::size_t Pixels = 0;
};

/// Compares two hit-distance maps of `count` pixels (NaN or ±Inf = no hit).
HitMapMetrics CompareHitMaps(const double* a, const double* b, std::size_t count);

} // namespace vg

#endif
