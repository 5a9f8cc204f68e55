/**
 * @file vgFuzzScene.h
 * @brief What the ray-caster and splatter targets share: a small random volume, its placement
 * in the world, a transfer table over its finite range and a camera, decoded from fuzz bytes.
 */
#ifndef vgFuzzScene_h
#define vgFuzzScene_h

#include "vgFuzzInput.h"
#include "vgRayGeneration.h"
#include "vgTransferTable.h"
#include "vgTypes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

namespace vgfuzz
{

/// Voxels, at most 16 per axis.
template <typename T>
void DecodeVoxels(Input& in, const std::int64_t dims[3], int components, std::vector<T>& data)
{
  const std::size_t n = static_cast<std::size_t>(dims[0] * dims[1] * dims[2] * components);
  data.resize(n);
  // A few value styles: a smooth ramp (so tables and blocks see structure), noise, or both.
  const int style = static_cast<int>(in.Int(0, 2));
  const double lo = std::is_integral<T>::value ? double(std::numeric_limits<T>::lowest()) : -1e6;
  const double hi = std::is_integral<T>::value ? double(std::numeric_limits<T>::max()) : 1e6;
  const double scale = std::is_integral<T>::value ? in.Range(0, 1) : in.Magnitude(-320, 38, false);
  for (std::size_t v = 0; v < n; ++v)
  {
    double x;
    if (style == 0 || (style == 2 && in.Bool()))
    {
      x = scale * (static_cast<double>(v % 97) / 96.0) * (hi - lo) +
        (std::is_integral<T>::value ? lo : 0);
    }
    else
    {
      x = std::is_integral<T>::value ? in.Range(lo, hi) : in.Maybe(-1, 1, 8) * scale;
    }
    if (std::is_integral<T>::value)
    {
      x = std::min(std::max(std::isfinite(x) ? x : 0.0, lo), hi);
    }
    data[v] = static_cast<T>(x);
  }
}

/// The finite range of component `component` of every `components`; {0, 0} when none.
template <typename T>
void FiniteRange(const std::vector<T>& data, int components, int component, double range[2])
{
  range[0] = std::numeric_limits<double>::infinity();
  range[1] = -range[0];
  for (std::size_t v = static_cast<std::size_t>(component); v < data.size(); v += components)
  {
    const double x = static_cast<double>(data[v]);
    if (std::isfinite(x))
    {
      range[0] = std::min(range[0], x);
      range[1] = std::max(range[1], x);
    }
  }
  if (!(range[0] <= range[1]))
  {
    range[0] = range[1] = 0;
  }
}

/// A piecewise-linear transfer function with 1 … 6 nodes, each channel in [0, 1].
struct PiecewiseFunction
{
  std::vector<double> X;
  std::vector<vg::StraightRGBA> Y;

