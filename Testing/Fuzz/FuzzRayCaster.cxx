// libFuzzer target: the ray-casting kernel (vg::RayCaster, vg::RGBARayCaster) on a random small
// volume, transfer table, settings, placement and camera. Guards against non-finite or
// out-of-range pixels, premultiplied colour above alpha, unbounded work, and space leaping
// (blocks, tile entry distances, row spans, extremum seeds) changing a pixel: the mapper's tile
// loop and a plain loop over every pixel must give the same image.
#include "vgBlockGrid.h"
#include "vgFuzzInput.h"
#include "vgFuzzScene.h"
#include "vgRayCaster.h"
#include "vgTileEntry.h"
#include "vgWorkBounds.h"

#include <cstdio>

namespace
{

constexpr int TileSize = 16;

struct Frame
{
  vg::RayCastSettings Settings;
  vg::RayCastGeometry Geometry;
  glm::dmat4 IndexToWorld{ 1.0 };
  std::int64_t Dims[3] = { 1, 1, 1 };
  int Width = 1, Height = 1;
  vg::CameraParameters Camera;
};

/// The mapper's tile loop (vtkVGRayCastMapper's TileCaster) when `leap`, else every pixel cast
/// alone and unseeded. Returns the largest sample count of one ray.
template <typename Caster>
std::int64_t Render(const Caster& caster, const Frame& f, const vg::BlockGrid* blocks, bool leap,
  std::vector<float>& image)
{
  const vg::RayGenerator rays = vg::RayGenerator::FromCamera(f.Camera, f.Width, f.Height);
  std::vector<double> tileStart;
  std::vector<int> rowFirst, rowLast;
  const int tilesX = (f.Width + TileSize - 1) / TileSize;
  const int tilesY = (f.Height + TileSize - 1) / TileSize;
  if (leap && blocks && f.Settings.Mode == vg::BlendMode::Composite && f.Settings.FrontToBack)
  {
    vg::TileEntryDistances(rays, f.IndexToWorld, *blocks, TileSize, tileStart);
  }
  if (leap)
  {
    vg::BoxRowSpans(rays, f.IndexToWorld, f.Geometry.BoxMin, f.Geometry.BoxMax, rowFirst, rowLast);
  }
  image.assign(static_cast<std::size_t>(4 * f.Width * f.Height), -1.0f);
  std::int64_t worst = 0;
  vg::RayScratch scratch;
  const vg::Vec3 none(std::numeric_limits<double>::quiet_NaN());
  for (int tile = 0; tile < tilesX * tilesY; ++tile)
  {
    const int x0 = (tile % tilesX) * TileSize, y0 = (tile / tilesX) * TileSize;
    const double start = tileStart.empty() ? -std::numeric_limits<double>::infinity()
                                           : tileStart[static_cast<std::size_t>(tile)];
    vg::Vec3 above[TileSize];
    std::fill(above, above + TileSize, none);
    for (int j = y0; j < std::min(y0 + TileSize, f.Height); ++j)
    {
      scratch.Seed[0] = none;
      const int first = rowFirst.empty() ? 0 : rowFirst[static_cast<std::size_t>(j)];
      const int last = rowLast.empty() ? f.Width - 1 : rowLast[static_cast<std::size_t>(j)];
      for (int i = x0; i < std::min(x0 + TileSize, f.Width); ++i)
      {
        float* out = image.data() + 4 * (static_cast<std::size_t>(j) * f.Width + i);
        if (start == std::numeric_limits<double>::infinity() || i < first || i > last)
        {
          std::fill(out, out + 4, 0.0f);
          scratch.Seed[0] = above[i - x0] = none;
          continue;
        }
        if (leap)
        {
          scratch.Seed[1] = above[i - x0];
        }
        else
        {
          scratch.Seed[0] = scratch.Seed[1] = none;
        }
        vg::Interval clip;
        const vg::Ray ray = rays.PixelRay(i, j, &clip);
        std::int64_t samples = 0;
        const vg::RGBA pixel = caster.Cast(ray, clip, samples, scratch, leap ? start : -INFINITY);
        worst = std::max(worst, samples);
        scratch.Seed[0] =
          std::isnan(scratch.HitT) ? none : ray.Origin + scratch.HitT * ray.Direction;
        above[i - x0] = scratch.Seed[0];
        out[0] = pixel.R;
        out[1] = pixel.G;
        out[2] = pixel.B;
        out[3] = pixel.A;
      }
    }
  }
  return worst;
}

/// The RGBA kernel takes no entry distance.
template <typename T>
struct RGBAAdapter
{
  const vg::RGBARayCaster<T>& Caster;
  vg::RGBA Cast(const vg::Ray& ray, const vg::Interval& clip, std::int64_t& samples,
    vg::RayScratch& scratch, double) const
  {
    return this->Caster.Cast(ray, clip, samples, scratch);
  }
};

/// Samples a ray may take: the lattice bounded by vg::MaxSamplesPerRay, the extremum
/// refinement's 2 per level; the iso-surface search also takes 4 more on every step it searches
/// again at quarter steps (where an iso value lies in both ends' cell ranges without a sign
/// change: at a step far below a voxel, every step of such a cell).
constexpr std::int64_t SampleBound = 2 * vg::MaxSamplesPerRay + 4096;
constexpr std::int64_t IsoSampleBound = 5 * (vg::MaxSamplesPerRay + 1) + 4096;

void Compare(const std::vector<float>& a, const std::vector<float>& b)
{
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    if (!(std::fabs(a[k] - b[k]) <= 1e-5f))
    {
      std::fprintf(stderr, "vgfuzz: pixel %zu channel %zu: leaping %g, plain %g\n", k / 4, k % 4,
        double(a[k]), double(b[k]));
      VGFUZZ_CHECK(!"space leaping changes no pixel");
    }
  }
}

