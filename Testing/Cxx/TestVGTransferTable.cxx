// Guards vtkVGTransferTable, the one place a vtkVolumeProperty becomes the table that
// vtkVGClassifier and the mappers share: exactness per value for 8- and 16-bit data, the
// measured error bound for float data with sharp kinks and curved segments, exact Clamping-off
// jumps, the MTime cache (rebuild on every change, and only then), the property checks and the
// gradient-opacity table.
#include "vgTestChecks.h"
#include "vgTestScenes.h"
#include "vtkVGTransferTable.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>
#include <string>

namespace
{
vgtest::Checks Expect;

double Clamp01(double v)
{
  return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
}

// What vtkVGTransferTable promises to reproduce: the VTK functions at the scalar, clamped.
vg::StraightRGBA Reference(vtkVolumeProperty* property, double s)
{
  double c[3];
  if (property->GetColorChannels(0) == 3)
  {
    property->GetRGBTransferFunction(0)->GetColor(s, c);
  }
  else
  {
    c[0] = c[1] = c[2] = property->GetGrayTransferFunction(0)->GetValue(s);
  }
  return vg::StraightRGBA{ Clamp01(c[0]), Clamp01(c[1]), Clamp01(c[2]),
    Clamp01(property->GetScalarOpacity(0)->GetValue(s)) };
}

double Error(const vg::StraightRGBA& a, const vg::StraightRGBA& b)
{
  return std::max(std::max(std::abs(a.R - b.R), std::abs(a.G - b.G)),
    std::max(std::abs(a.B - b.B), std::abs(a.A - b.A)));
}

double DenseError(vtkVGTransferTable* table, vtkVolumeProperty* property, double lo, double hi)
{
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> u(lo, hi);
  double worst = 0;
  for (int i = 0; i < 300000; ++i)
  {
    const double s = u(generator);
    worst = std::max(worst, Error(table->GetTable().ClassifyScalar(s), Reference(property, s)));
  }
  return worst;
}

void TestExactIntegers()
{
  auto property = vgtest::CurvedRampProperty(0, 255, false);
  vtkNew<vtkVGTransferTable> table;
  const double uchar[2] = { 0, 255 };
  Expect(table->Update(property, VTK_UNSIGNED_CHAR, uchar), "uchar table builds");
  Expect(table->GetExactPerValue() && table->GetNumberOfEntries() == 256,
    "uchar: one entry per value (256)");
  double worst = 0;
  bool opacityExact = true;
  for (int v = 0; v <= 255; ++v)
  {
    const vg::StraightRGBA got = table->GetTable().ClassifyScalar(v);
    const vg::StraightRGBA want = Reference(property, v);
    worst = std::max(worst, Error(got, want));
    opacityExact = opacityExact && got.A == want.A;
  }
  Expect(worst <= 1e-7, "uchar: every value equals the VTK functions to float rounding");
  Expect(opacityExact, "uchar: opacity equal bit for bit (stored in double)");
  Expect(table->GetMaximumTableError() <= 1e-7, "uchar: reported error is float rounding only");

  auto wide = vgtest::CurvedRampProperty(0, 65535, true);
  const double ushort[2] = { 0, 65535 };
  Expect(table->Update(wide, VTK_UNSIGNED_SHORT, ushort), "ushort table builds");
  Expect(table->GetExactPerValue() && table->GetNumberOfEntries() == 65536,
    "ushort: one entry per value (65536)");
  worst = 0;
  for (int v = 0; v <= 65535; v += 7)
  {
    worst = std::max(worst, Error(table->GetTable().ClassifyScalar(v), Reference(wide, v)));
  }
  Expect(worst <= 1e-7, "ushort: values equal the VTK functions to float rounding");

  auto signedShort = vgtest::CurvedRampProperty(-1000, 3000, true);
  const double shortRange[2] = { -1200, 3100 }; // the data reaches past the nodes
  Expect(table->Update(signedShort, VTK_SHORT, shortRange), "short table builds");
  Expect(table->GetExactPerValue() && table->GetNumberOfEntries() == 4301,
    "short: one entry per value of the data range (4301)");
  worst = 0;
  for (int v = -1200; v <= 3100; ++v)
  {
    worst = std::max(worst, Error(table->GetTable().ClassifyScalar(v), Reference(signedShort, v)));
  }
  Expect(worst <= 1e-7, "short: values outside the nodes included");

  const double intRange[2] = { 0, 100000 };
  auto ints = vgtest::CurvedRampProperty(0, 100000, true);
  Expect(table->Update(ints, VTK_INT, intRange) && !table->GetExactPerValue(),
    "int with 100001 values: adaptive, not per value");
}

void TestFloatErrorBound()
{
  for (bool clamping : { true, false })
  {
    const std::string tag = clamping ? " (Clamping on)" : " (Clamping off)";
    auto property = vgtest::CurvedRampProperty(-20.0, 980.0, clamping);
    vtkNew<vtkVGTransferTable> table;
    const double range[2] = { -75.5, 1033.25 }; // beyond the nodes on both sides
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    Expect(table->Update(property, VTK_FLOAT, range), "float table builds" + tag);
    timer->StopTimer();
    std::cout << "  float" << tag << ": " << table->GetNumberOfEntries() << " entries, measured "
              << "error " << table->GetMaximumTableError() << ", built in "
              << timer->GetElapsedTime() << " s\n";
    Expect(!table->GetExactPerValue() && table->GetWithinTolerance() &&
        table->GetMaximumTableError() <= 1e-4,
      "float: measured error within the 1e-4 tolerance" + tag);
    const double dense = DenseError(table, property, range[0], range[1]);
    const double nearRamp = DenseError(table, property, 380.0, 400.0);
    std::cout << "  dense error " << dense << ", near the steep ramp " << nearRamp << "\n";
    // Piecewise-linear parts: the measure is exact; curved parts: measured where it peaks.
    Expect(dense <= 1.05 * table->GetMaximumTableError() + 1e-7 &&
        nearRamp <= 1.05 * table->GetMaximumTableError() + 1e-7,
      "float: the reported error bounds the error at 600000 random scalars" + tag);
    // Just outside the outermost nodes, a Clamping-off function jumps: exact either way.
    const double first = -20.0 + 0.1 * 1000.0;
    const double last = -20.0 + 0.9 * 1000.0;
    const double justBelow = std::nextafter(first, -1e9);
    const double justAbove = std::nextafter(last, 1e9);
    Expect(
      Error(table->GetTable().ClassifyScalar(justBelow), Reference(property, justBelow)) <= 1e-7 &&
        Error(table->GetTable().ClassifyScalar(justAbove), Reference(property, justAbove)) <=
          1e-7 &&
        Error(table->GetTable().ClassifyScalar(first), Reference(property, first)) <= 1e-7 &&
        Error(table->GetTable().ClassifyScalar(last), Reference(property, last)) <= 1e-7,
      "float: exact at and just beyond the outermost nodes" + tag);
  }

  // A ramp over 1e-6 of the range: the 2^20-cell cap is reached, the error reported honestly.
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 1, 1, 1);
  color->AddRGBPoint(1000, 1, 1, 1);
  vtkNew<vtkPiecewiseFunction> steep;
  steep->AddPoint(0, 0);
  steep->AddPoint(500, 0);
  steep->AddPoint(500.001, 1);
  steep->AddPoint(1000, 1);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(steep);
  vtkNew<vtkVGTransferTable> table;
  const double range[2] = { 0, 1000 };
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  table->Update(property, VTK_DOUBLE, range);
  timer->StopTimer();
  std::cout << "  1e-6-wide ramp: " << table->GetNumberOfEntries() << " entries, error "
            << table->GetMaximumTableError() << ", built in " << timer->GetElapsedTime() << " s\n";
  Expect(!table->GetWithinTolerance() && table->GetNumberOfEntries() == (1u << 20) + 1,
    "unresolvable ramp: stops at the 2^20-cell cap and says so");
  Expect(DenseError(table, property, 499.99, 500.01) <= table->GetMaximumTableError() + 1e-7,
    "unresolvable ramp: the reported error still bounds the real one");
}

