#include "vgSplatter.h"

#include "vgRayBox.h"
#include "vgRayGeneration.h"
#include "vgWorkBounds.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace vg
{
namespace
{
glm::dvec3 Row3(const glm::dmat4& m, int r)
{
  return glm::dvec3(m[0][r], m[1][r], m[2][r]); // glm is column-major: m[column][row]
}

/// Monotone bits of a non-negative float, for integer sort keys.
std::uint32_t FloatKey(float v)
{
  v = v > 0.0f ? v : 0.0f;
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}
}

/// One tile's pixels while it is being composited.
struct Splatter::TileView
{
  int X0, Y0, X1, Y1; // pixel range [X0, X1) x [Y0, Y1)
  int Width;
  const std::uint32_t* Begin;
  const std::uint32_t* End;
  std::vector<double> Pixel;     // 4 per pixel: premultiplied RGBA, or the blend's sums
  std::vector<float> FirstDepth; // window depth of the first contribution, 1 = none
  std::vector<std::uint8_t> Touched;
  std::int64_t Fragments = 0;
  int Opaque = 0; // pixels at or above the termination opacity (composite)

  int Count() const
  {
    return (this->X1 - this->X0) * (this->Y1 - this->Y0);
  }

  /**
   * The one footprint raster every blend uses: the pixels of splat sp's bounding box inside the
   * tile, row by row. skip(p) leaves pixel p out before its footprint is evaluated (an opaque
   * pixel); every other pixel counts as a fragment and gets visit(p, f), f the kernel's
   * footprint there (0 beyond its radius). Returns whether any pixel was not skipped.
   */
  template <class Skip, class Visit>
  bool Raster(const Splat& sp, const SplatKernel& kernel, Skip skip, Visit visit)
  {
    bool any = false;
    for (int y = std::max(sp.Y0, this->Y0); y <= std::min(sp.Y1, this->Y1 - 1); ++y)
    {
      const float dy = static_cast<float>(y) - sp.Y;
      for (int x = std::max(sp.X0, this->X0); x <= std::min(sp.X1, this->X1 - 1); ++x)
      {
        const int p = (y - this->Y0) * this->Width + (x - this->X0);
        if (skip(p))
        {
          continue;
        }
        any = true;
        ++this->Fragments;
        const float dx = static_cast<float>(x) - sp.X;
        visit(p, kernel.Footprint(sp.QA * dx * dx + 2.0f * sp.QB * dx * dy + sp.QC * dy * dy));
      }
    }
    return any;
  }

  /// Raster's skip for compositing: a pixel already at the termination opacity.
  struct OpaqueAt
  {
    const TileView& T;
    double Termination;
    bool operator()(int p) const
    {
      return this->T.Pixel[4 * static_cast<std::size_t>(p) + 3] >= this->Termination;
    }
  };
};

void Splatter::Begin(const SplatFrameSettings& settings, const SplatKernel& kernel,
  const std::vector<SplatVoxel>& voxels)
{
  this->Settings = settings;
  this->Kernel = &kernel;
  this->Voxels = &voxels;
  const glm::dmat4 viewIndex = settings.View * settings.IndexToWorld;
  this->IndexToClip = settings.Projection * viewIndex;
  this->EyeDepthRow =
    -glm::dvec4(viewIndex[0][2], viewIndex[1][2], viewIndex[2][2], viewIndex[3][2]);
  this->IndexToWorldLinear = glm::dmat3(settings.IndexToWorld);

  // Axis-aligned sheets: the index axis nearest the direction of view at the volume's centre.
  const glm::dmat4 worldToIndex = glm::inverse(settings.IndexToWorld);
  const glm::dmat4 eyeToWorld = glm::inverse(settings.View);
  const glm::dvec3 eyeIndex = glm::dvec3(worldToIndex * eyeToWorld[3]);
  const glm::dvec3 centre(
    0.5 * (settings.Dims[0] - 1), 0.5 * (settings.Dims[1] - 1), 0.5 * (settings.Dims[2] - 1));
  const glm::dvec3 viewAxisIndex = glm::dmat3(worldToIndex) * -glm::dvec3(eyeToWorld[2]);
  const glm::dvec3 direction = settings.Perspective ? centre - eyeIndex : viewAxisIndex;
  this->MajorAxis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (std::abs(direction[a]) > std::abs(direction[this->MajorAxis]))
    {
      this->MajorAxis = a;
    }
  }
  this->MajorSign = direction[this->MajorAxis] < 0 ? -1.0 : 1.0;
  this->EyeMajor = eyeIndex[this->MajorAxis];
  // Image-aligned sheets: the requested spacing, raised so that no more than
  // vg::MaxSamplesPerRay sheets cross the volume's longest chord and no kernel is cut into more
  // than vg::MaxSlabsPerSplat slabs (also when it is not a positive number). A kernel of R voxels
  // reaches at most R·|M|_F in world units along any direction (the Frobenius norm of the
  // index → world matrix bounds its largest stretch), so 2R·|M|_F / MaxSlabsPerSplat suffices.
  double spacingWorld = std::numeric_limits<double>::infinity();
  double frobenius2 = 0;
  for (int a = 0; a < 3; ++a)
  {
    spacingWorld = std::min(spacingWorld, glm::length(this->IndexToWorldLinear[a]));
    frobenius2 += glm::dot(this->IndexToWorldLinear[a], this->IndexToWorldLinear[a]);
  }
  const double kernelReach = kernel.GetRadius() * std::sqrt(frobenius2);
  const double least =
    std::max(LeastStep(std::max(LongestChord(settings.IndexToWorld, settings.Dims), spacingWorld),
               MaxSamplesPerRay),
      LeastStep(2 * kernelReach, MaxSlabsPerSplat));
  const double requested = settings.SheetSpacingVoxels * spacingWorld;
  this->RequestedSheetSpacingWorld = requested;
  this->SheetSpacingWorld = requested >= least ? requested : least;
  this->Splats.resize(voxels.size());
  this->Order.clear();
  this->Fragments = 0;
}

