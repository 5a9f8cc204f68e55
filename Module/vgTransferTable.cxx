#include "vgTransferTable.h"

#include <algorithm>
#include <cmath>

namespace vg
{
namespace
{

double ChannelError(const StraightRGBA& a, const StraightRGBA& b)
{
  return std::max(std::max(std::abs(a.R - b.R), std::abs(a.G - b.G)),
    std::max(std::abs(a.B - b.B), std::abs(a.A - b.A)));
}

void SetEntry(TransferTable& table, std::size_t e, const StraightRGBA& v)
{
  table.SetEntry(e, v.R, v.G, v.B, v.A);
}

// The scalar of entry e of a table with `cells` cells over [lo, hi]: the ends exactly, and the
// same expression TransferTable::ScalarOfEntry uses in between. Entry 2e of a table with twice
// the cells is bit for bit entry e of this one (the factor 2 scales numerator and denominator
// exactly), so refining reuses every evaluation.
double GridScalar(double lo, double hi, std::size_t e, std::size_t cells)
{
  if (e == 0)
  {
    return lo;
  }
  if (e >= cells)
  {
    return hi;
  }
  return lo + (hi - lo) * static_cast<double>(e) / static_cast<double>(cells);
}

// A point where the function is known exactly and the table is looked up.
struct Probe
{
  double Scalar;
  StraightRGBA Value;
};

double MaximumProbeError(const TransferTable& table, const std::vector<Probe>& probes)
{
  double worst = 0;
  for (const Probe& probe : probes)
  {
    worst = std::max(worst, ChannelError(table.ClassifyScalar(probe.Scalar), probe.Value));
  }
  return worst;
}

/// The entries for data below and above the table's range, where the data reaches there:
/// the function's values at the data's ends (probes 0 and 1).
void SetOutOfRangeEntries(
  TransferTable& table, const std::vector<Probe>& probes, bool below, bool above)
{
  if (below)
  {
    const StraightRGBA v = probes[0].Value;
    table.SetBelowRangeEntry(v.R, v.G, v.B, v.A);
  }
  if (above)
  {
    const StraightRGBA v = probes[1].Value;
    table.SetAboveRangeEntry(v.R, v.G, v.B, v.A);
  }
}

} // namespace

namespace
{
/// Integer data with few values: one entry per value, exact at every value the data can hold.
TableReport ExactTable(
  TransferTable& table, const TransferFunction& f, double dataMin, double dataMax)
{
  TableReport report;
  const std::size_t n = static_cast<std::size_t>(dataMax - dataMin + 1);
  table.Resize(n, dataMin, dataMax);
  std::vector<Probe> probes(n);
  for (std::size_t e = 0; e < n; ++e)
  {
    const double s = dataMin + static_cast<double>(e);
    probes[e] = Probe{ s, f(s) };
    SetEntry(table, e, probes[e].Value);
  }
  report.Entries = n;
  report.ExactPerValue = true;
  report.MaximumError = MaximumProbeError(table, probes);
  report.WithinTolerance = true;
  report.Sizes = 1;
  return report;
}

/// The data lies in one constant part of the function, or the non-constant part [lo, hi] meets
/// the data range in one point: one entry at that point, out-of-range entries for the rest.
TableReport ConstantTable(TransferTable& table, const TransferFunction& f, double dataMin,
  double dataMax, double lo, double hi, const std::vector<Probe>& probes, double tolerance)
{
  TableReport report;
  const double at = lo <= hi ? lo : dataMin;
  const double min = lo <= hi ? lo : dataMin;
  const double max = lo <= hi ? lo : dataMax;
  table.Resize(1, min, max);
  SetEntry(table, 0, f(at));
  SetOutOfRangeEntries(table, probes, (dataMin < min), (dataMax > max));
  report.Entries = 1;
  report.MaximumError = MaximumProbeError(table, probes);
  report.WithinTolerance = report.MaximumError <= tolerance;
  report.Sizes = 1;
  return report;
}

/// Entries over the non-constant part [lo, hi], doubled from InitialCells until the probes and
/// every cell midpoint are within the tolerance or MaximumCells is reached.
TableReport RefinedTable(TransferTable& table, const TransferFunction& f, double dataMin,
  double dataMax, double lo, double hi, const std::vector<Probe>& probes,
  const TableOptions& options)
{
  TableReport report;
  const std::size_t maximumCells = std::max<std::size_t>(options.MaximumCells, 1);
  std::size_t cells = std::min(std::max<std::size_t>(options.InitialCells, 1), maximumCells);
  std::vector<StraightRGBA> samples(cells + 1);
  for (std::size_t e = 0; e <= cells; ++e)
  {
    samples[e] = f(GridScalar(lo, hi, e, cells));
  }
  // The end entries hold the function's limits from inside the range, the exact ends get
  // entries of their own: a VTK function may jump right at its outermost node
  // (vtkPiecewiseFunction with Clamping off is 0 *at* its first node, its value just above).
  const StraightRGBA atMin = samples.front();
  const StraightRGBA atMax = samples.back();
  samples.front() = f(std::nextafter(lo, hi));
  samples.back() = f(std::nextafter(hi, lo));
  std::vector<StraightRGBA> midpoints;
  std::vector<StraightRGBA> refined;
  for (;;)
  {
    ++report.Sizes;
    table.Resize(cells + 1, lo, hi);
    for (std::size_t e = 0; e <= cells; ++e)
    {
      SetEntry(table, e, samples[e]);
    }
    table.SetAtMinimumEntry(atMin.R, atMin.G, atMin.B, atMin.A);
    table.SetAtMaximumEntry(atMax.R, atMax.G, atMax.B, atMax.A);
    SetOutOfRangeEntries(table, probes, (dataMin < lo), (dataMax > hi));

    double worst = MaximumProbeError(table, probes);
    // Cell midpoints: the entries of the next size.
    midpoints.resize(cells);
    for (std::size_t e = 0; e < cells; ++e)
    {
      const double s = GridScalar(lo, hi, 2 * e + 1, 2 * cells);
      midpoints[e] = f(s);
      worst = std::max(worst, ChannelError(table.ClassifyScalar(s), midpoints[e]));
    }
    report.Entries = cells + 1;
    report.MaximumError = worst;
    report.WithinTolerance = worst <= options.Tolerance;
    if (report.WithinTolerance || 2 * cells > maximumCells)
    {
      break;
    }
    refined.resize(2 * cells + 1);
    for (std::size_t e = 0; e < cells; ++e)
    {
      refined[2 * e] = samples[e];
      refined[2 * e + 1] = midpoints[e];
    }
    refined[2 * cells] = samples[cells];
    samples.swap(refined);
    cells *= 2;
  }
  return report;
}
} // namespace

TableReport BuildTransferTable(TransferTable& table, const TransferFunction& f,
  const double dataRange[2], bool integerData, const double constantOutside[2],
  const std::vector<double>& checkPoints, const TableOptions& options)
{
  double dataMin = dataRange[0];
  double dataMax = dataRange[1];
  if (!(dataMin <= dataMax)) // no finite value at all (or NaN): every scalar is empty anyway
  {
    dataMin = dataMax = 0;
  }
  const double values = dataMax - dataMin + 1;
  if (integerData && std::floor(dataMin) == dataMin && std::floor(dataMax) == dataMax &&
    values <= options.MaximumExactEntries)
  {
    return ExactTable(table, f, dataMin, dataMax);
  }

  // The probes every size is measured at: both ends of the data range (they exercise the
  // out-of-range entries) and the check points inside it.
  std::vector<Probe> probes;
  probes.push_back(Probe{ dataMin, f(dataMin) });
  probes.push_back(Probe{ dataMax, f(dataMax) });
  for (double s : checkPoints)
  {
    if (s >= dataMin && s <= dataMax)
    {
      probes.push_back(Probe{ s, f(s) });
    }
  }
  // Only the part of the data range where the function is not constant needs entries.
  const double lo = std::max(dataMin, constantOutside[0]);
  const double hi = std::min(dataMax, constantOutside[1]);
  if (!(lo < hi))
  {
    return ConstantTable(table, f, dataMin, dataMax, lo, hi, probes, options.Tolerance);
  }
  return RefinedTable(table, f, dataMin, dataMax, lo, hi, probes, options);
}

} // namespace vg