void TestCache()
{
  auto property = vgtest::CurvedRampProperty(0, 100, true);
  vtkNew<vtkVGTransferTable> table;
  const double range[2] = { 0, 100 };
  table->Update(property, VTK_FLOAT, range);
  table->Update(property, VTK_FLOAT, range);
  Expect(table->GetNumberOfBuilds() == 1, "same property, type and range: built once");
  const double other[2] = { 0, 101 };
  table->Update(property, VTK_FLOAT, other);
  Expect(table->GetNumberOfBuilds() == 2, "range change rebuilds");
  table->Update(property, VTK_FLOAT, other);
  Expect(table->GetNumberOfBuilds() == 2, "…and only once");
  table->Update(property, VTK_DOUBLE, other);
  Expect(table->GetNumberOfBuilds() == 3, "scalar type change rebuilds");
  property->GetScalarOpacity(0)->AddPoint(50, 1.0);
  table->Update(property, VTK_DOUBLE, other);
  Expect(table->GetNumberOfBuilds() == 4, "an edited opacity function rebuilds");
  Expect(std::abs(table->GetTable().ClassifyScalar(50).A - 1.0) <= table->GetMaximumTableError(),
    "…with the new node");
  property->GetRGBTransferFunction(0)->AddRGBPoint(50, 0, 0, 1);
  table->Update(property, VTK_DOUBLE, other);
  Expect(table->GetNumberOfBuilds() == 5, "an edited colour function rebuilds");
  property->SetScalarOpacityUnitDistance(2.0);
  table->Update(property, VTK_DOUBLE, other);
  Expect(table->GetNumberOfBuilds() == 6 && table->GetUnitDistance() == 2.0,
    "a property setting (unit distance) rebuilds");
  table->SetTolerance(1e-5);
  table->Update(property, VTK_DOUBLE, other);
  Expect(table->GetNumberOfBuilds() == 7, "a table setting (tolerance) rebuilds");
  table->Update(property, VTK_DOUBLE, other);
  Expect(table->GetNumberOfBuilds() == 7, "nothing changed: no rebuild");

  // A different property whose MTime is older than the last build still rebuilds.
  auto older = vgtest::CurvedRampProperty(0, 100, true);
  older->GetScalarOpacity(0)->AddPoint(10, 0.25);
  auto newer = vgtest::CurvedRampProperty(0, 100, true);
  table->Update(newer, VTK_DOUBLE, other);
  const vtkIdType builds = table->GetNumberOfBuilds();
  table->Update(older, VTK_DOUBLE, other);
  Expect(table->GetNumberOfBuilds() == builds + 1 && table->GetTable().ClassifyScalar(10).A == 0.25,
    "another property object (older MTime) rebuilds");

  // A failed update keeps the previous table and does not count as a build.
  vtkNew<vtkVolumeProperty> empty;
  Expect(!table->Update(empty, VTK_DOUBLE, other) && table->GetNumberOfBuilds() == builds + 1 &&
      table->GetTable().ClassifyScalar(10).A == 0.25,
    "a refused property keeps the previous table");

  // SetStep corrects the opacities for the step (exact model) and is skipped when unchanged.
  table->Update(older, VTK_DOUBLE, other);
  table->SetStep(2.0, true);
  double c;
  table->GetTable().Coordinate(10, c);
  const float expected = static_cast<float>(1 - (1 - 0.25) * (1 - 0.25));
  Expect(std::abs(table->GetTable().StepColor(c).A - expected) < 1e-6f,
    "SetStep: exact step correction 1 - (1 - a)^2");
}