void Splatter::Project(std::size_t first, std::size_t last)
{
  const SplatFrameSettings& s = this->Settings;
  const double sigma = this->Kernel->GetSigma();
  const double radiusOverSigma = this->Kernel->GetRadius() / sigma;
  const double qScale = 1.0 / (radiusOverSigma * radiusOverSigma); // σ² / R²
  const double lowPass = s.Mode == SplatMode::EWA ? s.LowPassVariance : 0.0;
  const double halfW = 0.5 * s.Width, halfH = 0.5 * s.Height;
  const glm::dvec3 row0 = Row3(this->IndexToClip, 0), row1 = Row3(this->IndexToClip, 1),
                   row3 = Row3(this->IndexToClip, 3);
  const glm::dmat3 view3(s.View);
  const glm::dvec3 viewAxisWorld = -glm::dvec3(view3[0][2], view3[1][2], view3[2][2]);
  for (std::size_t n = first; n < last; ++n)
  {
    const SplatVoxel& v = (*this->Voxels)[n];
    Splat& out = this->Splats[n];
    out.Visible = false;
    const glm::dvec4 p(v.I, v.J, v.K, 1.0);
    const glm::dvec4 c = this->IndexToClip * p;
    // Behind the eye (perspective w <= 0), before the near or beyond the far plane: dropped.
    if (!(c.w > 0))
    {
      continue;
    }
    const double zNDC = c.z / c.w;
    if (!(zNDC >= -1.0 && zNDC <= 1.0))
    {
      continue;
    }
    const double xNDC = c.x / c.w, yNDC = c.y / c.w;
    const double x = (xNDC + 1.0) * halfW - 0.5, y = (yNDC + 1.0) * halfH - 0.5;
    // Jacobian of the window position with respect to the index position (exact for
    // orthographic cameras, EWA's local affine approximation for perspective ones).
    const glm::dvec3 jx = (halfW / c.w) * (row0 - xNDC * row3);
    const glm::dvec3 jy = (halfH / c.w) * (row1 - yNDC * row3);
    const glm::dvec3 along = glm::cross(jx, jy); // index-space direction of the ray (null space)
    const double alongLength = glm::length(along);
    if (!(alongLength > 0) || !std::isfinite(alongLength))
    {
      continue;
    }
    const glm::dvec3 alongWorld = this->IndexToWorldLinear * (along / alongLength);
    const double stepWorld = glm::length(alongWorld); // ℓ: world length of one index unit
    // Screen covariance Σ = σ² (JW)(JW)ᵀ of the kernel's footprint (index space is isotropic),
    // plus EWA's low-pass V.
    const double ga = sigma * sigma * glm::dot(jx, jx);
    const double gb = sigma * sigma * glm::dot(jx, jy);
    const double gc = sigma * sigma * glm::dot(jy, jy);
    const double sa = ga + lowPass, sb = gb, sc = gc + lowPass;
    const double detG = ga * gc - gb * gb;
    const double detS = sa * sc - sb * sb;
    if (!(detS > 0) || !(detG > 0))
    {
      continue;
    }
    // q = r²/R² = (σ²/R²) xᵀ S⁻¹ x; the ellipse q <= 1 has half extents (R/σ)√S_xx, (R/σ)√S_yy.
    const double ex = radiusOverSigma * std::sqrt(sa), ey = radiusOverSigma * std::sqrt(sc);
    const double bx0 = std::max(std::ceil(x - ex), 0.0);
    const double bx1 = std::min(std::floor(x + ex), s.Width - 1.0);
    const double by0 = std::max(std::ceil(y - ey), 0.0);
    const double by1 = std::min(std::floor(y + ey), s.Height - 1.0);
    if (!(bx0 <= bx1) || !(by0 <= by1))
    {
      continue; // off screen
    }
    out.X = static_cast<float>(x);
    out.Y = static_cast<float>(y);
    out.QA = static_cast<float>(qScale * sc / detS);
    out.QB = static_cast<float>(-qScale * sb / detS);
    out.QC = static_cast<float>(qScale * sa / detS);
    out.Amplitude = static_cast<float>(stepWorld * std::sqrt(detG / detS));
    out.WindowDepth = static_cast<float>(0.5 * (zNDC + 1.0));
    out.EyeDepth = static_cast<float>(glm::dot(this->EyeDepthRow, p));
    const double cosine = std::abs(glm::dot(alongWorld / stepWorld, viewAxisWorld));
    out.DepthToIndex = static_cast<float>(1.0 / (stepWorld * std::max(cosine, 1e-6)));
    out.X0 = static_cast<std::int32_t>(bx0);
    out.X1 = static_cast<std::int32_t>(bx1);
    out.Y0 = static_cast<std::int32_t>(by0);
    out.Y1 = static_cast<std::int32_t>(by1);
    const double coordinate = p[this->MajorAxis];
    out.Sheet = static_cast<std::int32_t>(s.Perspective
        ? std::lround(2.0 * std::abs(coordinate - this->EyeMajor))
        : std::lround(this->MajorSign * coordinate));
    out.Visible = true;
  }
}

