#include "vgCoreTestNumbers.h"
#include "vgTransferTable.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <random>
#include <vector>

namespace
{

using vg::BuildTransferTable;
using vg::RGBA;
using vg::StraightRGBA;
using vg::TableOptions;
using vg::TableReport;
using vg::TransferTable;

using vgcoretest::Inf;
using vgcoretest::NaN;

double ChannelError(const StraightRGBA& a, const StraightRGBA& b)
{
  return std::max(std::max(std::abs(a.R - b.R), std::abs(a.G - b.G)),
    std::max(std::abs(a.B - b.B), std::abs(a.A - b.A)));
}

// A piecewise-linear ramp through (x[i], y[i]), constant outside (Clamping on) or 0 outside
// (Clamping off), as vtkPiecewiseFunction evaluates it.
struct Ramp
{
  std::vector<double> X;
  std::vector<double> Y;
  bool Clamping = true;
  double operator()(double s) const
  {
    if (s < this->X.front())
    {
      return this->Clamping ? this->Y.front() : 0.0;
    }
    if (s > this->X.back())
    {
      return this->Clamping ? this->Y.back() : 0.0;
    }
    for (std::size_t i = 0; i + 1 < this->X.size(); ++i)
    {
      if (s <= this->X[i + 1])
      {
        const double t = (s - this->X[i]) / (this->X[i + 1] - this->X[i]);
        return this->Y[i] + t * (this->Y[i + 1] - this->Y[i]);
      }
    }
    return this->Y.back();
  }
};

vg::TransferFunction Gray(const Ramp& ramp, const Ramp& opacity)
{
  return [ramp, opacity](double s)
  {
    const double g = ramp(s);
    return StraightRGBA{ g, 0.5 * g, 1.0 - g, opacity(s) };
  };
}

/// A table over [lo, hi] with one entry per (r, g, b, opacity) given, straight colour.
TransferTable MakeTable(double lo, double hi, std::initializer_list<StraightRGBA> entries)
{
  TransferTable table;
  table.Resize(entries.size(), lo, hi);
  std::size_t e = 0;
  for (const StraightRGBA& c : entries)
  {
    table.SetEntry(e++, c.R, c.G, c.B, c.A);
  }
  return table;
}

TEST(TransferTable, EntriesSitExactlyOnTheEndsAndOnIntegers)
{
  // Guards against entry scalars computed with an accumulating increment or an inverse that
  // misses the last entry: a function with Clamping off jumps right after its last node, so the
  // last entry must be evaluated exactly there.
  TransferTable table;
  table.Resize(7, 0.1, 0.7);
  EXPECT_EQ(table.ScalarOfEntry(0), 0.1);
  EXPECT_EQ(table.ScalarOfEntry(6), 0.7);
  table.Resize(65536, -32768, 32767);
  for (std::size_t e = 0; e < 65536; e += 97)
  {
    EXPECT_EQ(table.ScalarOfEntry(e), -32768.0 + static_cast<double>(e));
  }
  EXPECT_EQ(table.ScalarOfEntry(65535), 32767.0);
}

TEST(TransferTable, CoordinateClampsOrUsesOutOfRangeEntries)
{
  // Guards against out-of-range scalars interpolating between an out-of-range entry and an
  // in-range one, and against NaN reaching an index computation.
  TransferTable table = MakeTable(
    0.0, 2.0, { { 0.0, 0.0, 0.0, 0.25 }, { 0.5, 0.5, 0.5, 0.5 }, { 1.0, 1.0, 1.0, 0.75 } });
  double c = -1;
  EXPECT_FALSE(table.Coordinate(NaN, c));
  EXPECT_FALSE(table.Coordinate(Inf, c));
  EXPECT_FALSE(table.Coordinate(-Inf, c));
  // Without out-of-range entries, scalars clamp to the end entries (the original behaviour).
  ASSERT_TRUE(table.Coordinate(-5.0, c));
  EXPECT_EQ(table.Classify(c).A, 0.25);
  ASSERT_TRUE(table.Coordinate(7.0, c));
  EXPECT_EQ(table.Classify(c).A, 0.75);
  ASSERT_TRUE(table.Coordinate(0.5, c));
  EXPECT_DOUBLE_EQ(table.Classify(c).A, 0.375);

  table.SetBelowRangeEntry(0.1, 0.2, 0.3, 0.0);
  table.SetAboveRangeEntry(0.9, 0.8, 0.7, 1.0);
  const StraightRGBA below = table.ClassifyScalar(-1e-12);
  EXPECT_FLOAT_EQ(static_cast<float>(below.R), 0.1f);
  EXPECT_EQ(below.A, 0.0);
  EXPECT_EQ(table.ClassifyScalar(0.0).A, 0.25); // the end itself is in range
  EXPECT_EQ(table.ClassifyScalar(2.0).A, 0.75);
  const StraightRGBA above = table.ClassifyScalar(2.0 + 1e-12);
  EXPECT_FLOAT_EQ(static_cast<float>(above.B), 0.7f);
  EXPECT_EQ(above.A, 1.0);
  EXPECT_EQ(table.ClassifyScalar(NaN).A, 0.0);
  EXPECT_EQ(table.ClassifyScalar(NaN).R, 0.0);

  // A one-entry table: every in-range scalar maps to it, the rest to the out-of-range entries.
  table.Resize(1, 3.0, 3.0);
  table.SetEntry(0, 1, 1, 1, 0.5);
  EXPECT_EQ(table.ClassifyScalar(3.0).A, 0.5);
  EXPECT_EQ(table.ClassifyScalar(2.0).A, 0.5); // no out-of-range entry: clamps
  table.SetAboveRangeEntry(0, 0, 0, 0);
  EXPECT_EQ(table.ClassifyScalar(4.0).A, 0.0);
}

TEST(TransferTable, ExactEndsHaveEntriesOfTheirOwn)
{
  // Guards the vtkPiecewiseFunction-with-Clamping-off case: 0 below and *at* the first node,
  // the node's value just above it. Entry 0 holds the limit from inside, the exact end its own.
  TransferTable table =
    MakeTable(10.0, 20.0, { { 1, 1, 1, 0.5 }, { 1, 1, 1, 0.6 }, { 1, 1, 1, 0.7 } });
  EXPECT_EQ(table.ClassifyScalar(10.0).A, 0.5); // no end entry: entry 0
  table.SetAtMinimumEntry(1, 1, 1, 0.0);
  table.SetAtMaximumEntry(0, 0, 0, 0.9);
  table.SetBelowRangeEntry(0, 0, 0, 0.0);
  EXPECT_EQ(table.ClassifyScalar(10.0).A, 0.0);
  EXPECT_EQ(table.ClassifyScalar(10.0).R, 1.0);
  EXPECT_DOUBLE_EQ(table.ClassifyScalar(std::nextafter(10.0, 20.0)).A, 0.5);
  EXPECT_DOUBLE_EQ(table.ClassifyScalar(15.0).A, 0.6);
  EXPECT_EQ(table.ClassifyScalar(20.0).A, 0.9);
  EXPECT_DOUBLE_EQ(table.ClassifyScalar(std::nextafter(20.0, 0.0)).A, 0.7);
  EXPECT_EQ(table.ClassifyScalar(25.0).A, 0.9); // no above-range entry: the value at the end
  EXPECT_EQ(table.ClassifyScalar(5.0).A, 0.0);
  // The coordinate is monotone in the scalar (space leaping relies on it).
  double previous = -1;
  for (double s : { 5.0, 10.0, std::nextafter(10.0, 20.0), 12.0, 19.0, 20.0, 30.0 })
  {
    double c;
    ASSERT_TRUE(table.Coordinate(s, c));
    EXPECT_GE(c, previous) << s;
    previous = c;
  }
}

TEST(TransferTable, StepColorsArePremultipliedAndStepCorrected)
{
  // Guards the mapper's contract: StepColor premultiplies by the step-corrected opacity, and
  // PartialStepColor corrects the interpolated unit opacity for the partial length.
  TransferTable table = MakeTable(0.0, 1.0, { { 1.0, 0.5, 0.0, 0.5 }, { 1.0, 0.5, 0.0, 0.5 } });
  double c;
  ASSERT_TRUE(table.Coordinate(0.25, c));
  RGBA unit = table.StepColor(c);
  EXPECT_EQ(unit.A, 0.5f);
  EXPECT_EQ(unit.R, 0.5f);
  EXPECT_EQ(unit.G, 0.25f);
  table.SetStep(2.0, true);
  RGBA two = table.StepColor(c);
  EXPECT_FLOAT_EQ(two.A, 0.75f); // 1 - (1 - 0.5)^2
  EXPECT_FLOAT_EQ(two.R, 0.75f);
  const RGBA half = table.PartialStepColor(c, 1.0, true);
  EXPECT_FLOAT_EQ(half.A, 0.5f);
  const RGBA taylor = table.PartialStepColor(c, 0.5, false);
  EXPECT_FLOAT_EQ(taylor.A, static_cast<float>(0.5 * std::log(2.0)));
  // Classify is neither premultiplied nor step-corrected.
  const StraightRGBA plain = table.Classify(c);
  EXPECT_EQ(plain.R, 1.0);
  EXPECT_EQ(plain.G, 0.5);
  EXPECT_EQ(plain.A, 0.5);
}

TEST(TransferTable, StepColorIsTheScalarFormulaBitForBit)
{
  // Guards StepColor's four-lane form: per channel it must be the float interpolation of the two
  // entries, times the interpolated step opacity (opacity itself times nothing), bit for bit.
  TransferTable table;
  const std::size_t n = 97;
  table.Resize(n, -3.0, 5.0);
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> r(n), g(n), b(n), a(n);
  for (std::size_t e = 0; e < n; ++e)
  {
    r[e] = unit(generator);
    g[e] = unit(generator);
    b[e] = unit(generator);
    a[e] = e % 7 == 0 ? 0.0 : unit(generator);
    table.SetEntry(e, r[e], g[e], b[e], a[e]);
  }
  table.SetStep(0.37, true);
  for (int i = 0; i < 5000; ++i)
  {
    const double scalar = -3.0 + 8.0 * unit(generator);
    double c;
    ASSERT_TRUE(table.Coordinate(scalar, c));
    // The entries around c and the weight, as Split computes them (entry 0 is coordinate 2).
    const std::int64_t e = static_cast<std::int64_t>(c);
    const float w = static_cast<float>(c - static_cast<double>(e));
    const std::size_t e0 = static_cast<std::size_t>(e - 2);
    const std::size_t e1 = e0 + 1 < n ? e0 + 1 : e0;
    const float s0 = static_cast<float>(vg::OpacityExact(a[e0], 0.37));
    const float s1 = static_cast<float>(vg::OpacityExact(a[e1], 0.37));
    auto lerp = [w](double x0, double x1)
    {
      const float f0 = static_cast<float>(x0), f1 = static_cast<float>(x1);
      return f0 + w * (f1 - f0);
    };
    const float alpha = s0 + w * (s1 - s0);
    const RGBA got = table.StepColor(c);
    ASSERT_EQ(got.A, alpha) << scalar;
    ASSERT_EQ(got.R, alpha * lerp(r[e0], r[e1])) << scalar;
    ASSERT_EQ(got.G, alpha * lerp(g[e0], g[e1])) << scalar;
    ASSERT_EQ(got.B, alpha * lerp(b[e0], b[e1])) << scalar;
  }
}

TEST(TransferTable, UnitToByteRoundsToNearestAndClamps)
{
  EXPECT_EQ(vg::UnitToByte(0.0), 0);
  EXPECT_EQ(vg::UnitToByte(1.0), 255);
  EXPECT_EQ(vg::UnitToByte(0.5), 128); // 127.5 rounds up
  EXPECT_EQ(vg::UnitToByte(0.5 / 255.0 - 1e-9), 0);
  EXPECT_EQ(vg::UnitToByte(1.5 / 255.0 + 1e-9), 2);
  EXPECT_EQ(vg::UnitToByte(-3.0), 0);
  EXPECT_EQ(vg::UnitToByte(7.0), 255);
  EXPECT_EQ(vg::UnitToByte(NaN), 0);
  for (int k = 0; k < 256; ++k)
  {
    const double v = k / 255.0;
    EXPECT_EQ(vg::UnitToByte(v), k);
  }
}

TEST(TransferTable, PreClassificationInterpolatesPremultipliedColours)
{
  // Guards against interpolating straight colours (a transparent neighbour's colour bleeding
  // into the sample) and against a wrong corner order.
  TransferTable table = MakeTable(0.0, 1.0,
    {
      { 0.0, 1.0, 0.0, 0.0 }, // green, transparent
      { 1.0, 0.0, 0.0, 1.0 }  // red, opaque
    });
  const double corners[8] = { 1, 0, 0, 0, 0, 0, 0, 0 };
  const double w[3] = { 0.5, 0.0, 0.0 };
  const RGBA s = table.PreClassifiedStepColor(corners, w);
  EXPECT_FLOAT_EQ(s.R, 0.5f);
  EXPECT_EQ(s.G, 0.0f); // no green: its opacity is 0
  EXPECT_FLOAT_EQ(s.A, 0.5f);
  // Post-classification of the interpolated scalar 0.5 would be (0.5, 0.5, 0) * 0.5.
  double c;
  ASSERT_TRUE(table.Coordinate(0.5, c));
  EXPECT_FLOAT_EQ(table.StepColor(c).G, 0.25f);

  // Each corner k = dx + 2 dy + 4 dz is selected by weights (dx, dy, dz).
  for (int k = 0; k < 8; ++k)
  {
    double one[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };
    one[k] = 1;
    const double at[3] = { double(k & 1), double((k >> 1) & 1), double((k >> 2) & 1) };
    EXPECT_EQ(table.PreClassifiedStepColor(one, at).A, 1.0f) << "corner " << k;
    const double centre[3] = { 0.5, 0.5, 0.5 };
    EXPECT_FLOAT_EQ(table.PreClassifiedStepColor(one, centre).A, 0.125f);
  }
  // A non-finite corner is transparent, not NaN.
  const double withNaN[8] = { NaN, 1, 1, 1, 1, 1, 1, 1 };
  const double centre[3] = { 0.5, 0.5, 0.5 };
  const RGBA n = table.PreClassifiedStepColor(withNaN, centre);
  EXPECT_FLOAT_EQ(n.A, 0.875f);
  EXPECT_FLOAT_EQ(n.R, 0.875f);
  const RGBA p = table.PreClassifiedPartialStepColor(withNaN, centre, 1.0, true);
  EXPECT_FLOAT_EQ(p.A, 0.875f);
}

TEST(TransferTable, IntegerTablesAreExactPerValue)
{
  // Guards the 8/16-bit guarantee: one entry per value, the table equal to the function at
  // every integer the data can hold.
  Ramp ramp{ { 10, 11, 200 }, { 0.0, 0.9, 0.3 }, false };
  Ramp opacity{ { -5, 37, 38, 255 }, { 0.0, 0.01, 1.0, 0.2 }, true };
  const auto f = Gray(ramp, opacity);
  TransferTable table;
  const double range[2] = { 0, 255 };
  const double constant[2] = { -5, 255 };
  const TableReport report =
    BuildTransferTable(table, f, range, true, constant, {}, TableOptions{});
  EXPECT_TRUE(report.ExactPerValue);
  EXPECT_EQ(report.Entries, 256u);
  EXPECT_EQ(table.GetSize(), 256u);
  EXPECT_LE(report.MaximumError, 1e-7); // float rounding of the colours only
  for (int v = 0; v <= 255; ++v)
  {
    EXPECT_LE(ChannelError(table.ClassifyScalar(v), f(v)), 1e-7) << v;
    EXPECT_EQ(table.ClassifyScalar(v).A, f(v).A) << v; // opacity is stored in double
  }
  const double shortRange[2] = { -32768, 32767 };
  const TableReport full =
    BuildTransferTable(table, f, shortRange, true, constant, {}, TableOptions{});
  EXPECT_TRUE(full.ExactPerValue);
  EXPECT_EQ(full.Entries, 65536u);
  const double wide[2] = { 0, 65536 }; // 65537 values: adaptive
  EXPECT_FALSE(
    BuildTransferTable(table, f, wide, true, constant, {}, TableOptions{}).ExactPerValue);
}

// Dense random check of a built table against f over [lo, hi] and slightly beyond.
double DenseError(const TransferTable& table, const vg::TransferFunction& f, double lo, double hi)
{
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> u(lo, hi);
  double worst = 0;
  for (int i = 0; i < 200000; ++i)
  {
    const double s = u(generator);
    worst = std::max(worst, ChannelError(table.ClassifyScalar(s), f(s)));
  }
  return worst;
}

TEST(TransferTable, AdaptiveTablesHonourTheirMeasuredErrorAtSharpKinks)
{
  // Guards the float-data guarantee: ramps over 1% of a range of 1000 (slope changes of 0.1 per
  // unit) are refined until the measured error is below the tolerance, and the measured error
  // really bounds the error anywhere (piecewise linear: the measure is exact there).
  Ramp ramp{ { 0.1, 400.0, 410.0, 999.3 }, { 0.2, 0.2, 1.0, 0.0 }, true };
  Ramp opacity{ { 1.7, 500.0, 510.0, 700.25 }, { 0.0, 0.0, 1.0, 0.0 }, false };
  const auto f = Gray(ramp, opacity);
  const double range[2] = { -3.3, 1001.9 };
  const double constant[2] = { 0.1, 999.3 };
  const std::vector<double> nodes = { 0.1, 400.0, 410.0, 999.3, 1.7, 500.0, 510.0, 700.25 };
  TransferTable table;
  TableOptions options;
  const TableReport report = BuildTransferTable(table, f, range, false, constant, nodes, options);
  EXPECT_FALSE(report.ExactPerValue);
  EXPECT_TRUE(report.WithinTolerance);
  EXPECT_LE(report.MaximumError, options.Tolerance);
  EXPECT_GT(report.Entries, 4097u);
  EXPECT_EQ((report.Entries - 1) % 4096, 0u);
  EXPECT_EQ(table.GetSize(), report.Entries);
  const double bound = report.MaximumError * (1 + 1e-6) + 1e-7;
  EXPECT_LE(DenseError(table, f, range[0], range[1]), bound);
  // Near the kinks, where the error lives.
  EXPECT_LE(DenseError(table, f, 399.9, 400.1), bound);
  EXPECT_LE(DenseError(table, f, 509.9, 510.1), bound);
  // The table covers only the non-constant part [0.1, 999.3]; beyond it the out-of-range
  // entries are exact.
  EXPECT_EQ(table.GetScalarMin(), 0.1);
  EXPECT_EQ(table.GetScalarMax(), 999.3);
  EXPECT_LE(ChannelError(table.ClassifyScalar(-3.3), f(-3.3)), 1e-7);
  EXPECT_LE(ChannelError(table.ClassifyScalar(1001.0), f(1001.0)), 1e-7);

  // A ramp over 1e-6 of the range cannot meet the tolerance with 2^20 cells: the table stops
  // there and its reported error still bounds the error everywhere.
  Ramp steep{ { 0.0, 400.0, 400.001, 1000.0 }, { 0.0, 0.0, 1.0, 1.0 }, true };
  const auto g = Gray(steep, steep);
  const double steepRange[2] = { 0.0, 1000.0 };
  const double steepConstant[2] = { 0.0, 1000.0 };
  const TableReport capped = BuildTransferTable(
    table, g, steepRange, false, steepConstant, { 0.0, 400.0, 400.001, 1000.0 }, options);
  EXPECT_FALSE(capped.WithinTolerance);
  EXPECT_EQ(capped.Entries, options.MaximumCells + 1);
  EXPECT_GT(capped.MaximumError, options.Tolerance);
  const double cappedBound = capped.MaximumError * (1 + 1e-6) + 1e-7;
  EXPECT_LE(DenseError(table, g, 399.99, 400.01), cappedBound);
}

TEST(TransferTable, ClampingOffJumpsAtTheEndNodesAreExact)
{
  // Guards against a table across the jump of a function with Clamping off: the values just
  // outside the nodes are 0, those at the nodes are not; no resolution would interpolate that.
  // The opacity is also 0 *at* its first node, as vtkPiecewiseFunction makes it.
  Ramp ramp{ { 10.0, 20.0 }, { 0.6, 0.9 }, false };
  const auto opacity = [ramp](double s)
  {
    return s == 10.0 ? 0.0 : ramp(s);
  };
  Ramp color{ { 10.0, 20.0 }, { 1.0, 0.5 }, false };
  const vg::TransferFunction f = [color, opacity](double s)
  {
    const double g = color(s);
    return StraightRGBA{ g, 0.5 * g, 1.0 - g, opacity(s) };
  };
  const double range[2] = { -100.0, 100.0 };
  const double constant[2] = { 10.0, 20.0 };
  TransferTable table;
  const TableReport report =
    BuildTransferTable(table, f, range, false, constant, { 10.0, 20.0 }, TableOptions{});
  EXPECT_EQ(report.Entries, 4097u); // linear: the first size is exact up to rounding
  EXPECT_LE(report.MaximumError, 1e-7);
  EXPECT_EQ(table.ClassifyScalar(std::nextafter(10.0, 0.0)).A, 0.0);
  EXPECT_EQ(table.ClassifyScalar(10.0).A, 0.0);
  EXPECT_EQ(table.ClassifyScalar(10.0).R, 1.0);
  EXPECT_NEAR(table.ClassifyScalar(std::nextafter(10.0, 20.0)).A, 0.6, 1e-12);
  EXPECT_EQ(table.ClassifyScalar(20.0).A, f(20.0).A);
  EXPECT_EQ(table.ClassifyScalar(std::nextafter(20.0, 30.0)).A, 0.0);
  EXPECT_LE(DenseError(table, f, -100, 100), 1e-7);
}

TEST(TransferTable, SmoothFunctionsAreMeasuredWhereTheErrorPeaks)
{
  // Guards the midpoint measure on curved segments: the dense error stays within a few percent
  // of the measured one.
  const vg::TransferFunction f = [](double s)
  {
    const double v = 0.5 + 0.5 * std::sin(s);
    return StraightRGBA{ v, v * v, 1 - v, 0.25 * v };
  };
  const double range[2] = { 0.0, 200.0 };
  const double constant[2] = { -Inf, Inf };
  TransferTable table;
  TableOptions options;
  options.Tolerance = 1e-6;
  const TableReport report = BuildTransferTable(table, f, range, false, constant, {}, options);
  EXPECT_TRUE(report.WithinTolerance);
  EXPECT_LE(report.MaximumError, 1e-6);
  EXPECT_LE(DenseError(table, f, 0, 200), 1.05 * report.MaximumError);
}

TEST(TransferTable, DiscontinuitiesStopAtTheCapAndReportTheirError)
{
  // Guards against an endless refinement (or a silent claim of accuracy) for a step no table
  // can resolve.
  const vg::TransferFunction f = [](double s)
  {
    const double v = s < 0.3183 ? 0.0 : 1.0;
    return StraightRGBA{ v, v, v, v };
  };
  const double range[2] = { 0.0, 1.0 };
  const double constant[2] = { 0.0, 1.0 };
  TransferTable table;
  TableOptions options;
  options.MaximumCells = 1 << 14;
  const TableReport report =
    BuildTransferTable(table, f, range, false, constant, { 0.3183 }, options);
  EXPECT_FALSE(report.WithinTolerance);
  EXPECT_EQ(report.Entries, (1u << 14) + 1);
  EXPECT_EQ(report.Sizes, 3); // 4096, 8192, 16384 cells
  EXPECT_GT(report.MaximumError, 0.01);
  EXPECT_LE(DenseError(table, f, 0.0, 1.0), 1.0);
}

TEST(TransferTable, DataInsideAConstantPartNeedsOneEntry)
{
  Ramp opacity{ { 10.0, 20.0 }, { 0.6, 0.9 }, true };
  const auto f = Gray(opacity, opacity);
  const double constant[2] = { 10.0, 20.0 };
  TransferTable table;
  const double below[2] = { -5.0, 3.0 };
  TableReport report = BuildTransferTable(table, f, below, false, constant, {}, TableOptions{});
  EXPECT_EQ(report.Entries, 1u);
  EXPECT_LE(report.MaximumError, 1e-7);
  EXPECT_EQ(table.ClassifyScalar(0.0).A, 0.6);
  const double touching[2] = { 20.0, 30.0 };
  report = BuildTransferTable(table, f, touching, false, constant, {}, TableOptions{});
  EXPECT_EQ(report.Entries, 1u);
  EXPECT_EQ(table.ClassifyScalar(25.0).A, 0.9);
  const double none[2] = { NaN, NaN }; // no finite value: a valid one-entry table at 0
  report = BuildTransferTable(table, f, none, false, constant, {}, TableOptions{});
  EXPECT_EQ(report.Entries, 1u);
  EXPECT_EQ(table.ClassifyScalar(0.0).A, 0.6);
}

} // namespace
