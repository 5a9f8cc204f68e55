/**
 * @file vgTransferTable.h
 * @brief A transfer function sampled into a table: scalar → colour and opacity, with the
 * opacity already corrected for one ray step. Built once per transfer-function or step change,
 * looked up per sample, and shared by the classification filters and the mappers so that the two
 * can never disagree.
 */
#ifndef vgTransferTable_h
#define vgTransferTable_h

#include "vgCompositing.h"
#include "vgTrilinear.h"
#include "vgTypes.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace vg
{

/**
 * A classified colour that is *not* premultiplied ("straight" alpha, what VTK's colour filters
 * such as vtkImageMapToColors produce): R, G, B the colour in [0, 1] and A the transfer
 * function's opacity in [0, 1], per ScalarOpacityUnitDistance of ray (no step correction).
 */
struct StraightRGBA
{
  double R;
  double G;
  double B;
  double A;
};

/// [0, 1] → 0 … 255, rounded to nearest (ties up), values outside [0, 1] (and NaN) clamped
/// (NaN → 0). The quantisation the classifier's unsigned char output uses: its error is at most
/// 0.5 / 255 per channel.
inline unsigned char UnitToByte(double v)
{
  // Branch-free (max/min instructions): a NaN fails the comparison and becomes 0.
  const double positive = v > 0.0 ? v : 0.0;
  const double unit = positive < 1.0 ? positive : 1.0;
  return static_cast<unsigned char>(unit * 255.0 + 0.5);
}

/**
 * The narrowest scalar range that tables and normalisations resolve: 2^-960 (about 1e-289).
 * Only denormal or nearly denormal data (values such as 1e-311) has a narrower non-zero range;
 * the reciprocal of such a span overflows (0·∞ = NaN in the normalised scalar, an infinite
 * table step), so it is treated as a zero range: every value classifies as the range's minimum
 * and normalises to 1, as in a constant volume (docs/input-policy.md). At 2^-960 a table of
 * 2^26 entries still has a finite step.
 */
constexpr double SmallestScalarSpan = 0x1p-960;

/// 1 / span for a span the tables resolve (SmallestScalarSpan), else 0 (a zero range).
inline double InverseScalarSpan(double span)
{
  return span >= SmallestScalarSpan ? 1.0 / span : 0.0; // also 0 for NaN; 1/inf is 0
}

/**
 * Entries e = 0 … N-1 sit at scalar s_e = ScalarMin + e (ScalarMax - ScalarMin) / (N - 1),
 * exactly ScalarMin and ScalarMax at the ends. A lookup between entries interpolates linearly.
 * When the entries sit on every integer of an integer scalar type's range the table is exact
 * there; between entries the error is that of linear interpolation of the transfer function
 * (zero where it is piecewise linear between entries).
 *
 * Scalars outside [ScalarMin, ScalarMax] clamp to the value at the nearer end, unless an
 * out-of-range entry was set with SetBelowRangeEntry / SetAboveRangeEntry: then every scalar below
 * (above) the table's range gets that entry exactly, never interpolated with an in-range one.
 * Likewise a scalar exactly equal to ScalarMin (ScalarMax) gets the entry set with
 * SetAtMinimumEntry (SetAtMaximumEntry), if any, instead of entry 0 (N-1). That is how a table over
 * the part of the data range where the functions have nodes stays exact across the jump a VTK
 * function with Clamping off makes at its first and last node — vtkPiecewiseFunction even returns 0
 * *at* its first node then, while the colour function returns the node's colour there.
 */
class TransferTable
{
public:
  /// Resizes to n entries over [scalarMin, scalarMax] (n == 1 or scalarMin == scalarMax: one
  /// entry that every finite in-range scalar maps to) and forgets the out-of-range and end
  /// entries. Entries are filled with SetEntry.
  void Resize(std::size_t n, double scalarMin, double scalarMax)
  {
    n = n < 1 ? 1 : n;
    // Layout: [below-range, at-minimum, entry 0 … entry n-1, at-maximum, above-range], so the
    // coordinate is monotone in the scalar.
    this->Entries.assign(n + 4, Entry{});
    this->ScalarMin = scalarMin;
    this->ScalarMax = scalarMax;
    const double span = scalarMax - scalarMin;
    this->IndexPerScalar = n > 1 ? static_cast<double>(n - 1) * InverseScalarSpan(span) : 0.0;
    this->HasBelow = false;
    this->HasAbove = false;
    this->HasAtMin = false;
    this->HasAtMax = false;
  }

  /// The number of in-range entries N (the out-of-range and end entries are not counted).
  std::size_t GetSize() const
  {
    return this->Entries.size() - 4;
  }
  double GetScalarMin() const
  {
    return this->ScalarMin;
  }
  double GetScalarMax() const
  {
    return this->ScalarMax;
  }
  /// The scalar entry e sits at: exactly ScalarMin for e = 0 and ScalarMax for e = N-1, and
  /// ScalarMin + e for a table with one entry per integer of an integer range.
  double ScalarOfEntry(std::size_t e) const
  {
    const std::size_t n = this->GetSize();
    if (e == 0 || this->IndexPerScalar == 0)
    {
      return this->ScalarMin;
    }
    if (e + 1 >= n)
    {
      return this->ScalarMax;
    }
    return this->ScalarMin +
      (this->ScalarMax - this->ScalarMin) * static_cast<double>(e) / static_cast<double>(n - 1);
  }

  /// rgb in [0,1]; unitOpacity is the transfer function's alpha, meaning "per unitDistance of
  /// ray" as vtkVolumeProperty's ScalarOpacityUnitDistance. e in [0, N).
  void SetEntry(std::size_t e, double r, double g, double b, double unitOpacity)
  {
    Fill(this->Entries[e + 2], r, g, b, unitOpacity);
  }
  /// The entry every scalar < ScalarMin gets (instead of entry 0).
  void SetBelowRangeEntry(double r, double g, double b, double unitOpacity)
  {
    Fill(this->Entries.front(), r, g, b, unitOpacity);
    this->HasBelow = true;
  }
  /// The entry every scalar > ScalarMax gets (instead of entry N-1).
  void SetAboveRangeEntry(double r, double g, double b, double unitOpacity)
  {
    Fill(this->Entries.back(), r, g, b, unitOpacity);
    this->HasAbove = true;
  }
  /// The entry a scalar exactly equal to ScalarMin gets (instead of entry 0, which then holds
  /// the function's limit from inside the range).
  void SetAtMinimumEntry(double r, double g, double b, double unitOpacity)
  {
    Fill(this->Entries[1], r, g, b, unitOpacity);
    this->HasAtMin = true;
  }
  /// The entry a scalar exactly equal to ScalarMax gets (instead of entry N-1).
  void SetAtMaximumEntry(double r, double g, double b, double unitOpacity)
  {
    Fill(this->Entries[this->Entries.size() - 2], r, g, b, unitOpacity);
    this->HasAtMax = true;
  }
  bool HasBelowRangeEntry() const
  {
    return this->HasBelow;
  }
  bool HasAboveRangeEntry() const
  {
    return this->HasAbove;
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
   * The table coordinate of a scalar, for StepColor, PartialStepColor and Classify; treat it as
   * opaque, but it is monotone in the scalar (in-range scalars map to [2, N+1]; below-range 0,
   * at-minimum 1, at-maximum N+2, above-range N+3). Returns false for a non-finite scalar (NaN
   * or ±Inf): the caller treats such a sample as empty, so no NaN ever reaches an index
   * computation.
   */
  VG_ALWAYS_INLINE bool Coordinate(double scalar, double& coordinate) const
  {
    if (!std::isfinite(scalar))
    {
      return false;
    }
    const double first = 2.0;
    const double last = static_cast<double>(this->Entries.size() - 3); // entry N-1
    if (scalar <= this->ScalarMin)
    {
      // Without a below-range entry a scalar clamps to the value at ScalarMin (monotone).
      const double atMin = this->HasAtMin ? 1.0 : first;
      coordinate = scalar < this->ScalarMin && this->HasBelow ? 0.0 : atMin;
      return true;
    }
    if (scalar >= this->ScalarMax)
    {
      const double atMax = this->HasAtMax ? last + 1.0 : last;
      coordinate = scalar > this->ScalarMax && this->HasAbove ? last + 2.0 : atMax;
      return true;
    }
    // The clamp absorbs rounding of (scalar - min) * (N - 1) / span a few ulps past N - 1.
    const double c = first + (scalar - this->ScalarMin) * this->IndexPerScalar;
    coordinate = c < last ? c : last;
    return true;
  }

  /// Premultiplied colour of a full step at table coordinate c (from Coordinate).
  VG_ALWAYS_INLINE RGBA StepColor(double c) const
  {
    const auto [a, b, w] = this->Around(c);
#if defined(__SSE2__)
    // The four lanes (R, G, B, step opacity) of an entry are one aligned load: interpolate all
    // four at once, then multiply the colour lanes by the interpolated opacity and the opacity
    // lane by 1. Per lane these are the float operations of the scalar code below, in the same
    // order, so the result is the same bit for bit.
    const __m128 lo = _mm_load_ps(&a.R);
    const __m128 v = _mm_add_ps(lo, _mm_mul_ps(_mm_set1_ps(w), _mm_sub_ps(_mm_load_ps(&b.R), lo)));
    const __m128 alpha = _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 3, 3, 3));
    const __m128 colourLanes = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
    const __m128 factor = _mm_or_ps(_mm_and_ps(alpha, colourLanes), _mm_set_ps(1.0f, 0, 0, 0));
    RGBA out;
    _mm_storeu_ps(&out.R, _mm_mul_ps(v, factor));
    return out;
#else
    const float alpha = a.StepOpacity + w * (b.StepOpacity - a.StepOpacity);
    return RGBA{ alpha * (a.R + w * (b.R - a.R)), alpha * (a.G + w * (b.G - a.G)),
      alpha * (a.B + w * (b.B - a.B)), alpha };
#endif
  }

  /// Premultiplied colour of a partial step of stepOverUnitDistance (the last, fractional
  /// step of a ray), opacity-corrected for that length with the chosen model.
  VG_ALWAYS_INLINE RGBA PartialStepColor(double c, double stepOverUnitDistance, bool exact) const
  {
    const auto [a, b, w] = this->Around(c);
    const double unit = a.UnitOpacity + w * (b.UnitOpacity - a.UnitOpacity);
    const float alpha = static_cast<float>(
      exact ? OpacityExact(unit, stepOverUnitDistance) : OpacityTaylor(unit, stepOverUnitDistance));
    return RGBA{ alpha * (a.R + w * (b.R - a.R)), alpha * (a.G + w * (b.G - a.G)),
      alpha * (a.B + w * (b.B - a.B)), alpha };
  }

  /**
   * Plain classification at table coordinate c: the interpolated colour and unit opacity, not
   * premultiplied and not step-corrected (what a classification filter outputs). Interpolated
   * in double; the colours are stored as float (relative rounding ≤ 2⁻²⁴).
   */
  StraightRGBA Classify(double c) const
  {
    // c >= 0 (from Coordinate): truncation is floor, without a libm call.
    std::size_t e0 = static_cast<std::size_t>(static_cast<std::int64_t>(c));
    double w = c - static_cast<double>(e0);
    if (e0 + 1 >= this->Entries.size())
    {
      e0 = this->Entries.size() - 1;
      w = 0.0;
    }
    const Entry& a = this->Entries[e0];
    const Entry& b = this->Entries[e0 + (w > 0.0 ? 1 : 0)];
    return StraightRGBA{ a.R + w * (static_cast<double>(b.R) - a.R),
      a.G + w * (static_cast<double>(b.G) - a.G), a.B + w * (static_cast<double>(b.B) - a.B),
      a.UnitOpacity + w * (b.UnitOpacity - a.UnitOpacity) };
  }

  /// Classify of a scalar; a non-finite scalar gives (0, 0, 0, 0).
  StraightRGBA ClassifyScalar(double scalar) const
  {
    double c;
    if (!this->Coordinate(scalar, c))
    {
      return StraightRGBA{ 0.0, 0.0, 0.0, 0.0 };
    }
    return this->Classify(c);
  }

  /**
   * "Classify, then interpolate" (pre-classification): each of the 8 voxels of a cell is
   * classified on its own (StepColor; a non-finite voxel is (0,0,0,0)) and the premultiplied
   * colours are interpolated trilinearly with weights w[0..2] in [0, 1] along x, y, z. Corner
   * k = dx + 2 dy + 4 dz holds the voxel at offset (dx, dy, dz). Interpolating premultiplied
   * colours keeps a transparent neighbour from bleeding its colour into the sample.
   */
  RGBA PreClassifiedStepColor(const double corners[8], const double w[3]) const
  {
    RGBA classified[8];
    for (int k = 0; k < 8; ++k)
    {
      double c;
      classified[k] =
        this->Coordinate(corners[k], c) ? this->StepColor(c) : RGBA{ 0.0f, 0.0f, 0.0f, 0.0f };
    }
    return InterpolateTrilinear(classified, w);
  }

  /// As PreClassifiedStepColor, for a partial step of stepOverUnitDistance (PartialStepColor
  /// per voxel, then interpolated).
  RGBA PreClassifiedPartialStepColor(
    const double corners[8], const double w[3], double stepOverUnitDistance, bool exact) const
  {
    RGBA classified[8];
    for (int k = 0; k < 8; ++k)
    {
      double c;
      classified[k] = this->Coordinate(corners[k], c)
        ? this->PartialStepColor(c, stepOverUnitDistance, exact)
        : RGBA{ 0.0f, 0.0f, 0.0f, 0.0f };
    }
    return InterpolateTrilinear(classified, w);
  }

  /// Trilinear interpolation of 8 premultiplied colours (corner k = dx + 2 dy + 4 dz) in
  /// float, with weights w[0..2] along x, y, z rounded to float.
  static RGBA InterpolateTrilinear(const RGBA corners[8], const double w[3])
  {
    const float wf[3] = { static_cast<float>(w[0]), static_cast<float>(w[1]),
      static_cast<float>(w[2]) };
    return Trilinear(corners, wf);
  }

  /// Premultiplied colour with the transfer function's own (unit-distance) opacity, for modes
  /// that classify one value per ray (maximum / minimum / average intensity, additive).
  VG_ALWAYS_INLINE RGBA UnitColor(double c) const
  {
    const auto [a, b, w] = this->Around(c);
    const float alpha = static_cast<float>(a.UnitOpacity + w * (b.UnitOpacity - a.UnitOpacity));
    return RGBA{ alpha * (a.R + w * (b.R - a.R)), alpha * (a.G + w * (b.G - a.G)),
      alpha * (a.B + w * (b.B - a.B)), alpha };
  }

  /// Largest unit opacity a lookup at a coordinate in [c0, c1] (from Coordinate, which is
  /// monotone in the scalar) can return: the maximum over the entries floor(c0) … ceil(c1),
  /// interpolation neighbours included. Space leaping uses it to call a block empty.
  double MaxUnitOpacity(double c0, double c1) const
  {
    std::size_t e0, e1;
    this->EntrySpan(c0, c1, e0, e1);
    double m = 0;
    for (std::size_t e = e0; e <= e1; ++e)
    {
      m = this->Entries[e].UnitOpacity > m ? this->Entries[e].UnitOpacity : m;
    }
    return m;
  }

  /**
   * For AnyOpacity: element e is the number of entries before e with a unit opacity above 0
   * (size + 1 elements). Build it once per table, then ask about many ranges in O(1).
   */
  std::vector<std::uint32_t> OpaqueCounts() const
  {
    std::vector<std::uint32_t> counts(this->Entries.size() + 1, 0);
    for (std::size_t e = 0; e < this->Entries.size(); ++e)
    {
      counts[e + 1] = counts[e] + (this->Entries[e].UnitOpacity > 0 ? 1 : 0);
    }
    return counts;
  }

  /// MaxUnitOpacity(c0, c1) > 0, from this table's OpaqueCounts: the same entries, in O(1).
  bool AnyOpacity(const std::vector<std::uint32_t>& counts, double c0, double c1) const
  {
    std::size_t e0, e1;
    this->EntrySpan(c0, c1, e0, e1);
    return counts[e1 + 1] > counts[e0];
  }

private:
  /// The entries a lookup at a coordinate in [c0, c1] can touch: floor(c0) … floor(c1) + 1,
  /// clamped to the table.
  void EntrySpan(double c0, double c1, std::size_t& e0, std::size_t& e1) const
  {
    const std::size_t last = this->Entries.size() - 1;
    e0 = static_cast<std::size_t>(c0 > 0 ? c0 : 0);
    e1 = static_cast<std::size_t>(c1 > 0 ? c1 : 0) + 1;
    e0 = e0 > last ? last : e0;
    e1 = e1 > last ? last : e1;
  }

  /// 16-byte aligned so that R, G, B and StepOpacity are one vector load (StepColor).
  struct alignas(16) Entry
  {
    float R = 0, G = 0, B = 0;
    float StepOpacity = 0;
    double UnitOpacity = 0;
  };

  /// Stores an entry with each value clamped into [0, 1] and NaN made 0: the functions'
  /// contract, enforced where entries are stored, so a function evaluated where its own
  /// arithmetic overflows (w = inf / inf between nodes near ±1e308) cannot store NaN.
  static void Fill(Entry& entry, double r, double g, double b, double unitOpacity)
  {
    auto unit = [](double v)
    {
      return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
    };
    entry.R = static_cast<float>(unit(r));
    entry.G = static_cast<float>(unit(g));
    entry.B = static_cast<float>(unit(b));
    entry.UnitOpacity = unit(unitOpacity);
    entry.StepOpacity = static_cast<float>(entry.UnitOpacity);
  }

  /// The two entries about table coordinate c (c >= 0, from Coordinate) and the weight of the
  /// second: the colour at c is A + W (B - A).
  struct Bracket
  {
    const Entry& A;
    const Entry& B;
    float W;
  };
  VG_ALWAYS_INLINE Bracket Around(double c) const
  {
    // c >= 0 (from Coordinate), so truncation is floor, without the libm call std::floor makes
    // on baseline x86-64: this runs once per ray sample. The conversion goes through a signed
    // integer (one cvttsd2si; c is far below 2^63), not straight to size_t, which baseline
    // x86-64 can only do with a compare-and-branch sequence.
    const std::int64_t i = static_cast<std::int64_t>(c);
    std::size_t e0 = static_cast<std::size_t>(i);
    float w = static_cast<float>(c - static_cast<double>(i));
    if (e0 + 1 >= this->Entries.size())
    {
      // The last entry as the end of the last cell (weight 1), so that e0 + 1 is always a valid
      // entry: the two loads then issue together, without waiting for the weight.
      e0 = this->Entries.size() - 2;
      w = 1.0f;
    }
    return Bracket{ this->Entries[e0], this->Entries[e0 + 1], w };
  }

  std::vector<Entry> Entries = std::vector<Entry>(5);
  double ScalarMin = 0;
  double ScalarMax = 0;
  double IndexPerScalar = 0;
  bool HasBelow = false;
  bool HasAbove = false;
  bool HasAtMin = false;
  bool HasAtMax = false;
};