void Splatter::Sort()
{
  const SplatFrameSettings& s = this->Settings;
  std::vector<std::uint64_t> keys;
  keys.reserve(this->Splats.size());
  double maxExtent = 0;
  const double radius = this->Kernel->GetRadius();
  for (std::size_t n = 0; n < this->Splats.size(); ++n)
  {
    const Splat& splat = this->Splats[n];
    if (!splat.Visible)
    {
      continue;
    }
    // Axis-aligned sheets: by sheet (voxel order within one); otherwise by window depth, which
    // is monotone in eye depth for both projections. The index breaks ties: deterministic.
    const std::uint32_t major = s.Mode == SplatMode::AxisAlignedSheets
      ? static_cast<std::uint32_t>(splat.Sheet + 0x80000000LL)
      : FloatKey(splat.WindowDepth);
    keys.push_back((static_cast<std::uint64_t>(major) << 32) | static_cast<std::uint32_t>(n));
    maxExtent = std::max(maxExtent, radius / splat.DepthToIndex);
  }
  std::sort(keys.begin(), keys.end());
  this->MaxDepthExtent = maxExtent;
  this->Order.resize(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k)
  {
    this->Order[k] = static_cast<std::uint32_t>(keys[k] & 0xffffffffu);
  }

  // Bin into tiles (counting sort keeps each tile's list front to back).
  this->TilesX = (s.Width + TileSize - 1) / TileSize;
  this->TilesY = (s.Height + TileSize - 1) / TileSize;
  const int tiles = this->TilesX * this->TilesY;
  this->TileStart.assign(static_cast<std::size_t>(tiles) + 1, 0);
  auto forTiles = [&](const Splat& splat, auto&& f)
  {
    for (int ty = splat.Y0 / TileSize; ty <= splat.Y1 / TileSize; ++ty)
    {
      for (int tx = splat.X0 / TileSize; tx <= splat.X1 / TileSize; ++tx)
      {
        f(ty * this->TilesX + tx);
      }
    }
  };
  for (std::uint32_t n : this->Order)
  {
    forTiles(this->Splats[n], [&](int t) { ++this->TileStart[t + 1]; });
  }
  for (int t = 0; t < tiles; ++t)
  {
    this->TileStart[t + 1] += this->TileStart[t];
  }
  this->TileSplats.resize(this->TileStart[tiles]);
  std::vector<std::uint32_t> fill(this->TileStart.begin(), this->TileStart.end() - 1);
  for (std::uint32_t n : this->Order)
  {
    forTiles(this->Splats[n], [&](int t) { this->TileSplats[fill[t]++] = n; });
  }
  this->Drawn.reset(new std::atomic<std::uint8_t>[this->Splats.size()]);
  for (std::size_t n = 0; n < this->Splats.size(); ++n)
  {
    this->Drawn[n].store(0, std::memory_order_relaxed);
  }
}