void TestChecks()
{
  vtkNew<vtkVGTransferTable> table;
  const double range[2] = { 0, 10 };
  // Update first, then read the error (argument evaluation order is unspecified).
  auto refused = [&](vtkVolumeProperty* property, const std::string& part, const std::string& what)
  {
    const bool failed = !table->Update(property, VTK_FLOAT, range);
    const std::string error = table->GetLastError();
    Expect(failed && error.find(part) != std::string::npos, what + ": \"" + error + "\"");
  };
  refused(nullptr, "No vtkVolumeProperty", "null property refused");
  vtkNew<vtkVolumeProperty> nothing;
  refused(nothing, "transfer function", "placeholder functions refused");
  vtkNew<vtkVolumeProperty> colorOnly;
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 1, 1, 1);
  colorOnly->SetColor(color);
  refused(colorOnly, "scalar opacity", "colour but no opacity refused");
  vtkNew<vtkVolumeProperty> emptyOpacity;
  vtkNew<vtkPiecewiseFunction> none;
  emptyOpacity->SetColor(color);
  emptyOpacity->SetScalarOpacity(none);
  refused(emptyOpacity, "no points", "empty opacity function refused");
  auto property = vgtest::CurvedRampProperty(0, 10, true);
  property->SetScalarOpacityUnitDistance(0.0);
  refused(property, "ScalarOpacityUnitDistance", "zero unit distance refused");
  property->SetScalarOpacityUnitDistance(1.0);
  Expect(!table->Update(property, VTK_STRING, range), "a non-numeric type refused");
  Expect(table->Update(property, VTK_FLOAT, range) && table->GetLastError().empty(),
    "a valid property clears the error");
  const double noFinite[2] = { 1, -1 };
  Expect(table->Update(property, VTK_FLOAT, noFinite), "no finite value: a valid table");

  // Gray colour functions.
  vtkNew<vtkVolumeProperty> gray;
  vtkNew<vtkPiecewiseFunction> ramp;
  ramp->AddPoint(0, 0.25);
  ramp->AddPoint(10, 0.75);
  gray->SetColor(ramp);
  gray->SetScalarOpacity(property->GetScalarOpacity(0));
  Expect(table->Update(gray, VTK_UNSIGNED_CHAR, range) &&
      std::abs(table->GetTable().ClassifyScalar(5).G - 0.5) < 1e-7,
    "gray colour function replicated to R, G, B");
}

