// libFuzzer target: the splatter's frame (vg::CollectSplatVoxels, Begin, Project, Sort,
// RenderTile) on a random small volume, table, kernel, mode, blend and camera. Guards against
// non-finite or out-of-range pixels, premultiplied colour above alpha, depths outside [0, 1],
// and unbounded work.
#include "vgFuzzInput.h"
#include "vgFuzzScene.h"
#include "vgSplatter.h"
#include "vgWorkBounds.h"

namespace
{

template <typename T>
void Run(vgfuzz::Input& in, const std::int64_t dims[3])
{
  std::vector<T> data;
  double range[2];
  vg::TransferTable table;
  vgfuzz::DecodeClassifiedVolume(in, dims, 1, 0, data, range, table);

  vg::SplatFrameSettings s;
  if (!vgfuzz::DecodePlacement(in, s.IndexToWorld))
  {
    return;
  }
  std::copy(dims, dims + 3, s.Dims);
  const vg::CameraParameters camera = vgfuzz::DecodeCamera(in, s.IndexToWorld, dims);
  s.Width = static_cast<int>(in.Int(1, 40));
  s.Height = static_cast<int>(in.Int(1, 40));
  s.View = vg::ViewMatrix(camera);
  s.Projection = vg::ProjectionMatrix(camera, double(s.Width) / s.Height);
  s.Perspective = !camera.Parallel;
  s.Mode = static_cast<vg::SplatMode>(in.Int(0, 2));
  s.Blend = static_cast<vg::SplatBlend>(in.Int(0, 3));
  s.TerminationOpacity = in.Bool() ? 1.0 : in.Unit();
  s.LowPassVariance = in.Range(0, 100);
  // Down to denormal unit distances: 1 / u overflows below about 5.6e-309.
  s.UnitDistance = in.Int(0, 7) == 0 ? in.Magnitude(-311, -290, false) : in.Magnitude(-3, 3, false);
  // The setter's range is [0.05, 100] voxels; the bound of 2^16 sheets applies below that.
  s.SheetSpacingVoxels = in.Range(0.05, in.Bool() ? 2 : 100);

  // The setters' ranges: σ in [0.05, 100], R in [0.1, 100] voxels, 2 … 2^20 table entries. A
  // radius far beyond the volume only grows footprints, which the screen clips; keep it small
  // enough that a case stays quick.
  vg::SplatKernel kernel;
  // Read one after the other: a call's arguments are evaluated in an unspecified order.
  const double sigma = in.Range(0.05, in.Bool() ? 3 : 100);
  const double radius = in.Range(0.1, in.Bool() ? 4 : 100);
  const int entries = static_cast<int>(in.Int(2, 4096));
  kernel.Build(sigma, radius, entries);

  const double threshold = in.Bool() ? 0.0 : in.Unit();
  const double keep[2] = { in.Bool() ? -1e308
                                     : range[0] + in.Maybe(-0.2, 1.2) * (range[1] - range[0]),
    in.Bool() ? 1e308 : range[0] + in.Maybe(-0.2, 1.2) * (range[1] - range[0]) };
  std::vector<vg::SplatVoxel> voxels;
  vg::CollectSplatVoxels(
    data.data(), dims, table, threshold, range, s.UnitDistance, keep[0], keep[1], voxels);
  for (const vg::SplatVoxel& v : voxels)
  {
    VGFUZZ_CHECK(v.UnitOpacity > threshold && v.UnitOpacity <= 1.0f);
    VGFUZZ_CHECK(std::isfinite(v.Extinction) && v.Extinction >= 0);
    VGFUZZ_CHECK(std::isfinite(v.XRayWeight) && v.XRayWeight >= 0);
  }

  vg::Splatter splatter;
  splatter.Begin(s, kernel, voxels);
  // In two chunks, as threads would.
  const std::size_t half = voxels.size() / 2;
  splatter.Project(0, half);
  splatter.Project(half, voxels.size());
  splatter.Sort();
  VGFUZZ_CHECK(splatter.GetVisibleCount() <= static_cast<std::int64_t>(voxels.size()));
  const double spacing = splatter.GetSheetSpacingWorld();
  VGFUZZ_CHECK(std::isfinite(spacing) && spacing > 0);
  // The bound on slabs per kernel (vgWorkBounds.h): the kernel's reach in world units, R times
  // the largest stretch of index -> world, fits in vg::MaxSlabsPerSplat sheets (the spectral
  // norm, from the Gram matrix's largest eigenvalue by power iteration, is at most the
  // Frobenius norm the splatter uses).
  {
    const glm::dmat3 m(s.IndexToWorld);
    const glm::dmat3 gram = glm::transpose(m) * m;
    glm::dvec3 v(1.0, 0.7, 0.3);
    double lambda = 0;
    for (int i = 0; i < 64; ++i)
    {
      const glm::dvec3 w = gram * v;
      lambda = glm::length(w);
      if (!(lambda > 0))
      {
        break;
      }
      v = w / lambda;
    }
    const double reach = kernel.GetRadius() * std::sqrt(lambda);
    VGFUZZ_CHECK(!(2 * reach / spacing > (1 + 1e-9) * static_cast<double>(vg::MaxSlabsPerSplat)));
  }
  const std::size_t pixels = static_cast<std::size_t>(s.Width) * s.Height;
  // The mapper clears the image first: additive and average leave untouched pixels alone.
  std::vector<float> rgba(4 * pixels, 0.0f), depth(pixels, 1.0f);
  for (int tile = 0; tile < splatter.GetNumberOfTiles(); ++tile)
  {
    splatter.RenderTile(tile, rgba.data(), depth.data());
  }
  vgfuzz::CheckPremultipliedImage(rgba.data(), pixels);
  for (float d : depth)
  {
    VGFUZZ_CHECK(d >= 0.0f && d <= 1.0f);
  }
  VGFUZZ_CHECK(splatter.GetDrawnCount() <= splatter.GetVisibleCount());
  VGFUZZ_CHECK(splatter.GetFragmentCount() >= 0);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size)
{
  vgfuzz::Input in(bytes, size);
  const int type = static_cast<int>(in.Int(0, 3));
  std::int64_t dims[3];
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = in.Int(1, 16);
  }
  switch (type)
  {
    case 0:
      Run<unsigned char>(in, dims);
      break;
    case 1:
      Run<short>(in, dims);
      break;
    case 2:
      Run<float>(in, dims);
      break;
    default:
      Run<double>(in, dims);
      break;
  }
  return 0;
}
