#include "vgSplatKernel.h"

#include <algorithm>
#include <cmath>

namespace vg
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

/// Mass of the unit 3D Gaussian inside radius rho (standard deviations).
double MassInside(double rho)
{
  return std::erf(rho / std::sqrt(2.0)) - std::sqrt(2.0 / Pi) * rho * std::exp(-0.5 * rho * rho);
}
}

void SplatKernel::Build(double sigmaVoxels, double radiusVoxels, int resolution)
{
  this->Sigma = sigmaVoxels > 0 ? sigmaVoxels : DefaultSigma;
  this->Radius = std::max(radiusVoxels > 0 ? radiusVoxels : DefaultRadius, 0.25 * this->Sigma);
  const int n = std::max(resolution, 2);
  const double inside = MassInside(this->Radius / this->Sigma);
  this->TruncationLoss = 1.0 - inside;
  this->Normalisation = 1.0 / (std::pow(2.0 * Pi, 1.5) * std::pow(this->Sigma, 3) * inside);
  this->Peak = this->ExactFootprint(0.0);

  const double r2Max = this->Radius * this->Radius;
  this->Table.assign(static_cast<std::size_t>(n) + 1, 0.0f); // Table[n] = 0: past the cut
  for (int e = 0; e < n; ++e)
  {
    this->Table[e] = static_cast<float>(this->ExactFootprint(r2Max * e / (n - 1)));
  }
  this->Scale = static_cast<float>(n - 1);
  double worst = 0;
  for (int e = 0; e + 1 < n; ++e)
  {
    const double q = (e + 0.5) / (n - 1);
    worst = std::max(
      worst, std::abs(this->Footprint(static_cast<float>(q)) - this->ExactFootprint(q * r2Max)));
  }
  this->MaximumTableError = worst / this->Peak;
}

double SplatKernel::Value(double r2) const
{
  if (!(r2 <= this->Radius * this->Radius))
  {
    return 0.0;
  }
  return this->Normalisation * std::exp(-0.5 * r2 / (this->Sigma * this->Sigma));
}

double SplatKernel::ExactFootprint(double r2) const
{
  const double h2 = this->Radius * this->Radius - r2;
  if (!(h2 > 0) || r2 < 0)
  {
    return 0.0;
  }
  const double s = this->Sigma;
  return this->Normalisation * std::sqrt(2.0 * Pi) * s * std::exp(-0.5 * r2 / (s * s)) *
    std::erf(std::sqrt(h2) / (std::sqrt(2.0) * s));
}

double SplatKernel::SlabFraction(double z0, double z1) const
{
  const double r = this->Radius;
  z0 = std::min(std::max(z0, -r), r);
  z1 = std::min(std::max(z1, -r), r);
  if (!(z1 > z0))
  {
    return 0.0;
  }
  const double k = 1.0 / (std::sqrt(2.0) * this->Sigma);
  return (std::erf(z1 * k) - std::erf(z0 * k)) / (2.0 * std::erf(r * k));
}

namespace
{
/// Steps the odometer `index` (each digit in [lo, hi], the last fastest); false after the last.
template <int D>
bool Advance(int (&index)[D], int lo, int hi)
{
  for (int d = D - 1; d >= 0; --d)
  {
    if (++index[d] <= hi)
    {
      return true;
    }
    index[d] = lo;
  }
  return false;
}

/// The worst |S - 1| of S = sum of weight(r²) over the lattice points within `reach` of a point,
/// over an m^D grid of points in [0, 0.5]^D (D = 2 or 3; the lattice's symmetry covers the rest).
/// The last axis runs fastest, as nested loops over i, j, k would.
template <int D, typename Weight>
double WorstLatticeSum(int samplesPerAxis, int reach, Weight weight)
{
  const int m = std::max(samplesPerAxis, 2);
  double worst = 0;
  int a[D] = {};
  do
  {
    double p[D];
    int i[D];
    for (int d = 0; d < D; ++d)
    {
      p[d] = 0.5 * a[d] / (m - 1);
      i[d] = -reach;
    }
    double sum = 0;
    do
    {
      double r2 = 0;
      for (int d = 0; d < D; ++d)
      {
        r2 += (p[d] - i[d]) * (p[d] - i[d]);
      }
      sum += weight(r2);
    } while (Advance<D>(i, -reach, reach));
    worst = std::max(worst, std::abs(sum - 1.0));
  } while (Advance<D>(a, 0, m - 1));
  return worst;
}
} // namespace

double SplatKernel::LatticeRipple3D(int samplesPerAxis) const
{
  return WorstLatticeSum<3>(samplesPerAxis, static_cast<int>(std::ceil(this->Radius)) + 1,
    [this](double r2) { return this->Value(r2); });
}

double SplatKernel::LatticeRipple2D(int samplesPerAxis) const
{
  return WorstLatticeSum<2>(samplesPerAxis, static_cast<int>(std::ceil(this->Radius)) + 1,
    [this](double r2) { return this->ExactFootprint(r2); });
}

} // namespace vg