  vg::StraightRGBA operator()(double s) const
  {
    if (s <= this->X.front())
    {
      return this->Y.front();
    }
    for (std::size_t k = 1; k < this->X.size(); ++k)
    {
      if (s < this->X[k])
      {
        const double w = (s - this->X[k - 1]) / (this->X[k] - this->X[k - 1]);
        const vg::StraightRGBA& a = this->Y[k - 1];
        const vg::StraightRGBA& b = this->Y[k];
        // Clamped as vtkVGTransferTable clamps VTK's values, NaN to 0: nodes near ±1e308 make
        // w = inf / inf, which the module's own function wrapper maps to 0 too.
        auto mix = [w](double p, double q)
        {
          const double v = p + w * (q - p);
          return v > 0 ? (v < 1 ? v : 1.0) : 0.0;
        };
        return vg::StraightRGBA{ mix(a.R, b.R), mix(a.G, b.G), mix(a.B, b.B), mix(a.A, b.A) };
      }
    }
    return this->Y.back();
  }
};

/// Nodes over the range grown by up to its width on either side; duplicate positions (steps)
/// allowed, as VTK allows them.
/// Three reads, in order: x, then y, then z. (The arguments of one call are evaluated in an
/// order the compiler picks: GCC and clang read vg::Vec3(in.Unit(), in.Unit(), in.Unit())
/// in opposite orders, so the same bytes decoded to another case in the GCC replay.)
template <class Read>
vg::Vec3 InOrder3(Read read)
{
  const double x = read();
  const double y = read();
  const double z = read();
  return vg::Vec3(x, y, z);
}

inline PiecewiseFunction DecodeFunction(Input& in, const double range[2])
{
  PiecewiseFunction f;
  const int nodes = static_cast<int>(in.Int(1, 6));
  const double width = range[1] - range[0];
  for (int k = 0; k < nodes; ++k)
  {
    double x = range[0] + in.Range(-1, 2) * width;
    if (!std::isfinite(x))
    {
      x = range[0];
    }
    f.X.push_back(x);
    const double opaque = in.Int(0, 3) == 0 ? 0.0 : in.Unit();
    f.Y.push_back(vg::StraightRGBA{ in.Unit(), in.Unit(), in.Unit(), opaque });
  }
  std::sort(f.X.begin(), f.X.end());
  return f;
}

/// Builds `table` from f for data in `range` as vtkVGTransferTable does, with a bounded size.
inline void BuildTable(Input& in, const PiecewiseFunction& f, const double range[2],
  bool integerData, vg::TransferTable& table)
{
  vg::TableOptions options;
  options.MaximumCells = std::size_t(1) << in.Int(2, 14);
  options.InitialCells = std::min(options.MaximumCells, std::size_t(1) << in.Int(1, 12));
  options.MaximumExactEntries = static_cast<double>(in.Int(1, 65536));
  const double outside[2] = { f.X.front(), f.X.back() };
  std::vector<double> checks(f.X);
  vg::BuildTransferTable(table, f, range, integerData, outside, checks, options);
}

/// A volume and its table, decoded in this order: the voxels (DecodeVoxels), the finite range of
/// component `classified` (FiniteRange), a transfer function over it (DecodeFunction) and its
/// table (BuildTable). The corpora are recorded in this order.
template <typename T>
void DecodeClassifiedVolume(Input& in, const std::int64_t dims[3], int components, int classified,
  std::vector<T>& data, double range[2], vg::TransferTable& table)
{
  DecodeVoxels(in, dims, components, data);
  FiniteRange(data, components, classified, range);
  const PiecewiseFunction function = DecodeFunction(in, range);
  BuildTable(in, function, range, std::is_integral<T>::value, table);
}

/// Index → world: origin + direction · diag(spacing), spacings 1e-3 … 1e3 (sometimes negative,
/// sometimes a shear). Returns false for a map the mappers refuse (singular, not finite).
inline bool DecodePlacement(Input& in, glm::dmat4& indexToWorld)
{
  glm::dmat3 linear(1.0);
  const int kind = static_cast<int>(in.Int(0, 3));
  if (kind >= 2)
  {
    // A random direction matrix (rows of random vectors: may be sheared or nearly singular).
    for (int c = 0; c < 3; ++c)
    {
      for (int r = 0; r < 3; ++r)
      {
        linear[c][r] = in.Range(-1, 1) + (c == r ? 1.0 : 0.0);
      }
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    const double spacing = kind == 0 ? 1.0 : in.Magnitude(-3, 3, true);
    linear[a] *= spacing;
  }
  indexToWorld = glm::dmat4(linear);
  for (int a = 0; a < 3; ++a)
  {
    indexToWorld[3][a] = kind == 0 ? 0.0 : in.Range(-100, 100);
  }
  const glm::dmat4 inverse = glm::inverse(indexToWorld);
  const double det = glm::determinant(linear);
  if (!std::isfinite(det) || det == 0)
  {
    return false;
  }
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      if (!std::isfinite(inverse[c][r]))
      {
        return false;
      }
    }
  }
  return true;
}

/// A camera looking at (or from inside, or far from) the box [0, dims-1] placed by indexToWorld.
inline vg::CameraParameters DecodeCamera(
  Input& in, const glm::dmat4& indexToWorld, const std::int64_t dims[3])
{
  const vg::Vec3 centre(
    indexToWorld * glm::dvec4(0.5 * vg::Vec3(dims[0] - 1, dims[1] - 1, dims[2] - 1), 1.0));
  const double size = std::max(
    glm::length(
      vg::Vec3(indexToWorld * glm::dvec4(vg::Vec3(dims[0] - 1, dims[1] - 1, dims[2] - 1), 1.0)) -
      vg::Vec3(indexToWorld[3])),
    1e-3);
  vg::CameraParameters camera;
  vg::Vec3 direction = InOrder3([&] { return in.Range(-1, 1); });
  if (glm::length(direction) < 1e-3)
  {
    direction = vg::Vec3(0, 0, 1);
  }
  direction = glm::normalize(direction);
  const int where = static_cast<int>(in.Int(0, 7));
  const double distance = where == 0 ? in.Range(0, 0.5) * size          // inside
    : where == 1                     ? in.Magnitude(1, 6, false) * size // far
                                     : in.Range(0.6, 4) * size;                             // around
  const double focusX = in.Range(-0.5, 0.5);
  const double focusY = in.Range(-0.5, 0.5);
  camera.FocalPoint = centre + size * vg::Vec3(focusX, focusY, 0);
  camera.Position = camera.FocalPoint + distance * direction;
  if (where == 2)
  {
    camera.Position = camera.FocalPoint; // degenerate: no view direction
  }
  camera.ViewUp = InOrder3([&] { return in.Range(-1, 1); });
  if (in.Int(0, 7) == 0)
  {
    camera.ViewUp = direction; // degenerate: up along the view direction
  }
  camera.ViewAngleDegrees = in.Range(0.5, 170);
  camera.Parallel = in.Bool();
  camera.ParallelScale = in.Magnitude(-2, 1, false) * size;
  camera.NearClip = in.Magnitude(-4, 0, false) * std::max(distance, 1e-6);
  camera.FarClip = camera.NearClip + in.Magnitude(-2, 2, false) * (distance + 2 * size);
  return camera;
}

} // namespace vgfuzz

#endif