std::int64_t Splatter::GetDrawnCount() const
{
  std::int64_t drawn = 0;
  for (std::uint32_t n : this->Order)
  {
    drawn += this->Drawn[n].load(std::memory_order_relaxed);
  }
  return drawn;
}

void Splatter::RenderTile(int tile, float* rgba, float* depth)
{
  const SplatFrameSettings& s = this->Settings;
  TileView t;
  t.X0 = (tile % this->TilesX) * TileSize;
  t.Y0 = (tile / this->TilesX) * TileSize;
  t.X1 = std::min(t.X0 + TileSize, s.Width);
  t.Y1 = std::min(t.Y0 + TileSize, s.Height);
  t.Width = t.X1 - t.X0;
  t.Begin = this->TileSplats.data() + this->TileStart[tile];
  t.End = this->TileSplats.data() + this->TileStart[tile + 1];
  const int count = t.Count();
  t.Pixel.assign(4 * static_cast<std::size_t>(count), 0.0);
  t.FirstDepth.assign(count, 1.0f);
  t.Touched.assign(count, 0);
  if (t.Begin != t.End)
  {
    if (s.Blend != SplatBlend::Composite)
    {
      this->AccumulateOther(t);
    }
    else if (s.Mode == SplatMode::EWA)
    {
      this->CompositeSplats(t);
    }
    else
    {
      this->CompositeSheets(t);
    }
  }
  this->Fragments += t.Fragments;

  // Average: the mean along the ray is the integral over the ray's chord through the box.
  RayGenerator rays =
    RayGenerator::FromInverseViewProjection(glm::inverse(s.Projection * s.View), s.Width, s.Height);
  const glm::dmat4 worldToIndex = glm::inverse(s.IndexToWorld);
  const Vec3 boxMax(s.Dims[0] - 1.0, s.Dims[1] - 1.0, s.Dims[2] - 1.0);
  for (int y = t.Y0; y < t.Y1; ++y)
  {
    for (int x = t.X0; x < t.X1; ++x)
    {
      const int p = (y - t.Y0) * t.Width + (x - t.X0);
      const std::size_t out = static_cast<std::size_t>(y) * s.Width + x;
      const double* v = &t.Pixel[4 * static_cast<std::size_t>(p)];
      float* o = rgba + 4 * out;
      if (s.Blend == SplatBlend::Composite || s.Blend == SplatBlend::Maximum)
      {
        for (int c = 0; c < 4; ++c)
        {
          o[c] = static_cast<float>(v[c]);
        }
      }
      else if (t.Touched[p])
      {
        double value = v[0];
        if (s.Blend == SplatBlend::Average)
        {
          Interval clip;
          const Ray world = rays.PixelRay(x, y, &clip);
          const Ray index{ Vec3(worldToIndex * glm::dvec4(world.Origin, 1.0)),
            glm::dmat3(worldToIndex) * world.Direction };
          const double chord =
            IntersectRayBox(index, Vec3(0.0), boxMax, clip.Near, clip.Far).Length();
          value = chord > 0 ? value * s.UnitDistance / chord : 0.0; // Σ aŝ/u·ℓ → mean aŝ
        }
        const float grey = static_cast<float>(std::min(std::max(value, 0.0), 1.0));
        o[0] = o[1] = o[2] = grey;
        o[3] = 1.0f;
      }
      if (depth)
      {
        depth[out] = t.FirstDepth[p];
      }
    }
  }
}

