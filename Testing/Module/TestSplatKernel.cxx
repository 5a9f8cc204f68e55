// The splat kernel and its footprint table: mass, truncation loss, lattice ripple of the
// defaults, table accuracy and the slab fractions image-aligned sheets use.
#include "vgSplatKernel.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
constexpr double Pi = 3.14159265358979323846;

// ∫ f over the plane by the midpoint rule in polar form, through the table (what pixels see).
double TableFootprintMass(const vg::SplatKernel& k, int steps)
{
  const double R = k.GetRadius();
  double sum = 0;
  for (int s = 0; s < steps; ++s)
  {
    const double r = (s + 0.5) * R / steps;
    sum += k.Footprint(static_cast<float>(r * r / (R * R))) * 2 * Pi * r * (R / steps);
  }
  return sum;
}

// ∫ g over the ball by the midpoint rule in spherical shells: the kernel's own mass.
double KernelMass(const vg::SplatKernel& k, int steps)
{
  const double R = k.GetRadius();
  double sum = 0;
  for (int s = 0; s < steps; ++s)
  {
    const double r = (s + 0.5) * R / steps;
    sum += k.Value(r * r) * 4 * Pi * r * r * (R / steps);
  }
  return sum;
}
}

TEST(SplatKernel, DefaultsKeepRippleBelowOnePerMille)
{
  const vg::SplatKernel kernel;
  EXPECT_DOUBLE_EQ(kernel.GetSigma(), 0.7);
  EXPECT_DOUBLE_EQ(kernel.GetRadius(), 3.0);
  // Measured: 5.03e-4 in 3D (the bound is 1e-3); the 2D footprint lattice (an X-ray
  // along a grid axis) is smoother, being the 3D sum integrated along one axis.
  const double ripple3 = kernel.LatticeRipple3D(9);
  const double ripple2 = kernel.LatticeRipple2D(17);
  EXPECT_LT(ripple3, 1e-3);
  EXPECT_GT(ripple3, 1e-4); // a real ripple, not a degenerate sum
  EXPECT_LE(ripple2, ripple3 + 1e-9);
}

TEST(SplatKernel, RippleGrowsWhenTheKernelIsTooNarrowOrCut)
{
  // The failure the defaults avoid: σ = 0.5 or R = 2 reconstruct a constant with > 1 % ripple.
  vg::SplatKernel narrow;
  narrow.Build(0.5, 3.0, 1024);
  EXPECT_GT(narrow.LatticeRipple3D(9), 1e-2);
  vg::SplatKernel cut;
  cut.Build(0.7, 2.0, 1024);
  EXPECT_GT(cut.LatticeRipple3D(9), 1e-2);
}

TEST(SplatKernel, TruncationLossIsTheGaussianTail)
{
  const vg::SplatKernel kernel;
  // 1 - [erf(ρ/√2) - √(2/π) ρ e^{-ρ²/2}] at ρ = 3/0.7, computed independently: 3.694e-4.
  const double rho = 3.0 / 0.7;
  const double expected =
    1 - (std::erf(rho / std::sqrt(2.0)) - std::sqrt(2 / Pi) * rho * std::exp(-rho * rho / 2));
  EXPECT_NEAR(kernel.GetTruncationLoss(), expected, 1e-15);
  EXPECT_NEAR(kernel.GetTruncationLoss(), 3.694e-4, 1e-6);
  // Renormalised: the truncated kernel still has mass 1 (midpoint rule, 4000 shells: 1e-6).
  EXPECT_NEAR(KernelMass(kernel, 4000), 1.0, 1e-6);
}

TEST(SplatKernel, FootprintIntegratesToTheKernelMass)
{
  for (double sigma : { 0.5, 0.7, 1.2 })
  {
    for (double radius : { 1.5, 3.0 })
    {
      for (int resolution : { 256, 1024 })
      {
        vg::SplatKernel kernel;
        kernel.Build(sigma, radius, resolution);
        // Through the table, midpoint rule: the table's relative error bounds the mass error.
        const double mass = TableFootprintMass(kernel, 20000);
        EXPECT_NEAR(mass, 1.0, 2 * kernel.GetMaximumTableError() + 1e-6)
          << "sigma " << sigma << " R " << radius << " N " << resolution;
      }
    }
  }
}

TEST(SplatKernel, TableMatchesTheExactFootprint)
{
  const vg::SplatKernel kernel;
  // Linear interpolation in q = r²/R² with 1023 cells: error ~ (Δq)²/8 · |f''| ≈ 1e-5 of the peak.
  EXPECT_LT(kernel.GetMaximumTableError(), 2e-5);
  EXPECT_GT(kernel.GetMaximumTableError(), 0.0);
  for (double q : { 0.0, 0.1, 0.37, 0.9, 0.999 })
  {
    const double r2 = q * 9.0;
    EXPECT_NEAR(
      kernel.Footprint(static_cast<float>(q)), kernel.ExactFootprint(r2), 2e-5 * kernel.GetPeak());
  }
  EXPECT_EQ(kernel.Footprint(1.0f), 0.0f);
  EXPECT_EQ(kernel.Footprint(-0.5f), 0.0f);
  EXPECT_EQ(kernel.Footprint(std::nanf("")), 0.0f);
  // The untruncated peak 1/(2πσ²), up to the renormalisation and the chord cut.
  EXPECT_NEAR(kernel.GetPeak(), 1.0 / (2 * Pi * 0.49), 1e-3 / (2 * Pi * 0.49));
}

TEST(SplatKernel, SlabFractionsSumToOne)
{
  const vg::SplatKernel kernel;
  double sum = 0;
  for (int s = -4; s < 4; ++s)
  {
    sum += kernel.SlabFraction(s, s + 1.0);
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_NEAR(kernel.SlabFraction(-3, 0), 0.5, 1e-12);
  EXPECT_EQ(kernel.SlabFraction(1, 1), 0.0);
  EXPECT_EQ(kernel.SlabFraction(3.5, 9), 0.0);
}
