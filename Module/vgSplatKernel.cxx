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

double SplatKernel::LatticeRipple3D(int samplesPerAxis) const
{
  const int m = std::max(samplesPerAxis, 2);
  const int reach = static_cast<int>(std::ceil(this->Radius)) + 1;
  double worst = 0;
  for (int a = 0; a < m; ++a)
  {
    for (int b = 0; b < m; ++b)
    {
      for (int c = 0; c < m; ++c)
      {
        const double x = 0.5 * a / (m - 1), y = 0.5 * b / (m - 1), z = 0.5 * c / (m - 1);
        double sum = 0;
        for (int i = -reach; i <= reach; ++i)
        {
          for (int j = -reach; j <= reach; ++j)
          {
            for (int k = -reach; k <= reach; ++k)
            {
              sum += this->Value((x - i) * (x - i) + (y - j) * (y - j) + (z - k) * (z - k));
            }
          }
        }
        worst = std::max(worst, std::abs(sum - 1.0));
      }
    }
  }
  return worst;
}

double SplatKernel::LatticeRipple2D(int samplesPerAxis) const
{
  const int m = std::max(samplesPerAxis, 2);
  const int reach = static_cast<int>(std::ceil(this->Radius)) + 1;
  double worst = 0;
  for (int a = 0; a < m; ++a)
  {
    for (int b = 0; b < m; ++b)
    {
      const double x = 0.5 * a / (m - 1), y = 0.5 * b / (m - 1);
      double sum = 0;
      for (int i = -reach; i <= reach; ++i)
      {
        for (int j = -reach; j <= reach; ++j)
        {
          sum += this->ExactFootprint((x - i) * (x - i) + (y - j) * (y - j));
        }
      }
      worst = std::max(worst, std::abs(sum - 1.0));
    }
  }
  return worst;
}

} // namespace vg