void Splatter::CompositeSplats(TileView& t) const
{
  const double termination = this->Settings.TerminationOpacity;
  const int count = t.Count();
  const SplatKernel& kernel = *this->Kernel;
  for (const std::uint32_t* it = t.Begin; it != t.End; ++it)
  {
    if (t.Opaque == count)
    {
      break; // every pixel of the tile is opaque: the rest are skipped
    }
    const Splat& sp = this->Splats[*it];
    const SplatVoxel& voxel = (*this->Voxels)[*it];
    const double peakTau = static_cast<double>(voxel.Extinction) * sp.Amplitude;
    // Opaque pixels are skipped: their footprint is not even evaluated.
    const bool drawn = t.Raster(sp, kernel, TileView::OpaqueAt{ t, termination },
      [&](int p, float f)
      {
        if (f <= 0.0f)
        {
          return;
        }
        // α = 1 - exp(-τ) in float (~1e-7 absolute); below τ = 1e-3 its series τ - τ²/2
        // (error < τ³/6 < 2e-10), which keeps the relative precision float's 1 - exp loses.
        const float tau = static_cast<float>(peakTau) * f;
        const double alpha = tau < 1e-3f ? tau - 0.5f * tau * tau : 1.0f - std::exp(-tau);
        if (!(alpha > 0))
        {
          return;
        }
        if (t.FirstDepth[p] == 1.0f)
        {
          t.FirstDepth[p] = sp.WindowDepth;
        }
        double* px = &t.Pixel[4 * static_cast<std::size_t>(p)];
        const double weight = (1.0 - px[3]) * alpha;
        px[0] += weight * voxel.R;
        px[1] += weight * voxel.G;
        px[2] += weight * voxel.B;
        px[3] += weight;
        t.Opaque += px[3] >= termination ? 1 : 0;
      });
    if (drawn)
    {
      this->Drawn[*it].store(1, std::memory_order_relaxed);
    }
  }
}

/// One sheet of a tile being accumulated: optical depth τ and τ-weighted colour per pixel
/// (order-free within the sheet), the pixels it touched and its nearest splat's window depth.
struct Splatter::SheetLayer
{
  explicit SheetLayer(int count)
    : Sum(4 * static_cast<std::size_t>(count), 0.0)
  {
    this->Touched.reserve(count);
  }
  std::vector<double> Sum; ///< per pixel: τ, τR, τG, τB
  std::vector<int> Touched;
  float Depth = 1.0f;
};