void TestGradientOpacity()
{
  auto property = vgtest::CurvedRampProperty(0, 10, true);
  Expect(!vtkVGTransferTable::UsesGradientOpacity(property), "no gradient function: not used");
  vtkNew<vtkPiecewiseFunction> gradient;
  gradient->AddPoint(1, 0.0);
  gradient->AddPoint(5, 1.0);
  property->SetGradientOpacity(gradient);
  Expect(vtkVGTransferTable::UsesGradientOpacity(property), "gradient function set: used");
  vtkNew<vtkVGTransferTable> table;
  Expect(table->UpdateGradientOpacity(property), "gradient table builds");
  const vg::TransferTable& g = table->GetGradientOpacityTable();
  Expect(g.ClassifyScalar(0.0).A == 0.0 && std::abs(g.ClassifyScalar(3.0).A - 0.5) < 1e-7 &&
      g.ClassifyScalar(1e30).A == 1.0,
    "gradient table: clamps below and above its nodes, linear between");
  Expect(table->GetMaximumGradientOpacityTableError() <= 1e-7, "gradient table: linear, exact");
  property->DisableGradientOpacityOn();
  Expect(
    !vtkVGTransferTable::UsesGradientOpacity(property) && !table->UpdateGradientOpacity(property),
    "DisableGradientOpacity on: not used");

  // A function that is 1 at every magnitude multiplies by exactly 1: not applied. Guards the
  // placeholder vtkVolumeProperty creates when VTK's own mappers ask for a gradient opacity
  // none was set, which would otherwise cost every sample a gradient.
  auto asked = vgtest::CurvedRampProperty(0, 10, true);
  asked->GetGradientOpacity(0); // what vtkFixedPointVolumeRayCastMapper does on every render
  Expect(asked->HasGradientOpacity(0) && !vtkVGTransferTable::UsesGradientOpacity(asked),
    "the placeholder a query creates: not used");
  vtkNew<vtkPiecewiseFunction> ones;
  ones->AddPoint(0, 1.0);
  ones->AddPoint(2, 1.0);
  ones->AddPoint(7, 1.0);
  auto constant = vgtest::CurvedRampProperty(0, 10, true);
  constant->SetGradientOpacity(ones);
  Expect(!vtkVGTransferTable::UsesGradientOpacity(constant), "1 at every node, clamped: not used");
  ones->ClampingOff(); // 0 beyond the nodes: no longer the identity
  Expect(vtkVGTransferTable::UsesGradientOpacity(constant), "1 at every node, not clamped: used");
  ones->ClampingOn();
  ones->AddPoint(9, 0.999);
  Expect(vtkVGTransferTable::UsesGradientOpacity(constant), "one node below 1: used");
}
} // namespace

int main()
{
  TestExactIntegers();
  TestFloatErrorBound();
  TestCache();
  TestChecks();
  TestGradientOpacity();
  vtkNew<vtkVGTransferTable> table;
  std::ostringstream print;
  table->Print(print);
  Expect(print.str().find("Tolerance") != std::string::npos &&
      print.str().find("MaximumNumberOfCells") != std::string::npos,
    "PrintSelf prints the settings");
  return Expect.Finish();
}
