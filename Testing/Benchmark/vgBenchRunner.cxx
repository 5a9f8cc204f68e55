#include "vgBenchRunner.h"

#include "vgBenchMeasure.h"
#include "vgBenchReference.h"
#include "vgExampleUtilities.h" // BenchCamera, Capture, TimeFrames
#include "vgVTKMappers.h"       // FixSampleDistance

#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkSmartPointer.h"
#include "vtkVGRayCastMapper.h"
#include "vtkVGReferenceMapper.h"
#include "vtkVGSplatMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vgbench
{
Bench::Bench(const Options& options, Results& results)
  : Opt(options)
  , Out(results)
{
  this->Renderer->SetBackground(0, 0, 0);
  this->Window->SetSize(options.Size, options.Size);
  this->Window->SetMultiSamples(0);
  this->Window->OffScreenRenderingOn();
  this->Window->AddRenderer(this->Renderer);
}

void Bench::Run(const Scene& scene, bool parallel)
{
  const std::string projection = parallel ? "ortho" : "persp";
  const int size = this->Opt.Size;
  std::printf("\n== %s, %s, %dx%d\n", scene.Name.c_str(), projection.c_str(), size, size);
  vtkNew<vtkVolume> volume;
  auto property = MakeProperty(scene, scene.Linear);
  volume->SetProperty(property);
  this->Renderer->RemoveAllViewProps();
  this->Renderer->AddVolume(volume);

  ReferenceImages references(
    scene, projection, size, this->Renderer, volume, property, this->Opt.ReferenceCache);
  references.Mount();
  vgexample::BenchCamera(this->Renderer, volume, parallel);
  Sweep sweep{ scene, projection, volume, property, references };
  this->Floor(sweep);
  this->RunCaster(sweep);
  if (scene.Splat && scene.Blend == vtkVolumeMapper::COMPOSITE_BLEND)
  {
    this->RunSplatter(sweep);
  }
  // VTK's mappers, same property and camera, sample distances matching ours.
  if (this->Opt.Fixed && scene.Blend != vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    this->RunVTKMapper<vtkFixedPointVolumeRayCastMapper>(sweep, "vtkFixedPointVolumeRayCastMapper");
  }
  if (this->Opt.GPU)
  {
    this->RunVTKMapper<vtkGPUVolumeRayCastMapper>(sweep, "vtkGPUVolumeRayCastMapper");
  }
  if (this->Opt.Paired)
  {
    this->Pair(scene.Name, projection);
  }
  this->Setups.clear();
  this->Renderer->RemoveAllViewProps();
}

void Bench::Floor(Sweep& sweep)
{
  // The 8-bit floor: the rounded reference against the float one.
  const bool linear = sweep.TheScene.Linear;
  this->Metrics->Compare(sweep.References.Float(linear), sweep.References.Bytes(linear));
  this->Out.Floors[{ sweep.TheScene.Name, sweep.Projection }] = this->Metrics->GetPSNR();
  std::printf(
    "8-bit floor (the reference rounded to 8 bits): PSNR %.2f dB\n", this->Metrics->GetPSNR());
}

void Bench::RunCaster(Sweep& sweep)
{
  const Scene& scene = sweep.TheScene;
  const int size = this->Opt.Size;
  const double voxel = SmallestSpacing(scene.Data);
  vtkNew<vtkVGRayCastMapper> ours;
  ours->SetInputData(scene.Data);
  ours->SetBlendMode(scene.Blend);
  const double defaultERT = ours->GetEarlyRayTerminationOpacity();
  double leapingRMSE = -1, noLeapingRMSE = -1;
  for (const CasterConfig& c : CasterConfigs(scene, this->Opt.Smoke))
  {
    Row row = this->NewRow(scene, sweep.Projection, "vtkVGRayCastMapper", c.Label);
    row.SampleVoxels = c.SampleVoxels;
    row.ERT = c.ERT < 0 ? defaultERT : c.ERT;
    row.Opacity = c.Taylor ? "taylor" : "exact";
    row.Classification = c.Pre ? "pre" : "post";
    row.Interpolation = c.Nearest ? "nearest" : (scene.Linear ? "linear" : "nearest");
    row.SpaceLeaping = c.SpaceLeaping;
    if (scene.Blend != vtkVolumeMapper::ISOSURFACE_BLEND)
    {
      const vgceiling::Work work = scene.Blend != vtkVolumeMapper::COMPOSITE_BLEND
        ? vgceiling::Work::Trilinear
        : (scene.Shade ? vgceiling::Work::Shaded : vgceiling::Work::Table);
      row.CeilingWork = vgceiling::Name(work);
    }
    const bool linear = c.Nearest ? false : scene.Linear;
    row.SceneReference = linear == scene.Linear;
    vtkImageData* ref = sweep.References.Float(linear);
    vtkImageData* ref8 = sweep.References.Bytes(linear);
    const double ert = row.ERT;
    // The configuration, as a function: the sweep applies it now, --paired again later.
    vtkSmartPointer<vtkVGRayCastMapper> mapper = ours.GetPointer();
    vtkSmartPointer<vtkVolumeProperty> used = sweep.Property;
    if (linear != scene.Linear)
    {
      used = MakeProperty(scene, linear);
    }
    vtkVolume* v = sweep.Volume;
    this->Apply(
      [mapper, used, v, c, voxel, ert]()
      {
        mapper->SetSampleDistance(c.SampleVoxels * voxel);
        mapper->SetEarlyRayTerminationOpacity(ert);
        mapper->SetOpacityModel(c.Taylor ? vtkVGRayCastMapper::TAYLOR : vtkVGRayCastMapper::EXACT);
        mapper->SetClassifyBeforeInterpolation(c.Pre);
        mapper->SetSpaceLeaping(c.SpaceLeaping);
        mapper->SetExactExtremum(c.ExactExtremum);
        mapper->SetExtremumRefinement(c.Refinement);
        v->SetProperty(used);
        v->SetMapper(mapper);
      });
    Time(row, this->Window, this->Opt.Frames);
    row.Samples = ours->GetLastSampleCount();
    Measure(row, this->Metrics, ref8, vgexample::Capture(this->Window));
    vtkNew<vtkImageData> image;
    ours->RenderToImage(this->Renderer, sweep.Volume, size, size, image);
    MeasureFloat(row, this->Metrics, ref, image);
    if (scene.Blend == vtkVolumeMapper::ISOSURFACE_BLEND)
    {
      this->Metrics->SetVoxelSize(voxel);
      this->Metrics->CompareHits(ref, image, this->Renderer);
      row.IsoMismatch = this->Metrics->GetHitMaskMismatch();
      row.IsoDepthRMS = this->Metrics->GetSameSurfaceDepthRMS();
    }
    if (c.SampleVoxels == 0.5 && c.ERT < 0 && !c.Taylor && !c.Pre && !c.Nearest)
    {
      (c.SpaceLeaping ? leapingRMSE : noLeapingRMSE) = row.FloatRMSE;
    }
    sweep.Volume->SetProperty(sweep.Property);
    this->Print(row);
  }
  if (leapingRMSE >= 0 && noLeapingRMSE >= 0 && leapingRMSE != noLeapingRMSE)
  {
    std::printf(
      "WARNING: space leaping changed the error (%.9g vs %.9g)\n", leapingRMSE, noLeapingRMSE);
    this->Out.LossyLeaping = true;
  }
}

void Bench::RunSplatter(Sweep& sweep)
{
  // The splatter reconstructs with Gaussians, not trilinearly: part of its error against the
  // (trilinear) reference is that difference of reconstruction.
  const Scene& scene = sweep.TheScene;
  const int size = this->Opt.Size;
  vtkNew<vtkVGSplatMapper> splatter;
  splatter->SetInputData(scene.Data);
  splatter->SetBlendMode(scene.Blend);
  for (const SplatConfig& c : SplatConfigs(this->Opt.Smoke))
  {
    Row row = this->NewRow(scene, sweep.Projection, "vtkVGSplatMapper", c.Label);
    row.Interpolation = "gaussian";
    vtkSmartPointer<vtkVGSplatMapper> mapper = splatter.GetPointer();
    vtkSmartPointer<vtkVolumeProperty> used = sweep.Volume->GetProperty();
    vtkVolume* v = sweep.Volume;
    const int mode = c.Mode;
    const double radius = c.Radius;
    this->Apply(
      [mapper, used, v, mode, radius]()
      {
        mapper->SetSplatMode(mode);
        mapper->SetKernelRadius(radius);
        v->SetProperty(used);
        v->SetMapper(mapper);
      });
    Time(row, this->Window, this->Opt.Frames);
    row.Samples = splatter->GetLastSampleCount();
    row.Skipped = splatter->GetLastSkippedSplatCount();
    Measure(
      row, this->Metrics, sweep.References.Bytes(scene.Linear), vgexample::Capture(this->Window));
    vtkNew<vtkImageData> image;
    splatter->RenderToImage(this->Renderer, sweep.Volume, size, size, image);
    MeasureFloat(row, this->Metrics, sweep.References.Float(scene.Linear), image);
    this->Print(row);
  }
}

template <typename MapperT>
void Bench::RunVTKMapper(Sweep& sweep, const char* technique)
{
  const double voxel = SmallestSpacing(sweep.TheScene.Data);
  vtkNew<MapperT> vtkMapper;
  vtkMapper->SetInputData(sweep.TheScene.Data);
  vtkMapper->SetBlendMode(sweep.TheScene.Blend);
  for (double d : SharedDistances(this->Opt.Smoke))
  {
    vtkSmartPointer<MapperT> mapper = vtkMapper.GetPointer();
    vtkSmartPointer<vtkVolumeProperty> property = sweep.Property;
    vtkVolume* v = sweep.Volume;
    this->Apply(
      [mapper, property, v, d, voxel]()
      {
        vgexample::FixSampleDistance(mapper, d * voxel);
        v->SetProperty(property);
        v->SetMapper(mapper);
      });
    this->RunVTK(sweep, technique, d);
  }
}

void Bench::Convergence(const Scene& scene)
{
  const int size = this->Opt.Smoke ? this->Opt.Size : std::min(this->Opt.Size, 256);
  vtkNew<vtkVolume> volume;
  volume->SetProperty(MakeProperty(scene, scene.Linear));
  this->Renderer->RemoveAllViewProps();
  this->Renderer->AddVolume(volume);
  vtkNew<vtkVGReferenceMapper> reference;
  reference->SetInputData(scene.Data);
  volume->SetMapper(reference);
  vgexample::BenchCamera(this->Renderer, volume, false);
  vtkNew<vtkImageData> ref;
  reference->RenderToImage(this->Renderer, volume, size, size, ref);
  vtkNew<vtkVGRayCastMapper> ours;
  ours->SetInputData(scene.Data);
  ours->SetEarlyRayTerminationOpacity(1.0);
  volume->SetMapper(ours);
  const double voxel = SmallestSpacing(scene.Data);
  std::printf(
    "\n== convergence (%s, %dx%d, no early termination)\n", scene.Name.c_str(), size, size);
  for (int taylor = 0; taylor < 2; ++taylor)
  {
    ours->SetOpacityModel(taylor ? vtkVGRayCastMapper::TAYLOR : vtkVGRayCastMapper::EXACT);
    double previous = -1;
    for (double d = 2.0; d >= (this->Opt.Smoke ? 0.5 : 1.0 / 16); d *= 0.5)
    {
      ours->SetSampleDistance(d * voxel);
      vtkNew<vtkImageData> image;
      ours->RenderToImage(this->Renderer, volume, size, size, image);
      this->Metrics->Compare(ref, image);
      const double e = this->Metrics->GetRMSE();
      const double order = previous > 0 && e > 0 ? std::log2(previous / e) : NAN;
      this->Out.ConvergenceRows.push_back(
        { taylor ? "taylor" : "exact", d, e, this->Metrics->GetMaxAbsError(), order });
      std::printf("%-7s sd %-7g RMSE %8.4f/255  max %8.4f/255  order %s\n",
        taylor ? "taylor" : "exact", d, 255 * e, 255 * this->Metrics->GetMaxAbsError(),
        std::isnan(order) ? "-" : Format("%.2f", order).c_str());
      previous = e;
    }
  }
  this->Out.ConvergenceScene = scene.Name;
  this->Renderer->RemoveAllViewProps();
}

Row Bench::NewRow(const Scene& scene, const std::string& projection, const std::string& technique,
  const std::string& config)
{
  Row row;
  row.Scene = scene.Name;
  row.Projection = projection;
  row.Technique = technique;
  row.Config = config;
  this->Out.AddSceneKey(scene.Name, projection);
  return row;
}

void Bench::RunVTK(Sweep& sweep, const char* technique, double sampleVoxels)
{
  Row row =
    this->NewRow(sweep.TheScene, sweep.Projection, technique, "sd " + Format("%g", sampleVoxels));
  row.SampleVoxels = sampleVoxels;
  row.Interpolation = sweep.TheScene.Linear ? "linear" : "nearest";
  Time(row, this->Window, this->Opt.Frames);
  auto image = vgexample::Capture(this->Window);
  Measure(row, this->Metrics, sweep.References.Bytes(sweep.TheScene.Linear), image);
  this->Print(row);
}

void Bench::Apply(const std::function<void()>& setup)
{
  setup();
  if (this->Opt.Paired)
  {
    this->Setups[this->Out.Rows.size()] = setup;
  }
}

void Bench::Print(const Row& r)
{
  std::printf("%-34s %-20s %9.1f ms (min %7.1f)  window RMSE %7.3f/255  max %7.2f/255  PSNR "
              "%5.1f dB  >1: %5.3f  SSIM %.4f  peak +%.0f MB",
    r.Technique.c_str(), r.Config.c_str(), r.MedianMs, r.MinMs, 255 * r.RMSE, 255 * r.MaxAbs,
    r.PSNR, r.Over1, r.SSIM, r.PeakMB);
  if (r.FloatRMSE >= 0)
  {
    std::printf("  float RMSE %7.3f/255 PSNR %5.1f dB", 255 * r.FloatRMSE, r.FloatPSNR);
  }
  if (r.Technique == "vtkVGSplatMapper")
  {
    std::printf("  splats %lld drawn, %lld skipped on opaque pixels", r.Samples, r.Skipped);
  }
  std::printf("\n");
  std::fflush(stdout);
  this->Out.Rows.push_back(r);
}

std::vector<std::size_t> Bench::OursCandidates(const Row& v) const
{
  const std::vector<Row>& rows = this->Out.Rows;
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    if (Results::AsAccurate(rows[i], v))
    {
      candidates.push_back(i);
    }
  }
  auto ms = [&rows](std::size_t i)
  {
    return rows[i].MedianMs;
  };
  std::stable_sort(candidates.begin(), candidates.end(),
    [&ms](std::size_t a, std::size_t b) { return ms(a) < ms(b); });
  std::size_t keep = 0;
  while (keep < candidates.size() && keep < static_cast<std::size_t>(this->Opt.PairedCandidates) &&
    ms(candidates[keep]) <= (1 + this->Opt.PairedSlack) * ms(candidates[0]))
  {
    ++keep;
  }
  candidates.resize(keep);
  return candidates;
}