void Splatter::AddToSheet(TileView& t, SheetLayer& layer, std::uint32_t n, double fraction) const
{
  const Splat& sp = this->Splats[n];
  const SplatVoxel& voxel = (*this->Voxels)[n];
  const double peakTau = static_cast<double>(voxel.Extinction) * sp.Amplitude * fraction;
  const bool drawn =
    t.Raster(sp, *this->Kernel, TileView::OpaqueAt{ t, this->Settings.TerminationOpacity },
      [&](int p, float f)
      {
        if (f <= 0.0f)
        {
          return;
        }
        const double tau = peakTau * f;
        double* acc = &layer.Sum[4 * static_cast<std::size_t>(p)];
        if (acc[0] == 0.0)
        {
          layer.Touched.push_back(p);
        }
        acc[0] += tau;
        acc[1] += tau * voxel.R;
        acc[2] += tau * voxel.G;
        acc[3] += tau * voxel.B;
      });
  layer.Depth = std::min(layer.Depth, sp.WindowDepth);
  if (drawn)
  {
    this->Drawn[n].store(1, std::memory_order_relaxed);
  }
}

void Splatter::FlushSheet(TileView& t, SheetLayer& layer) const
{
  // The sheet composites front to back as one layer: α = 1 - exp(-Στ), colour Στc/Στ.
  const double termination = this->Settings.TerminationOpacity;
  for (int p : layer.Touched)
  {
    double* acc = &layer.Sum[4 * static_cast<std::size_t>(p)];
    double* px = &t.Pixel[4 * static_cast<std::size_t>(p)];
    const double alpha = -std::expm1(-acc[0]);
    if (alpha > 0)
    {
      const double weight = (1.0 - px[3]) * alpha / acc[0];
      px[0] += weight * acc[1];
      px[1] += weight * acc[2];
      px[2] += weight * acc[3];
      const bool wasOpaque = px[3] >= termination;
      px[3] += (1.0 - px[3]) * alpha;
      t.Opaque += (!wasOpaque && px[3] >= termination) ? 1 : 0;
      if (t.FirstDepth[p] == 1.0f)
      {
        t.FirstDepth[p] = layer.Depth;
      }
    }
    acc[0] = acc[1] = acc[2] = acc[3] = 0.0;
  }
  layer.Touched.clear();
  layer.Depth = 1.0f;
}

void Splatter::CompositeSheets(TileView& t) const
{
  SheetLayer layer(t.Count());
  if (this->Settings.Mode == SplatMode::AxisAlignedSheets)
  {
    this->CompositeAxisSheets(t, layer);
  }
  else
  {
    this->CompositeImageSheets(t, layer);
  }
}

void Splatter::CompositeAxisSheets(TileView& t, SheetLayer& layer) const
{
  // The list is sorted by sheet rank: each run of one rank is one sheet, whole splats.
  const int count = t.Count();
  for (const std::uint32_t* it = t.Begin; it != t.End && t.Opaque < count;)
  {
    const std::int32_t current = this->Splats[*it].Sheet;
    for (; it != t.End && this->Splats[*it].Sheet == current; ++it)
    {
      this->AddToSheet(t, layer, *it, 1.0);
    }
    this->FlushSheet(t, layer);
  }
}

