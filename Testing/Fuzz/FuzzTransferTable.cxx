// libFuzzer target: vg::BuildTransferTable and the table's lookups on a random piecewise-linear
// function, data range (huge, denormal, empty, one integer) and sizing options. Guards against
// non-finite or out-of-range classification, a report that contradicts itself, lookups that
// are not monotone, step colours above their opacity, an exact table that is not exact at the
// integers, and tables larger than the options allow.
#include "vgFuzzInput.h"
#include "vgFuzzScene.h"
#include "vgTransferTable.h"

#include <algorithm>
#include <cstdio>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size)
{
  vgfuzz::Input in(bytes, size);
  const bool integerData = in.Bool();
  double range[2];
  switch (in.Int(0, 3))
  {
    case 0: // integer ranges
      range[0] = static_cast<double>(in.Int(-70000, 70000));
      range[1] = range[0] + static_cast<double>(in.Int(0, 140000));
      break;
    case 1: // any magnitude, denormal to huge
      range[0] = in.Magnitude(-320, 308, true);
      range[1] = range[0] + in.Magnitude(-320, 308, false);
      break;
    case 2: // hostile ends (the mappers pass only finite ranges, in order)
      range[0] = in.Maybe(-1, 1, 2);
      range[1] = in.Maybe(-1, 1, 2);
      if (!std::isfinite(range[0]) || !std::isfinite(range[1]) || range[0] > range[1])
      {
        return 0;
      }
      break;
    default: // a constant
      range[0] = range[1] = in.Magnitude(-320, 308, true);
      break;
  }
  if (!std::isfinite(range[1]))
  {
    return 0;
  }
  const vgfuzz::PiecewiseFunction f = vgfuzz::DecodeFunction(in, range);
  vg::TableOptions options;
  options.MaximumCells = std::size_t(1) << in.Int(0, 16);
  options.InitialCells = std::size_t(1) << in.Int(0, 16);
  options.Tolerance = in.Magnitude(-8, 0, false);
  options.MaximumExactEntries = static_cast<double>(in.Int(0, 1 << 17));
  const double outside[2] = { f.X.front(), f.X.back() };
  std::vector<double> checks(f.X);
  vg::TransferTable table;
  const vg::TableReport report =
    vg::BuildTransferTable(table, f, range, integerData, outside, checks, options);

  VGFUZZ_CHECK(report.Entries == table.GetSize() && report.Entries >= 1);
  VGFUZZ_CHECK(std::isfinite(report.MaximumError) && report.MaximumError >= 0);
  VGFUZZ_CHECK(
    report.WithinTolerance == (report.MaximumError <= options.Tolerance) || report.ExactPerValue);
  VGFUZZ_CHECK(report.ExactPerValue ||
    report.Entries <= std::max(options.MaximumCells, options.InitialCells) + 1);
  VGFUZZ_CHECK(report.Entries <= (std::size_t(1) << 17) + 1);
  VGFUZZ_CHECK(report.Sizes >= 1);

  const double stepOverUnit = in.Magnitude(-6, 3, false);
  const bool exact = in.Bool();
  table.SetStep(stepOverUnit, exact);
  double previous = -INFINITY;
  const int probes = static_cast<int>(in.Int(1, 64));
  std::vector<double> scalars;
  for (int p = 0; p < probes; ++p)
  {
    scalars.push_back(range[0] + in.Maybe(-0.5, 1.5, 8) * (range[1] - range[0]));
  }
  scalars.push_back(range[0]);
  scalars.push_back(range[1]);
  scalars.push_back(std::numeric_limits<double>::quiet_NaN());
  // NaN sorts nowhere: it goes last, checked apart.
  std::sort(scalars.begin(),
    std::partition(scalars.begin(), scalars.end(), [](double v) { return !std::isnan(v); }));
  for (const double s : scalars)
  {
    double c;
    if (!table.Coordinate(s, c))
    {
      VGFUZZ_CHECK(!std::isfinite(s));
      continue;
    }
    if (!(std::isfinite(c) && c >= previous))
    {
      std::fprintf(stderr,
        "vgfuzz: scalar %.17g (range %.17g %.17g, %zu entries) at %.17g after %.17g\n", s, range[0],
        range[1], table.GetSize(), c, previous);
      VGFUZZ_CHECK(!"Coordinate is finite and monotone");
    }
    previous = c;
    const vg::StraightRGBA k = table.Classify(c);
    for (double v : { k.R, k.G, k.B, k.A })
    {
      VGFUZZ_CHECK(v >= 0 && v <= 1);
    }
    const vg::RGBA step = table.StepColor(c);
    const vg::RGBA partial = table.PartialStepColor(c, in.Unit() * stepOverUnit, exact);
    const vg::RGBA unit = table.UnitColor(c);
    for (const vg::RGBA& q : { step, partial, unit })
    {
      for (float v : { q.R, q.G, q.B, q.A })
      {
        VGFUZZ_CHECK(v >= 0.0f && v <= 1.0f);
      }
      VGFUZZ_CHECK(q.R <= q.A + 1e-6f && q.G <= q.A + 1e-6f && q.B <= q.A + 1e-6f);
    }
    VGFUZZ_CHECK(table.MaxUnitOpacity(c, c) >= k.A - 1e-6);
    // An exact table holds f at every integer, up to the float rounding of the entries.
    if (report.ExactPerValue && s == std::floor(s) && s >= range[0] && s <= range[1])
    {
      const vg::StraightRGBA want = f(s);
      if (!(std::fabs(want.A - k.A) <= 1e-6 && std::fabs(want.R - k.R) <= 1e-6))
      {
        std::fprintf(stderr, "vgfuzz: at %.17g table (%g, %g) function (%g, %g)\n", s, k.R, k.A,
          want.R, want.A);
        VGFUZZ_CHECK(!"an exact table is exact at the integers");
      }
    }
  }
  const vg::StraightRGBA none = table.ClassifyScalar(std::numeric_limits<double>::quiet_NaN());
  VGFUZZ_CHECK(none.R == 0 && none.G == 0 && none.B == 0 && none.A == 0);
  return 0;
}