template <typename T>
void RunScalar(vgfuzz::Input& in, Frame& f)
{
  std::vector<T> data;
  double range[2];
  vg::TransferTable table;
  vgfuzz::DecodeClassifiedVolume(in, f.Dims, 1, 0, data, range, table);
  vg::RayCastSettings& s = f.Settings;
  s.ScalarRange[0] = range[0];
  s.ScalarRange[1] = range[1];
  s.ClassifyBeforeInterpolation = in.Bool();
  s.ExactExtremum = in.Bool();
  s.ExtremumRefinement = static_cast<int>(in.Int(0, 16));
  s.AverageRange[0] =
    in.Bool() ? -INFINITY : range[0] + in.Maybe(-0.5, 1.5) * (range[1] - range[0]);
  s.AverageRange[1] = in.Bool() ? INFINITY : range[0] + in.Maybe(-0.5, 1.5) * (range[1] - range[0]);
  if (s.Mode == vg::BlendMode::Isosurface)
  {
    const int count = static_cast<int>(in.Int(0, 4));
    for (int k = 0; k < count; ++k)
    {
      const double v = range[0] + in.Maybe(-0.2, 1.2) * (range[1] - range[0]);
      if (std::isfinite(v))
      {
        s.IsoValues.push_back(v); // the mapper drops non-finite iso values
      }
    }
    std::sort(s.IsoValues.begin(), s.IsoValues.end());
    s.IsoValues.erase(std::unique(s.IsoValues.begin(), s.IsoValues.end()), s.IsoValues.end());
  }
  const bool composite = s.Mode == vg::BlendMode::Composite || s.Mode == vg::BlendMode::Isosurface;
  vg::TransferTable gradientTable;
  if (composite && in.Bool())
  {
    // Shading with vtkProperty's clamped coefficients and up to 3 lights (negative intensity
    // allowed, as vtkLight allows it).
    vg::ShadingSettings& shading = s.Shading;
    shading.Enabled = true;
    shading.Ambient = in.Unit();
    shading.Diffuse = in.Unit();
    shading.Specular = in.Unit();
    shading.SpecularPower = in.Range(0, 128);
    const int lights = static_cast<int>(in.Int(0, 3));
    for (int l = 0; l < lights; ++l)
    {
      vg::ShadingLight light;
      const vg::Vec3 d = vgfuzz::InOrder3([&] { return in.Range(-1, 1); });
      light.ToLight = glm::length(d) > 1e-3 ? glm::normalize(d) : vg::Vec3(0, 0, 1);
      const double intensity = in.Range(-1, 2);
      light.Diffuse = intensity * vgfuzz::InOrder3([&] { return in.Unit(); });
      light.Specular = intensity * vgfuzz::InOrder3([&] { return in.Unit(); });
      shading.Lights.push_back(light);
    }
    double smallest = INFINITY;
    for (int a = 0; a < 3; ++a)
    {
      smallest = std::min(smallest, glm::length(vg::Vec3(f.IndexToWorld[a])));
    }
    shading.TinyGradient = 1e-6 * std::max(range[1] - range[0], 0.0) / smallest;
    if (in.Bool())
    {
      shading.BuildSpecularTable(static_cast<std::size_t>(in.Int(2, 4096)));
    }
  }
  s.Shading.IndexGradientToWorld = glm::transpose(f.Geometry.WorldToIndexLinear);
  if (composite && in.Int(0, 3) == 0)
  {
    const double gradientRange[2] = { 0, in.Magnitude(-3, 6, false) };
    const vgfuzz::PiecewiseFunction g = vgfuzz::DecodeFunction(in, gradientRange);
    vgfuzz::BuildTable(in, g, gradientRange, false, gradientTable);
    s.GradientOpacity.Enabled = true;
    s.GradientOpacity.Table = &gradientTable;
  }
  table.SetStep(s.SampleDistance / s.UnitDistance, s.ExactOpacity);

  vg::BlockGrid blocks;
  blocks.Resize(f.Dims);
  blocks.Build(data.data(), 0, blocks.GetDims()[2]);
  blocks.Classify(table);
  const vg::VolumeSampler<T> volume(data.data(), f.Dims);

  vg::RayCastSettings plainSettings = s;
  plainSettings.SpaceLeaping = false;
  const vg::RayCaster<T> leaping(volume, table, &blocks, s, f.Geometry);
  const vg::RayCaster<T> plain(volume, table, nullptr, plainSettings, f.Geometry);
  std::vector<float> a, b;
  const std::int64_t worst = Render(leaping, f, &blocks, true, a);
  const std::int64_t bound = s.Mode == vg::BlendMode::Isosurface ? IsoSampleBound : SampleBound;
  VGFUZZ_CHECK(Render(plain, f, nullptr, false, b) <= bound);
  VGFUZZ_CHECK(worst <= bound);
  vgfuzz::CheckPremultipliedImage(a.data(), a.size() / 4);
  vgfuzz::CheckPremultipliedImage(b.data(), b.size() / 4);
  Compare(a, b);
}