void Splatter::CompositeImageSheets(TileView& t, SheetLayer& layer) const
{
  // Slabs [b, b + Δ) of eye depth on one global lattice (no seams between tiles); each splat's
  // kernel is cut into the slabs it overlaps (SlabFraction of its depth profile), so sheets
  // never depend on the volume's axes and nothing pops when they change.
  const int count = t.Count();
  const SplatKernel& kernel = *this->Kernel;
  const double delta = this->SheetSpacingWorld;
  const double reach = this->MaxDepthExtent;
  const double radius = kernel.GetRadius();
  const std::uint32_t* lo = t.Begin;
  const std::uint32_t* hi = t.Begin;
  // Slab k is [kΔ, (k + 1)Δ): counted by k, so that every step moves to the next slab even
  // where kΔ is so large that adding Δ to it would not change it.
  double slab = std::floor((this->Splats[*t.Begin].EyeDepth - reach) / delta);
  double b = slab * delta;
  // Where slab + 1 == slab (a volume 2^53 sheets away from the eye) no sheet can be told from
  // the next: nothing more is drawn rather than looping.
  while (lo != t.End && t.Opaque < count && slab + 1 > slab)
  {
    while (hi != t.End && this->Splats[*hi].EyeDepth - reach < b + delta)
    {
      ++hi;
    }
    while (lo != hi && this->Splats[*lo].EyeDepth + reach <= b)
    {
      ++lo;
    }
    if (lo == hi)
    {
      if (hi == t.End)
      {
        break;
      }
      slab = std::max(slab + 1, std::floor((this->Splats[*hi].EyeDepth - reach) / delta));
      b = slab * delta; // empty slabs skipped
      continue;
    }
    for (const std::uint32_t* it = lo; it != hi; ++it)
    {
      const Splat& sp = this->Splats[*it];
      const double z0 = (b - sp.EyeDepth) * sp.DepthToIndex;
      const double z1 = (b + delta - sp.EyeDepth) * sp.DepthToIndex;
      if (z1 <= -radius || z0 >= radius)
      {
        continue;
      }
      const double fraction = kernel.SlabFraction(z0, z1);
      if (fraction > 0)
      {
        this->AddToSheet(t, layer, *it, fraction);
      }
    }
    this->FlushSheet(t, layer);
    slab += 1;
    b = slab * delta;
  }
}

void Splatter::AccumulateOther(TileView& t) const
{
  const SplatFrameSettings& s = this->Settings;
  const SplatKernel& kernel = *this->Kernel;
  const bool maximum = s.Blend == SplatBlend::Maximum;
  // MIP: a voxel reaches a pixel where its footprint is at least half its peak.
  const float halfPeak = static_cast<float>(0.5 * kernel.Footprint(0.0f));
  std::vector<float> best(maximum ? t.Count() : 0, 0.0f);
  for (const std::uint32_t* it = t.Begin; it != t.End; ++it)
  {
    const Splat& sp = this->Splats[*it];
    const SplatVoxel& voxel = (*this->Voxels)[*it];
    const double weight = static_cast<double>(voxel.XRayWeight) * sp.Amplitude;
    bool drawn = false; // only where the voxel changed a pixel
    t.Raster(
      sp, kernel, [](int) { return false; },
      [&](int p, float f)
      {
        double* px = &t.Pixel[4 * static_cast<std::size_t>(p)];
        if (maximum)
        {
          // Ties keep the nearer voxel (the list is front to back): deterministic.
          if (f >= halfPeak && (!t.Touched[p] || voxel.Scalar > best[p]))
          {
            best[p] = voxel.Scalar;
            t.Touched[p] = 1;
            t.FirstDepth[p] = sp.WindowDepth;
            px[0] = voxel.R * voxel.UnitOpacity;
            px[1] = voxel.G * voxel.UnitOpacity;
            px[2] = voxel.B * voxel.UnitOpacity;
            px[3] = voxel.UnitOpacity;
            drawn = true;
          }
          return;
        }
        if (f <= 0.0f)
        {
          return;
        }
        drawn = true;
        px[0] += weight * f;
        if (!t.Touched[p])
        {
          t.Touched[p] = 1;
          t.FirstDepth[p] = sp.WindowDepth;
        }
      });
    if (drawn)
    {
      this->Drawn[*it].store(1, std::memory_order_relaxed);
    }
  }
}

} // namespace vg
