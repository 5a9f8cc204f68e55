/**
 * @file vgTransferTable.h
 * @brief A transfer function sampled into a table: scalar → colour and opacity, with the
 * opacity already corrected for one ray step. Built once per transfer-function or step change,
 * looked up per sample.
 */
#ifndef vgTransferTable_h
#define vgTransferTable_h

#include "vgCompositing.h"
#include "vgTypes.h"

#include <cmath>
#include <cstddef>
#include <vector>

namespace vg
{

/**
 * Entries e = 0 … N-1 sit at scalar s_e = ScalarMin + e (ScalarMax - ScalarMin) / (N - 1).
 * A lookup between entries interpolates linearly. When the entries sit on every integer of an
 * integer scalar type's range the table is exact there; between entries the error is that of
 * linear interpolation of the transfer function (zero where it is piecewise linear between
 * entries).
 */
class TransferTable
{
public:
  /// Resizes to n entries over [scalarMin, scalarMax] (n == 1 or scalarMin == scalarMax: one
  /// entry that every finite scalar maps to). Entries are filled with SetEntry.
  void Resize(std::size_t n, double scalarMin, double scalarMax)
  {
    n = n < 1 ? 1 : n;
    this->Entries.assign(n, Entry{});
    this->ScalarMin = scalarMin;
    this->ScalarMax = scalarMax;
    const double span = scalarMax - scalarMin;
    this->IndexPerScalar = (n > 1 && span > 0) ? static_cast<double>(n - 1) / span : 0.0;
  }

  std::size_t GetSize() const
  {
    return this->Entries.size();
  }
  double ScalarOfEntry(std::size_t e) const
  {
    return this->IndexPerScalar > 0
      ? this->ScalarMin + static_cast<double>(e) / this->IndexPerScalar
      : this->ScalarMin;
  }

  /// rgb in [0,1]; unitOpacity is the transfer function's alpha, meaning "per unitDistance of
  /// ray" as vtkVolumeProperty's ScalarOpacityUnitDistance.
  void SetEntry(std::size_t e, double r, double g, double b, double unitOpacity)
  {
    Entry& entry = this->Entries[e];
    entry.R = static_cast<float>(r);
    entry.G = static_cast<float>(g);
    entry.B = static_cast<float>(b);
    entry.UnitOpacity = unitOpacity;
    entry.StepOpacity = static_cast<float>(unitOpacity);
  }

  /// Corrects every entry's opacity for a step of stepOverUnitDistance (Δs / u), with the exact
  /// model (1 - (1 - a)^(Δs/u)) or its first-order Taylor model (μ Δs). Once per frame.
  void SetStep(double stepOverUnitDistance, bool exact)
  {
    for (Entry& entry : this->Entries)
    {
      entry.StepOpacity =
        static_cast<float>(exact ? OpacityExact(entry.UnitOpacity, stepOverUnitDistance)
                                 : OpacityTaylor(entry.UnitOpacity, stepOverUnitDistance));
    }
  }

  /**
   * Continuous table coordinate of a scalar, clamped to [0, N-1]. Returns false for a
   * non-finite scalar (NaN or ±Inf): the caller treats such a sample as empty, so no NaN ever
   * reaches an index computation.
   */
  bool Coordinate(double scalar, double& coordinate) const
  {
    if (!std::isfinite(scalar))
    {
      return false;
    }
    double c = (scalar - this->ScalarMin) * this->IndexPerScalar;
    const double last = static_cast<double>(this->Entries.size() - 1);
    c = c < 0.0 ? 0.0 : (c > last ? last : c);
    coordinate = c;
    return true;
  }

  /// Premultiplied colour of a full step at table coordinate c (from Coordinate).
  RGBA StepColor(double c) const
  {
    std::size_t e0;
    float w;
    this->Split(c, e0, w);
    const Entry& a = this->Entries[e0];
    const Entry& b = this->Entries[e0 + (w > 0.0f ? 1 : 0)];
    const float alpha = a.StepOpacity + w * (b.StepOpacity - a.StepOpacity);
    return RGBA{ alpha * (a.R + w * (b.R - a.R)),
      alpha * (a.G + w * (b.G - a.G)),
      alpha * (a.B + w * (b.B - a.B)),
      alpha };
  }

  /// Premultiplied colour of a partial step of stepOverUnitDistance (the last, fractional
  /// step of a ray), opacity-corrected for that length with the chosen model.
  RGBA PartialStepColor(double c, double stepOverUnitDistance, bool exact) const
  {
    std::size_t e0;
    float w;
    this->Split(c, e0, w);
    const Entry& a = this->Entries[e0];
    const Entry& b = this->Entries[e0 + (w > 0.0f ? 1 : 0)];
    const double unit = a.UnitOpacity + w * (b.UnitOpacity - a.UnitOpacity);
    const float alpha = static_cast<float>(
      exact ? OpacityExact(unit, stepOverUnitDistance) : OpacityTaylor(unit, stepOverUnitDistance));
    return RGBA{ alpha * (a.R + w * (b.R - a.R)),
      alpha * (a.G + w * (b.G - a.G)),
      alpha * (a.B + w * (b.B - a.B)),
      alpha };
  }

private:
  struct Entry
  {
    float R = 0, G = 0, B = 0;
    float StepOpacity = 0;
    double UnitOpacity = 0;
  };

  void Split(double c, std::size_t& e0, float& w) const
  {
    const double f = std::floor(c);
    e0 = static_cast<std::size_t>(f);
    w = static_cast<float>(c - f);
    if (e0 + 1 >= this->Entries.size())
    {
      e0 = this->Entries.size() - 1;
      w = 0.0f;
    }
  }

  std::vector<Entry> Entries{ Entry{} };
  double ScalarMin = 0;
  double ScalarMax = 0;
  double IndexPerScalar = 0;
};

} // namespace vg

#endif