template <typename T>
void RunRGBA(vgfuzz::Input& in, Frame& f)
{
  std::vector<T> data;
  double range[2];
  vg::TransferTable table;
  vgfuzz::DecodeClassifiedVolume(in, f.Dims, 4, 3, data, range, table);
  f.Settings.Mode = vg::BlendMode::Composite;
  table.SetStep(f.Settings.SampleDistance / f.Settings.UnitDistance, f.Settings.ExactOpacity);
  const vg::RGBARayCaster<T> caster(data.data(), f.Dims, table,
    std::is_same<T, unsigned char>::value ? 1.0 / 255.0 : 1.0, f.Settings, f.Geometry);
  std::vector<float> a, b;
  VGFUZZ_CHECK(Render(RGBAAdapter<T>{ caster }, f, nullptr, true, a) <= SampleBound);
  Render(RGBAAdapter<T>{ caster }, f, nullptr, false, b);
  vgfuzz::CheckPremultipliedImage(a.data(), a.size() / 4);
  Compare(a, b);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size)
{
  vgfuzz::Input in(bytes, size);
  Frame f;
  const int type = static_cast<int>(in.Int(0, 7));
  for (int a = 0; a < 3; ++a)
  {
    f.Dims[a] = in.Int(1, 16);
  }
  if (!vgfuzz::DecodePlacement(in, f.IndexToWorld))
  {
    return 0; // the mappers refuse a singular placement
  }
  f.Geometry.WorldToIndex = glm::inverse(f.IndexToWorld);
  f.Geometry.WorldToIndexLinear = glm::dmat3(f.Geometry.WorldToIndex);
  f.Geometry.BoxMax = vg::Vec3(f.Dims[0] - 1, f.Dims[1] - 1, f.Dims[2] - 1);
  if (in.Int(0, 3) == 0)
  {
    // Cropping: a sub-box (the mapper's single-region case) or the 27-region flags.
    double planes[6];
    for (int a = 0; a < 3; ++a)
    {
      planes[2 * a] = in.Range(-2, double(f.Dims[a]) + 1);
      planes[2 * a + 1] = in.Range(-2, double(f.Dims[a]) + 1);
    }
    if (in.Bool())
    {
      for (int a = 0; a < 3; ++a)
      {
        f.Geometry.BoxMin[a] = std::max(planes[2 * a], 0.0);
        f.Geometry.BoxMax[a] = std::min(planes[2 * a + 1], double(f.Dims[a] - 1));
      }
    }
    else
    {
      f.Geometry.CropRegions = true;
      std::copy(planes, planes + 6, f.Geometry.CropPlanes);
      f.Geometry.CropFlags = static_cast<int>(in.Int(0, (1 << 27) - 1));
    }
  }
  const int planes = static_cast<int>(in.Int(0, 2));
  const vg::Vec3 centre(f.IndexToWorld * glm::dvec4(0.5 * f.Geometry.BoxMax, 1.0));
  for (int p = 0; p < planes; ++p)
  {
    const vg::Vec3 n = vgfuzz::InOrder3([&] { return in.Range(-1, 1); });
    const vg::Vec3 origin = centre + in.Range(-1, 1) * n * 10.0;
    f.Geometry.ClipPlanes.emplace_back(n, -glm::dot(n, origin));
  }
  f.Camera = vgfuzz::DecodeCamera(in, f.IndexToWorld, f.Dims);

  vg::RayCastSettings& s = f.Settings;
  s.Mode = static_cast<vg::BlendMode>(in.Int(0, 5));
  s.Linear = in.Bool();
  s.FrontToBack = in.Int(0, 3) != 0;
  s.TerminationOpacity = in.Bool() ? 1.0 : in.Unit();
  s.ExactOpacity = in.Bool();
  s.SpaceLeaping = true;
  // Down to denormal unit distances: 1 / u overflows below about 5.6e-309.
  s.UnitDistance = in.Int(0, 7) == 0 ? in.Magnitude(-311, -290, false) : in.Magnitude(-3, 3, false);
  // The mapper's sample distance: the setting (0: half the smallest voxel edge), raised to the
  // bound on samples per ray. A very small one costs up to 2^16 samples a ray, so that case
  // gets a tiny image.
  const double chord = vg::LongestChord(f.IndexToWorld, f.Dims);
  const bool tiny = in.Int(0, 15) == 0;
  double ds = tiny ? in.Magnitude(-300, 0, false) * chord : chord / double(in.Int(1, 2048));
  if (!(ds > 0))
  {
    double smallest = INFINITY;
    for (int a = 0; a < 3; ++a)
    {
      if (f.Dims[a] > 1)
      {
        smallest = std::min(smallest, glm::length(vg::Vec3(f.IndexToWorld[a])));
      }
    }
    ds = std::isfinite(smallest) ? 0.5 * smallest : 1.0;
  }
  s.SampleDistance = std::max(ds, vg::LeastStep(chord, vg::MaxSamplesPerRay));
  f.Width = static_cast<int>(tiny ? in.Int(1, 3) : in.Int(1, 24));
  f.Height = static_cast<int>(tiny ? in.Int(1, 3) : in.Int(1, 24));

  switch (type)
  {
    case 0:
      RunScalar<unsigned char>(in, f);
      break;
    case 1:
      RunScalar<short>(in, f);
      break;
    case 2:
      RunScalar<unsigned short>(in, f);
      break;
    case 3:
      RunScalar<int>(in, f);
      break;
    case 4:
      RunScalar<float>(in, f);
      break;
    case 5:
      RunScalar<double>(in, f);
      break;
    case 6:
      RunRGBA<unsigned char>(in, f);
      break;
    default:
      RunRGBA<float>(in, f);
      break;
  }
  return 0;
}
