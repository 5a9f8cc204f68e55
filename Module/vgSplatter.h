/**
 * @file vgSplatter.h
 * @brief Object-order volume rendering by splatting: the list of voxels that matter, their
 * per-frame projection into elliptical footprints, depth sorting, binning into screen tiles and
 * per-tile compositing in three traversal modes. No VTK types; the adapter runs Project and
 * RenderTile over its threads.
 *
 * Model. Voxel n carries a truncated Gaussian g (vg::SplatKernel, index units) and the
 * extinction μ_n = -ln(1 - a_n) / u of its classified opacity a_n per unit distance u, so the
 * reconstructed extinction field is μ(x) = Σ μ_n g(W⁻¹x - n) (W: index → world), constant where
 * μ is, up to the kernel's lattice ripple. The optical depth of a pixel's ray through voxel n
 * is the line integral τ = μ_n ℓ_n f(r), f the footprint (the kernel integrated along a line),
 * r the index-space distance of the ray from the voxel, ℓ_n = |W ê| the world length of a unit
 * index step along the ray. Each splat contributes α = 1 - exp(-τ) with its classified colour;
 * splats are composited front to back (the classic splatting approximation: each kernel is
 * composited as a whole, so two kernels overlapping in depth are not interleaved).
 *
 * Projection. Orthographic and perspective alike use the Jacobian J of the window mapping at the
 * voxel's centre (exact for orthographic, the local affine approximation of EWA for
 * perspective): the footprint is the 2D Gaussian with covariance σ² (JW)(JW)ᵀ in pixels², cut at
 * the R ellipse, looked up by q = r²/R² in the kernel's table. In EWA mode the screen-space
 * low-pass of Zwicker et al. (2001) adds LowPassVariance·I (pixels²) to that covariance, scaling
 * the amplitude by √(det Σ / det(Σ + V)) so each splat keeps its mass; the sheet modes splat the
 * kernel's own footprint.
 *
 * Culling. Voxels whose centre lies behind the eye, before the near plane or beyond the far plane
 * are dropped; a voxel whose centre is inside the clipping range is drawn whole even where its
 * kernel (R voxels) straddles the near plane. Footprints are clipped to the screen.
 *
 * Blend modes: Composite (above); Additive (X-ray: Σ a_n ŝ_n / u · ℓ_n f(r), the line integral of
 * the reconstructed a·ŝ field, ŝ the scalar normalised to the data range — the ray caster's
 * ADDITIVE — shown as opaque grey clamped at the end); Maximum (the largest scalar among the
 * voxels whose footprint reaches the pixel with at least half its peak, shown with its colour
 * and unit opacity as VTK's MIP); Average (the additive integral divided by the length of the
 * pixel's ray inside the volume's box [0, dims-1]: the mean of a·ŝ along the ray, grey).
 */
#ifndef vgSplatter_h
#define vgSplatter_h