double Bench::MedianMs()
{
  return 1e3 * Median(vgexample::TimeFrames(this->Window, this->Opt.Frames));
}

void Bench::Pair(const std::string& scene, const std::string& projection)
{
  for (std::size_t i = 0; i < this->Out.Rows.size(); ++i)
  {
    const Row& v = this->Out.Rows[i];
    if (v.Scene != scene || v.Projection != projection || v.Technique.rfind("vtkVG", 0) == 0 ||
      (v.Technique == "vtkGPUVolumeRayCastMapper" && v.MedianMs > this->Opt.PairedLimitMs))
    {
      continue;
    }
    auto vtkSetup = this->Setups.find(i);
    std::vector<std::size_t> candidates;
    for (std::size_t o : this->OursCandidates(v))
    {
      if (this->Setups.count(o))
      {
        candidates.push_back(o);
      }
    }
    if (vtkSetup == this->Setups.end() || candidates.empty())
    {
      continue;
    }
    const std::size_t n = candidates.size();
    std::vector<std::vector<double>> oursMs(n), ratios(n);
    std::vector<double> vtkMs;
    for (int round = 0; round < this->Opt.PairedRounds; ++round)
    {
      for (std::size_t c = 0; c < n; ++c)
      {
        this->Setups.at(candidates[c])();
        oursMs[c].push_back(this->MedianMs());
      }
      vtkSetup->second();
      vtkMs.push_back(this->MedianMs());
      for (std::size_t c = 0; c < n; ++c)
      {
        ratios[c].push_back(oursMs[c].back() / vtkMs.back());
      }
    }
    std::size_t best = 0;
    for (std::size_t c = 1; c < n; ++c)
    {
      best = Median(ratios[c]) < Median(ratios[best]) ? c : best;
    }
    PairedRow p{ i, candidates[best], Median(oursMs[best]), Median(vtkMs), Median(ratios[best]),
      *std::min_element(ratios[best].begin(), ratios[best].end()),
      *std::max_element(ratios[best].begin(), ratios[best].end()), this->Opt.PairedRounds,
      static_cast<int>(n) };
    std::printf("paired: %-32s %-9s vs ours %-24s (best of %d) %8.1f / %8.1f ms, ratio %.2f "
                "(rounds %.2f-%.2f)\n",
      v.Technique.c_str(), v.Config.c_str(), this->Out.Rows[p.Ours].Config.c_str(), p.Candidates,
      p.OursMs, p.VTKMs, p.Ratio, p.RatioLo, p.RatioHi);
    std::fflush(stdout);
    this->Out.Paired.push_back(p);
  }
}
} // namespace vgbench