/**
 * A transfer function to sample: colour and opacity at a scalar, each channel already clamped
 * to [0, 1], not premultiplied. Must be constant outside ConstantOutside (see below).
 */
using TransferFunction = std::function<StraightRGBA(double scalar)>;

/// How BuildTransferTable sizes a table.
struct TableOptions
{
  /// Integer data with at most this many distinct values in its range gets one entry per value.
  double MaximumExactEntries = 65536;
  /// Adaptive tables start with this many cells (entries - 1) and double them …
  std::size_t InitialCells = 4096;
  /// … until the measured error is at most Tolerance …
  double Tolerance = 1e-4;
  /// … or the table has this many cells.
  std::size_t MaximumCells = std::size_t(1) << 20;
};

/// What BuildTransferTable built.
struct TableReport
{
  std::size_t Entries = 0;
  /// One entry per integer of the data range: exact at every value integer data can hold.
  bool ExactPerValue = false;
  /// The largest |table - function| over R, G, B and A at the measuring points (see
  /// BuildTransferTable), the lookup going through Coordinate and Classify as every user does.
  double MaximumError = 0;
  /// MaximumError <= Tolerance (always true for exact tables).
  bool WithinTolerance = true;
  /// Table sizes tried (1 for exact tables).
  int Sizes = 0;
};