#include "vgSplatKernel.h"
#include "vgTransferTable.h"
#include "vgTypes.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace vg
{

enum class SplatMode
{
  AxisAlignedSheets,
  ImageAlignedSheets,
  EWA
};

enum class SplatBlend
{
  Composite,
  Additive,
  Maximum,
  Average
};

/// A voxel worth splatting, classified once per data or transfer-function change.
struct SplatVoxel
{
  std::int32_t I, J, K;
  float R, G, B;     ///< straight colour
  float UnitOpacity; ///< a, per unit distance
  float Extinction;  ///< μ = -ln(1 - a) / u, world units (capped at 1e30 for a = 1)
  float XRayWeight;  ///< a ŝ / u, for additive and average (capped at 1e30, as Extinction)
  float Scalar;      ///< the voxel's value (maximum intensity)
};

/**
 * Appends to `voxels` every voxel of a dims[0] x dims[1] x dims[2] x-fastest array whose
 * classified unit opacity is above `threshold` (non-finite voxels never are) and whose value lies
 * in [keepMin, keepMax]. scalarRange normalises ŝ; unitDistance is u.
 */
template <typename T>
void CollectSplatVoxels(const T* data, const std::int64_t dims[3], const TransferTable& table,
  double threshold, const double scalarRange[2], double unitDistance, double keepMin,
  double keepMax, std::vector<SplatVoxel>& voxels)
{
  const double span = scalarRange[1] - scalarRange[0];
  const double perUnit = 1.0 / unitDistance;
  std::int64_t n = 0;
  for (std::int64_t k = 0; k < dims[2]; ++k)
  {
    for (std::int64_t j = 0; j < dims[1]; ++j)
    {
      for (std::int64_t i = 0; i < dims[0]; ++i, ++n)
      {
        const double v = static_cast<double>(data[n]);
        if (!(v >= keepMin && v <= keepMax)) // also NaN
        {
          continue;
        }
        const StraightRGBA c = table.ClassifyScalar(v);
        // Compared as stored (a float): an opacity that rounds to the threshold or below, such
        // as one under float's smallest denormal, is not listed.
        if (!(static_cast<float>(c.A) > threshold))
        {
          continue;
        }
        const double normalised = span >= SmallestScalarSpan ? (v - scalarRange[0]) / span : 1.0;
        const double mu = std::min(ExtinctionFromUnitOpacity(c.A) * perUnit, 1e30);
        // a ŝ / u, capped as μ is where 1 / u overflows; 0 where a ŝ is (not 0·∞ = NaN).
        const double weight = c.A * normalised;
        const double xray = weight > 0 ? std::min(weight * perUnit, 1e30) : 0.0;
        voxels.push_back(SplatVoxel{ static_cast<std::int32_t>(i), static_cast<std::int32_t>(j),
          static_cast<std::int32_t>(k), static_cast<float>(c.R), static_cast<float>(c.G),
          static_cast<float>(c.B), static_cast<float>(c.A), static_cast<float>(mu),
          static_cast<float>(xray), static_cast<float>(v) });
      }
    }
  }
}

/// What stays fixed over a frame.
struct SplatFrameSettings
{
  glm::dmat4 IndexToWorld{ 1.0 };
  glm::dmat4 View{ 1.0 };       ///< world → eye, as vtkCamera's view transform
  glm::dmat4 Projection{ 1.0 }; ///< eye → clip, OpenGL convention
  bool Perspective = false;
  int Width = 1;
  int Height = 1;
  std::int64_t Dims[3] = { 1, 1, 1 };
  SplatMode Mode = SplatMode::EWA;
  SplatBlend Blend = SplatBlend::Composite;
  /// A pixel whose opacity reached this takes no more splats (composite; >= 1 disables).
  double TerminationOpacity = 0.99;
  /// EWA's screen-space low-pass, variance per axis in pixels² (Zwicker et al.: 1).
  double LowPassVariance = 1.0;
  /// u, the transfer function's unit distance (average intensity is a mean of a·ŝ, per sample).
  double UnitDistance = 1.0;
  /// Image-aligned sheets: distance between sheets in voxels along the ray.
  double SheetSpacingVoxels = 1.0;
};

/**
 * One frame of splatting. Use: Begin, Project over [0, voxels) in any number of chunks (threads),
 * Sort, then RenderTile for every tile in [0, GetNumberOfTiles()) (threads), then the counts.
 */
class Splatter
{
public:
  static constexpr int TileSize = 32;

  void Begin(const SplatFrameSettings& settings, const SplatKernel& kernel,
    const std::vector<SplatVoxel>& voxels);
  /// Projects voxels [first, last): writes only their own records (thread-safe). One loop on
  /// purpose: it runs once per voxel, and the frame's projection stays in registers.
  void Project(std::size_t first, std::size_t last);
  /// Front-to-back order of the visible splats, and the per-tile lists. Serial.
  void Sort();
  int GetNumberOfTiles() const
  {
    return this->TilesX * this->TilesY;
  }
  /// Composites one tile into rgba (4 floats per pixel, the whole image) and depth (1 float
  /// per pixel, optional). Tiles touch disjoint pixels (thread-safe).
  void RenderTile(int tile, float* rgba, float* depth);

  /// Splats that reached the screen after culling.
  std::int64_t GetVisibleCount() const
  {
    return static_cast<std::int64_t>(this->Order.size());
  }
  /// Splats that composited into at least one pixel.
  std::int64_t GetDrawnCount() const;
  /// Visible splats that found only opaque pixels and were skipped (composite).
  std::int64_t GetSkippedCount() const
  {
    return this->GetVisibleCount() - this->GetDrawnCount();
  }
  /// Image-aligned sheets: the distance between sheets this frame uses, world units (the
  /// requested SheetSpacingVoxels, raised to the bounds of vg::MaxSamplesPerRay sheets across
  /// the volume's longest chord and vg::MaxSlabsPerSplat slabs across a kernel). Set by Begin.
  double GetSheetSpacingWorld() const
  {
    return this->SheetSpacingWorld;
  }
  /// The spacing SheetSpacingVoxels asked for, in world units (the smallest index step's length
  /// times it), before the bound.
  double GetRequestedSheetSpacingWorld() const
  {
    return this->RequestedSheetSpacingWorld;
  }
  /// Footprint evaluations (splat × pixel) of the last frame.
  std::int64_t GetFragmentCount() const
  {
    return this->Fragments.load();
  }

private:
  struct Splat
  {
    float X, Y;                  ///< centre in pixels (pixel i's centre at x = i)
    float QA, QB, QC;            ///< q = QA dx² + 2 QB dx dy + QC dy² (q = r²/R²)
    float Amplitude;             ///< ℓ √(det Σ / det(Σ + V)): τ = μ · Amplitude · f(q)
    float WindowDepth;           ///< [0, 1], OpenGL convention
    float EyeDepth;              ///< distance along the view axis, world units
    float DepthToIndex;          ///< index units along the ray per unit of eye depth
    std::int32_t X0, Y0, X1, Y1; ///< pixel bounding box, inclusive, clipped to the screen
    std::int32_t Sheet;          ///< axis-aligned sheet rank, front to back
    bool Visible;
  };

  struct TileView;
  struct SheetLayer;
  void CompositeSplats(TileView& t) const;
  void CompositeSheets(TileView& t) const;
  void CompositeAxisSheets(TileView& t, SheetLayer& layer) const;
  void CompositeImageSheets(TileView& t, SheetLayer& layer) const;
  void AddToSheet(TileView& t, SheetLayer& layer, std::uint32_t n, double fraction) const;
  void FlushSheet(TileView& t, SheetLayer& layer) const;
  void AccumulateOther(TileView& t) const;

  SplatFrameSettings Settings;
  const SplatKernel* Kernel = nullptr;
  const std::vector<SplatVoxel>* Voxels = nullptr;
  glm::dmat4 IndexToClip{ 1.0 };
  glm::dvec4 EyeDepthRow{ 0.0 };
  glm::dmat3 IndexToWorldLinear{ 1.0 };
  int MajorAxis = 2;
  double MajorSign = 1;
  double EyeMajor = 0;          // the eye's index coordinate along the major axis (perspective)
  double MaxDepthExtent = 0;    // largest R / DepthToIndex over visible splats (eye-depth units)
  double SheetSpacingWorld = 1; // image-aligned sheets' spacing, bounded (Begin)
  double RequestedSheetSpacingWorld = 1; // what was asked for, before the bound (Begin)
  std::vector<Splat> Splats;
  std::vector<std::uint32_t> Order; // visible splats, front to back
  int TilesX = 0, TilesY = 0;
  std::vector<std::uint32_t> TileStart; // CSR offsets into TileSplats
  std::vector<std::uint32_t> TileSplats;
  // Per splat: composited into some pixel (any tile may set it; relaxed atomics).
  std::unique_ptr<std::atomic<std::uint8_t>[]> Drawn;
  std::atomic<std::int64_t> Fragments{ 0 };
};

} // namespace vg

#endif
