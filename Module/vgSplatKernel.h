/**
 * @file vgSplatKernel.h
 * @brief The splatter's reconstruction kernel: a truncated 3D Gaussian in voxel (index) units,
 * and its footprint — the kernel integrated along a line — tabulated by squared distance, so a
 * splat costs a multiply-add and a table load per pixel, no square root.
 *
 * Kernel: g(x) = C exp(-|x|² / 2σ²) for |x| <= R, 0 beyond (σ, R in voxels), C chosen so that
 * ∫g = 1: C = 1 / ((2π)^{3/2} σ³ m(R/σ)), m(ρ) = erf(ρ/√2) - √(2/π) ρ exp(-ρ²/2) the mass of the
 * untruncated unit Gaussian inside the radius. The cut loses 1 - m(R/σ) of the Gaussian's mass
 * (TruncationLoss); the renormalisation by m puts it back, so every voxel still carries exactly
 * its share, and what the cut changes is the shape (the lattice ripple below).
 *
 * Footprint: the line integral of g along a line at distance r from the centre,
 *   f(r) = C √(2π) σ exp(-r² / 2σ²) erf(√(R² - r²) / (√2 σ))   for r <= R,
 * exact for the truncated kernel (the erf is the cut of the chord). It integrates over the
 * plane to the kernel's mass 1. The table holds f at q = r²/R² = e / (N - 1), e = 0 … N-1
 * (N = the footprint resolution), and interpolates linearly in q; its largest error against
 * f, measured at every cell midpoint when it is built, is GetMaximumTableError().
 *
 * Lattice ripple: a constant field reconstructed from kernels on the unit grid,
 * S(x) = Σ_n g(x - n), is not constant: its mean over a cell is 1 but it ripples. For a Gaussian
 * the ripple of the untruncated kernel is ≈ 6 exp(-2π²σ²) (Poisson summation, first harmonics
 * along the three axes); the cut adds to it. The defaults σ = 0.7, R = 3 voxels (4.3 σ) keep
 * |S - 1| <= 5.1e-4 (below 0.1 %, measured by LatticeRipple3D) with a truncation loss of
 * 3.7e-4; σ = 0.6 would ripple by 5e-3, R = 2.5 by 4e-3. A larger σ blurs more; a larger R
 * costs (R·pixels per voxel)² pixels per splat.
 */
#ifndef vgSplatKernel_h
#define vgSplatKernel_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vg
{

class SplatKernel
{
public:
  /// Default kernel: σ = 0.7 voxel, R = 3 voxels, 1024 table entries (see the file comment).
  static constexpr double DefaultSigma = 0.7;
  static constexpr double DefaultRadius = 3.0;
  static constexpr int DefaultResolution = 1024;

  SplatKernel()
  {
    this->Build(DefaultSigma, DefaultRadius, DefaultResolution);
  }

  /// Rebuilds the table for σ and R in voxels (both > 0; R is clamped to at least σ/4) and
  /// N >= 2 entries. Cost O(N); called once per kernel change, never per frame.
  void Build(double sigmaVoxels, double radiusVoxels, int resolution);

  double GetSigma() const
  {
    return this->Sigma;
  }
  double GetRadius() const
  {
    return this->Radius;
  }
  int GetResolution() const
  {
    return static_cast<int>(this->Table.size()) - 1;
  }

  /// The kernel g at squared distance r² (voxels²), exact (no table).
  double Value(double r2) const;

  /// The footprint f at squared distance r² from the exact formula (no table).
  double ExactFootprint(double r2) const;

  /// The footprint from the table at q = r² / R² (0 for q >= 1 or q < 0): the per-pixel lookup.
  float Footprint(float q) const
  {
    if (!(q >= 0.0f) || q >= 1.0f)
    {
      return 0.0f;
    }
    const float c = q * this->Scale;
    // c >= 0: truncation is floor; through int64 (one cvttsd2si, not an unsigned sequence).
    const std::size_t e = static_cast<std::size_t>(static_cast<std::int64_t>(c));
    const float w = c - static_cast<float>(e);
    // Table[N] (one past the last sample) is 0, so e + 1 is always valid.
    return this->Table[e] + w * (this->Table[e + 1] - this->Table[e]);
  }

  /// f(0): the footprint's peak, the line integral through the centre.
  double GetPeak() const
  {
    return this->Peak;
  }

  /// 1 - m(R/σ): the Gaussian's mass outside the cut (put back by the renormalisation).
  double GetTruncationLoss() const
  {
    return this->TruncationLoss;
  }

  /// Largest |table - f| at the cells' midpoints, relative to the peak.
  double GetMaximumTableError() const
  {
    return this->MaximumTableError;
  }

  /// ∫ g(z) dz over z in [z0, z1] along a line through the centre, divided by the whole chord
  /// ∫ g dz: the fraction of a splat that a slab between depths z0 and z1 (voxels from the
  /// centre) holds, for the Gaussian's depth profile cut at ±R (image-aligned sheets).
  double SlabFraction(double z0, double z1) const;

  /**
   * max |Σ_n g(x - n) - 1| over a grid of samplesPerAxis³ points x in the cell's symmetric
   * eighth [0, 1/2]³ (the lattice sum is even and periodic, so this covers the whole cell):
   * the ripple of a reconstructed constant field, exact kernel (no table).
   */
  double LatticeRipple3D(int samplesPerAxis) const;

  /// The same for the footprints on the unit square lattice, max |Σ_n f(|y - n|) - 1|: what an
  /// X-ray along a grid axis sees of a constant field.
  double LatticeRipple2D(int samplesPerAxis) const;

private:
  double Sigma = 0;
  double Radius = 0;
  double Normalisation = 0; // C
  double Peak = 0;
  double TruncationLoss = 0;
  double MaximumTableError = 0;
  float Scale = 0; // N - 1
  std::vector<float> Table;
};

} // namespace vg

#endif