/**
 * Samples f into table for data whose finite values lie in dataRange.
 *
 * f must be constant below constantOutside[0] and above constantOutside[1] (a VTK transfer
 * function is: outside its nodes it returns its end value with Clamping on, 0 or black — or its
 * below/above-range colour — with Clamping off).
 *
 * - integerData with at most options.MaximumExactEntries values in dataRange: one entry per
 *   integer over dataRange, exact at every integer (up to the float rounding of the colours).
 *   MaximumError is measured at every entry.
 * - otherwise: entries over the part of dataRange inside constantOutside, and out-of-range
 *   entries f(dataRange[0]) / f(dataRange[1]) for the constant parts, so the jump of a function
 *   with Clamping off is exact; the two end entries hold f just inside the range and the exact
 *   ends get f there (SetAtMinimumEntry / SetAtMaximumEntry), so a jump right at an end node is
 *   exact on both sides too. Starting from options.InitialCells cells, the cell count doubles
 *   (each new size puts an entry on every previous cell midpoint, reusing every evaluation)
 *   until the maximum error — measured at every cell midpoint, at every point of checkPoints
 *   inside the range (the functions' nodes and segment midpoints) and at both ends of the data
 *   range — is at most options.Tolerance, or the table has options.MaximumCells cells. For a
 *   piecewise-linear function the measured error is the true maximum (the interpolation error
 *   is linear between nodes and cell ends); for curved segments it is the error where it
 *   peaks, at cell midpoints. A discontinuity inside the range (sharpness 1, duplicate nodes,
 *   colour and opacity functions with different node ranges and Clamping off) cannot be
 *   resolved by any resolution: the table then reaches MaximumCells and MaximumError says how
 *   large the error around it is.
 */
TableReport BuildTransferTable(TransferTable& table, const TransferFunction& f,
  const double dataRange[2], bool integerData, const double constantOutside[2],
  const std::vector<double>& checkPoints, const TableOptions& options);

} // namespace vg

#endif
