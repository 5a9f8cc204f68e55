// vgBench — speed against error for every technique and VTK's own volume mappers, measured in
// one process and one run (these machines are shared: only figures from the same run compare).
//
// For each scene (volume, transfer function, blend mode, camera; 512 x 512, orthographic and
// perspective) it renders a converged reference with vtkVGReferenceMapper, then sweeps the knobs
// that trade speed for error — sample distance, early termination, opacity model, pre/post
// classification, nearest/trilinear, space leaping — for vtkVGRayCastMapper, and the sample
// distance for vtkFixedPointVolumeRayCastMapper (auto-adjust off) and vtkGPUVolumeRayCastMapper
// (jitter and auto-adjust off). Every configuration is timed in the one window (a warm-up, then
// the median and minimum of N >= 7 frames) and its image compared with the reference the same
// way for every mapper, ours and VTK's: the 8-bit window capture of the last timed frame against
// the reference rounded to 8 bits, which is what a user sees (VTK's own display flaws included).
// For our mappers the float RenderToImage image (what the pipeline hands on) is also compared
// with the float reference, as a second set of columns (float_*); the headline, the plots and
// every ratio at equal error use the window. Per scene, the 8-bit floor is the error of the
// rounded reference itself against the float one.
// Output in the output folder (default out/bench): results.csv, results.md (all rows, the
// headline table, the convergence study), one plot_<scene>.png per scene (time against RMSE,
// Pareto front), convergence.csv.
//
// usage: vgBench [--quick | --smoke] [--out DIR] [--frames N] [--size N] [--no-gpu]
//                [--no-fixed] [--only SUBSTRING] [--skip SUBSTRING] [--ch2 FILE] [--aal FILE]
//        vgBench --report RUN_DIR [--out DIR]   (Markdown and plots again from RUN_DIR's CSVs)
#include "vtkVGImageMetrics.h"
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVGRayCastMapper.h"
#include "vtkVGReferenceMapper.h"
#include "vtkVGSplatMapper.h"

#include "vgExampleUtilities.h"
#include "vgTestCompare.h"
#include "vgTestUtilities.h"

#include "vtkAxis.h"
#include "vtkCamera.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkColorTransferFunction.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkContourValues.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPen.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlot.h"
#include "vtkPlotPoints.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <thread>
#include <vector>

namespace
{
// ---------------------------------------------------------------------------------------------
// Memory: Linux keeps the peak resident set (VmHWM); writing 5 to clear_refs resets it, so the
// peak of one configuration's frames can be read on its own.
double ReadStatusMB(const char* key)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind(key, 0) == 0)
    {
      return std::atof(line.c_str() + std::strlen(key)) / 1024.0;
    }
  }
  return 0;
}
void ResetPeakMemory()
{
  std::ofstream("/proc/self/clear_refs") << "5";
}

// ---------------------------------------------------------------------------------------------
struct Options
{
  bool Quick = false, Smoke = false, GPU = true, Fixed = true;
  int Frames = 7, Size = 512;
  /// --reference-cache DIR: reuse reference images saved there by an earlier run (keyed by
  /// scene name, projection, reconstruction and size; for iterating on one technique, stale if
  /// a scene or the reference integrator changes) and save the ones computed.
  std::string ReferenceCache;
  /// --projection ortho|persp: run only that projection (both by default).
  std::string Projection;
  /// --paired: after each scene, time every fixed-point configuration (and every GPU one under
  /// PairedLimitMs) again against the configurations of ours at equal or lower error, in
  /// PairedRounds alternating rounds (ours, VTK, ours, VTK, ...), so that both see the machine
  /// in the same state; the sweep itself times all of ours first and VTK's mappers minutes later.
  /// Ours are the fastest such configuration in the sweep and up to PairedCandidates - 1 others
  /// within PairedSlack of its sweep time (the sweep's order is as noisy as its times: a
  /// configuration with 10 % fewer samples and the same error can time 20 % slower there); each
  /// is timed in every round, and the one with the lowest median ratio is reported.
  bool Paired = false;
  int PairedRounds = 3;
  int PairedCandidates = 3;
  double PairedSlack = 0.25;
  double PairedLimitMs = 500;
  std::string Out = "out/bench", Only, Skip, Report, Ch2 = "/usr/share/mricron/templates/ch2.nii.gz",
              AAL = "/usr/share/mricron/templates/aal.nii.gz";
};

/// A transfer function as (x, r, g, b, opacity) nodes.
struct Node
{
  double X, R, G, B, A;
};

struct Scene
{
  std::string Name;
  vtkImageData* Data = nullptr;
  std::vector<Node> Nodes;
  double UnitDistance = 1;
  bool Linear = true, Shade = false;
  int Blend = vtkVolumeMapper::COMPOSITE_BLEND;
  double Iso = 0;
  bool NearestSweep = false; // also sweep nearest reconstruction (against a nearest reference)
  bool Splat = false;        // also measure the splatter's modes
};

struct Row
{
  std::string Scene, Projection, Technique, Config;
  double SampleVoxels = 0, ERT = 0;
  std::string Opacity = "exact", Classification = "post", Interpolation = "linear";
  bool SpaceLeaping = true;
  double MedianMs = 0, MinMs = 0;
  int Frames = 0;
  double RMSE = 0, PSNR = 0, MaxAbs = 0, Over1 = 0, Over4 = 0, SSIM = 0; // the window's
  double FloatRMSE = -1, FloatPSNR = -1, FloatMaxAbs = -1; // RenderToImage's (ours; else -1)
  double IsoMismatch = -1, IsoDepthRMS = -1;
  double PeakMB = 0;
  long long Samples = 0;
  long long Skipped = 0; // splats skipped on already-opaque pixels
  /// False for a row measured against another reconstruction's reference than the scene's
  /// (ours with nearest interpolation in a trilinear scene): its error says how close it is
  /// to that reference, not to the scene's, so it is listed but never compared.
  bool SceneReference = true;
  /// FNV-1a 64 of the window capture's bytes and, for ours, of RenderToImage's floats: equal
  /// digests across two builds mean bit-identical images (a refactoring's proof).
  std::string WindowDigest = "-", FloatDigest = "-";
};

/// FNV-1a 64-bit hash of the point scalars' bytes, in hex (not cryptographic: it only tells two
/// runs' images apart).
std::string Digest(vtkImageData* image)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    return "-";
  }
  const auto* bytes = static_cast<const unsigned char*>(scalars->GetVoidPointer(0));
  const std::size_t n = static_cast<std::size_t>(scalars->GetNumberOfValues()) *
    static_cast<std::size_t>(scalars->GetDataTypeSize());
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < n; ++i)
  {
    h = (h ^ bytes[i]) * 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(h));
  return text;
}

vtkSmartPointer<vtkVolumeProperty> MakeProperty(const Scene& scene, bool linear)
{
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  for (const Node& n : scene.Nodes)
  {
    color->AddRGBPoint(n.X, n.R, n.G, n.B);
    opacity->AddPoint(n.X, n.A);
  }
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(scene.UnitDistance);
  property->SetInterpolationType(linear ? VTK_LINEAR_INTERPOLATION : VTK_NEAREST_INTERPOLATION);
  property->SetShade(scene.Shade);
  property->SetAmbient(0.2);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.3);
  property->SetSpecularPower(20);
  if (scene.Blend == vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    property->GetIsoSurfaceValues()->SetValue(0, scene.Iso);
  }
  return property;
}

void PlaceCamera(vtkRenderer* ren, vtkVolume* volume, bool parallel)
{
  double b[6];
  volume->GetBounds(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double extent = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  vtkCamera* camera = ren->GetActiveCamera();
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0], c[1] + 4.2 * extent, c[2]);
  camera->SetViewUp(0, 0, 1);
  camera->Azimuth(30);
  camera->Elevation(10);
  camera->OrthogonalizeViewUp();
  camera->SetViewAngle(20);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(0.78 * extent);
  ren->ResetCameraClippingRange();
}

/// name with every character but letters and digits replaced by '_' (for file names).
std::string FileKey(std::string name)
{
  std::replace_if(
    name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); },
    '_');
  return name;
}

double SmallestSpacing(vtkImageData* image)
{
  const double* s = image->GetSpacing();
  return std::min({ std::abs(s[0]), std::abs(s[1]), std::abs(s[2]) });
}

/// The median of x (the upper one of an even count; the bench's counts are odd).
double Median(std::vector<double> x)
{
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}

std::string Format(const char* format, double v)
{
  char text[64];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}

/// The window's error: `image` (an 8-bit capture) against the 8-bit reference.
void Measure(Row& row, vtkVGImageMetrics* metrics, vtkImageData* reference, vtkImageData* image)
{
  metrics->Compare(reference, image);
  row.RMSE = metrics->GetRMSE();
  row.PSNR = metrics->GetPSNR();
  row.MaxAbs = metrics->GetMaxAbsError();
  row.Over1 = metrics->GetFractionOver1();
  row.Over4 = metrics->GetFractionOver4();
  row.SSIM = metrics->GetSSIM();
  row.WindowDigest = Digest(image);
}

/// The float error of our RenderToImage `image` against the float reference.
void MeasureFloat(
  Row& row, vtkVGImageMetrics* metrics, vtkImageData* reference, vtkImageData* image)
{
  metrics->Compare(reference, image);
  row.FloatRMSE = metrics->GetRMSE();
  row.FloatPSNR = metrics->GetPSNR();
  row.FloatMaxAbs = metrics->GetMaxAbsError();
  row.FloatDigest = Digest(image);
}

/// One configuration of our ray caster.
struct CasterConfig
{
  std::string Label;
  double SampleVoxels = 0.5;
  double ERT = -1; ///< early termination; -1: the mapper's default
  bool Taylor = false, Pre = false, Nearest = false, SpaceLeaping = true;
  bool ExactExtremum = false; ///< MIP / MinIP: the exact search (the sample distance is unused)
  int Refinement = 0;         ///< MIP / MinIP: halvings of the step about the extreme sample
};

class Bench
{
public:
  explicit Bench(const Options& options)
    : Opt(options)
  {
    this->Renderer->SetBackground(0, 0, 0);
    this->Window->SetSize(options.Size, options.Size);
    this->Window->SetMultiSamples(0);
    this->Window->OffScreenRenderingOn();
    this->Window->AddRenderer(this->Renderer);
  }

  void Run(const Scene& scene, bool parallel)
  {
    const std::string projection = parallel ? "ortho" : "persp";
    const int size = this->Opt.Size;
    std::printf("\n== %s, %s, %dx%d\n", scene.Name.c_str(), projection.c_str(), size, size);
    vtkNew<vtkVolume> volume;
    auto property = MakeProperty(scene, scene.Linear);
    volume->SetProperty(property);
    this->Renderer->RemoveAllViewProps();
    this->Renderer->AddVolume(volume);

    // The reference, once per reconstruction.
    vtkNew<vtkVGReferenceMapper> reference;
    reference->SetInputData(scene.Data);
    reference->SetBlendMode(scene.Blend);
    volume->SetMapper(reference);
    PlaceCamera(this->Renderer, volume, parallel);
    std::map<bool, vtkSmartPointer<vtkImageData>> references;
    auto referenceFor = [&](bool linear) -> vtkImageData*
    {
      auto& image = references[linear];
      std::string cached;
      if (!image && !this->Opt.ReferenceCache.empty())
      {
        cached = this->Opt.ReferenceCache + "/" +
          FileKey(scene.Name + "_" + projection + (linear ? "_trilinear_" : "_nearest_") +
            std::to_string(size)) +
          ".vti";
        struct stat info;
        if (stat(cached.c_str(), &info) == 0)
        {
          vtkNew<vtkXMLImageDataReader> in;
          in->SetFileName(cached.c_str());
          in->Update();
          if (in->GetOutput()->GetPointData()->GetScalars() &&
            in->GetOutput()->GetDimensions()[0] == size)
          {
            image = vtkSmartPointer<vtkImageData>::New();
            image->DeepCopy(in->GetOutput());
            std::printf(
              "reference (%s): read from %s\n", linear ? "trilinear" : "nearest", cached.c_str());
          }
        }
      }
      if (!image)
      {
        image = vtkSmartPointer<vtkImageData>::New();
        volume->SetProperty(MakeProperty(scene, linear));
        volume->SetMapper(reference);
        reference->RenderToImage(this->Renderer, volume, size, size, image);
        std::printf("reference (%s): %.1f s, %lld samples, %lld unconverged pixels, up to %d "
                    "halvings\n",
          linear ? "trilinear" : "nearest", reference->GetLastRenderTimeInSeconds(),
          static_cast<long long>(reference->GetLastSampleCount()),
          static_cast<long long>(reference->GetLastUnconvergedPixelCount()),
          reference->GetLastMaxRefinementsUsed());
        volume->SetProperty(property);
        if (!cached.empty())
        {
          vtkNew<vtkXMLImageDataWriter> out;
          out->SetFileName(cached.c_str());
          out->SetInputData(image);
          // Inline binary: Debian 12's expat cannot parse VTK's appended raw section.
          out->SetDataModeToBinary();
          out->Write();
        }
      }
      return image;
    };
    vtkImageData* linearReference = referenceFor(scene.Linear);
    std::map<bool, vtkSmartPointer<vtkImageData>> references8;
    auto reference8For = [&](bool linear) -> vtkImageData*
    {
      auto& image = references8[linear];
      if (!image)
      {
        image = vgtest::ToRGB8(referenceFor(linear));
      }
      return image;
    };
    vtkImageData* reference8 = reference8For(scene.Linear);
    // The 8-bit floor: the rounded reference against the float one.
    this->Metrics->Compare(linearReference, reference8);
    this->Floors[{ scene.Name, projection }] = this->Metrics->GetPSNR();
    std::printf(
      "8-bit floor (the reference rounded to 8 bits): PSNR %.2f dB\n", this->Metrics->GetPSNR());

    const double voxel = SmallestSpacing(scene.Data);
    const bool composite = scene.Blend == vtkVolumeMapper::COMPOSITE_BLEND;
    std::vector<CasterConfig> configs;
    const std::vector<double> distances = this->Opt.Smoke
      ? std::vector<double>{ 1.0, 0.5 }
      : std::vector<double>{ 2.0, 1.0, 0.5, 0.25, 0.125 };
    // Ours also at 4, 3, 2.5, 2.25, 1.75 and 1.5 voxels: its midpoint rule and exact opacity
    // keep the error of a coarse step low, and the comparison is at equal error, not at equal
    // step, so the steps between VTK's find the fastest of ours that reaches each VTK error.
    // (On ch2 bone the fixed-point mapper's error at 2 voxels falls between ours at 2 and at
    // 2.5, and at 1 voxel between ours at 1.5 and 2: without 2.25 and 1.75 the pairing would
    // have to take the next finer step of ours, and its cost, for an error it does not need.)
    if (!this->Opt.Smoke)
    {
      for (const double d : { 4.0, 3.0, 2.5, 2.25, 1.75, 1.5 })
      {
        configs.push_back(CasterConfig{ "sd " + Format("%g", d), d });
      }
    }
    for (double d : distances)
    {
      configs.push_back(CasterConfig{ "sd " + Format("%g", d), d });
    }
    if (composite && !this->Opt.Smoke)
    {
      configs.push_back(CasterConfig{ "sd 1 taylor", 1.0, -1, true });
      configs.push_back(CasterConfig{ "sd 0.5 taylor", 0.5, -1, true });
      // The previous default termination (0.99), which drops up to 1 % of a pixel's intensity.
      configs.push_back(CasterConfig{ "sd 2 ert 0.99", 2.0, 0.99 });
      configs.push_back(CasterConfig{ "sd 1 ert 0.99", 1.0, 0.99 });
      configs.push_back(CasterConfig{ "sd 0.5 ert 0.99", 0.5, 0.99 });
      configs.push_back(CasterConfig{ "sd 2 ert 0.997", 2.0, 0.997 });
      configs.push_back(CasterConfig{ "sd 1 ert 0.997", 1.0, 0.997 });
      configs.push_back(CasterConfig{ "sd 1 ert 1", 1.0, 1.0 });
      configs.push_back(CasterConfig{ "sd 0.5 ert 1", 0.5, 1.0 });
      configs.push_back(CasterConfig{ "sd 0.25 ert 1", 0.25, 1.0 });
      configs.push_back(CasterConfig{ "sd 0.5 ert 0.95", 0.5, 0.95 });
      configs.push_back(CasterConfig{ "sd 1 ert 0.95", 1.0, 0.95 });
      configs.push_back(CasterConfig{ "sd 2 ert 0.95", 2.0, 0.95 });
      configs.push_back(CasterConfig{ "sd 0.5 pre", 0.5, -1, false, true });
    }
    configs.push_back(CasterConfig{ "sd 0.5 no leaping", 0.5, -1, false, false, false, false });
    if (scene.NearestSweep && !this->Opt.Smoke)
    {
      configs.push_back(CasterConfig{ "sd 0.5 nearest", 0.5, -1, false, false, true });
    }
    if (scene.Blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
      scene.Blend == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)
    {
      configs.push_back(CasterConfig{ "exact extremum", 1.0, -1, false, false, false, true, true });
      if (!this->Opt.Smoke)
      {
        // The sampled search refined about its extreme sample (vtkVGRayCastMapper::
        // SetExtremumRefinement): coarse steps with 2 or 3 halvings.
        for (const double d : { 4.0, 3.0, 2.0, 1.0 })
        {
          for (const int levels : { 2, 3 })
          {
            CasterConfig c{ "sd " + Format("%g", d) + " refine " + std::to_string(levels), d };
            c.Refinement = levels;
            configs.push_back(c);
          }
        }
      }
    }

    vtkNew<vtkVGRayCastMapper> ours;
    ours->SetInputData(scene.Data);
    ours->SetBlendMode(scene.Blend);
    const double defaultERT = ours->GetEarlyRayTerminationOpacity();
    double leapingRMSE = -1, noLeapingRMSE = -1;
    for (const CasterConfig& c : configs)
    {
      Row row = this->NewRow(scene, projection, "vtkVGRayCastMapper", c.Label);
      row.SampleVoxels = c.SampleVoxels;
      row.ERT = c.ERT < 0 ? defaultERT : c.ERT;
      row.Opacity = c.Taylor ? "taylor" : "exact";
      row.Classification = c.Pre ? "pre" : "post";
      row.Interpolation = c.Nearest ? "nearest" : (scene.Linear ? "linear" : "nearest");
      row.SpaceLeaping = c.SpaceLeaping;
      const bool linear = c.Nearest ? false : scene.Linear;
      row.SceneReference = linear == scene.Linear;
      vtkImageData* ref = referenceFor(linear);
      vtkImageData* ref8 = reference8For(linear);
      const double ert = row.ERT;
      // The configuration, as a function: the sweep applies it now, --paired again later.
      vtkSmartPointer<vtkVGRayCastMapper> mapper = ours.GetPointer();
      vtkSmartPointer<vtkVolumeProperty> used =
        linear == scene.Linear ? property : MakeProperty(scene, linear);
      vtkVolume* v = volume;
      std::function<void()> setup = [mapper, used, v, c, voxel, ert]()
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
      };
      this->Apply(setup);
      this->Time(row);
      row.Samples = ours->GetLastSampleCount();
      Measure(row, this->Metrics, ref8, vgexample::Capture(this->Window));
      vtkNew<vtkImageData> image;
      ours->RenderToImage(this->Renderer, volume, size, size, image);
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
      volume->SetProperty(property);
      this->Print(row);
    }
    if (leapingRMSE >= 0 && noLeapingRMSE >= 0 && leapingRMSE != noLeapingRMSE)
    {
      std::printf(
        "WARNING: space leaping changed the error (%.9g vs %.9g)\n", leapingRMSE, noLeapingRMSE);
      this->LossyLeaping = true;
    }

    if (scene.Splat && scene.Blend == vtkVolumeMapper::COMPOSITE_BLEND)
    {
      // The splatter reconstructs with Gaussians, not trilinearly: part of its error against
      // the (trilinear) reference is that difference of reconstruction.
      struct SplatConfig
      {
        const char* Label;
        int Mode;
        double Radius;
      };
      const SplatConfig splats[] = { { "EWA R3", vtkVGSplatMapper::EWA, 3.0 },
        { "axis sheets R3", vtkVGSplatMapper::AXIS_ALIGNED_SHEETS, 3.0 },
        { "image sheets R3", vtkVGSplatMapper::IMAGE_ALIGNED_SHEETS, 3.0 },
        { "EWA R2", vtkVGSplatMapper::EWA, 2.0 } };
      vtkNew<vtkVGSplatMapper> splatter;
      splatter->SetInputData(scene.Data);
      splatter->SetBlendMode(scene.Blend);
      for (const SplatConfig& c : splats)
      {
        if (this->Opt.Smoke && c.Mode != vtkVGSplatMapper::EWA)
        {
          continue;
        }
        Row row = this->NewRow(scene, projection, "vtkVGSplatMapper", c.Label);
        row.Interpolation = "gaussian";
        vtkSmartPointer<vtkVGSplatMapper> mapper = splatter.GetPointer();
        vtkSmartPointer<vtkVolumeProperty> used = volume->GetProperty();
        vtkVolume* v = volume;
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
        this->Time(row);
        row.Samples = splatter->GetLastSampleCount();
        row.Skipped = splatter->GetLastSkippedSplatCount();
        Measure(row, this->Metrics, reference8, vgexample::Capture(this->Window));
        vtkNew<vtkImageData> image;
        splatter->RenderToImage(this->Renderer, volume, size, size, image);
        MeasureFloat(row, this->Metrics, linearReference, image);
        this->Print(row);
      }
    }

    // VTK's mappers, same property and camera, sample distances matching ours.
    const bool fixedSupports = scene.Blend != vtkVolumeMapper::ISOSURFACE_BLEND;
    if (this->Opt.Fixed && fixedSupports)
    {
      vtkNew<vtkFixedPointVolumeRayCastMapper> fixed;
      fixed->SetInputData(scene.Data);
      fixed->SetBlendMode(scene.Blend);
      fixed->AutoAdjustSampleDistancesOff();
      fixed->LockSampleDistanceToInputSpacingOff();
      fixed->SetImageSampleDistance(1.0);
      for (double d : distances)
      {
        vtkSmartPointer<vtkFixedPointVolumeRayCastMapper> mapper = fixed.GetPointer();
        vtkVolume* v = volume;
        this->Apply(
          [mapper, property, v, d, voxel]()
          {
            mapper->SetSampleDistance(d * voxel);
            mapper->SetInteractiveSampleDistance(d * voxel);
            v->SetProperty(property);
            v->SetMapper(mapper);
          });
        this->RunVTK(scene, projection, "vtkFixedPointVolumeRayCastMapper", d, reference8);
      }
    }
    if (this->Opt.GPU)
    {
      vtkNew<vtkGPUVolumeRayCastMapper> gpu;
      gpu->SetInputData(scene.Data);
      gpu->SetBlendMode(scene.Blend);
      gpu->AutoAdjustSampleDistancesOff();
      gpu->LockSampleDistanceToInputSpacingOff();
      gpu->UseJitteringOff();
      for (double d : distances)
      {
        vtkSmartPointer<vtkGPUVolumeRayCastMapper> mapper = gpu.GetPointer();
        vtkVolume* v = volume;
        this->Apply(
          [mapper, property, v, d, voxel]()
          {
            mapper->SetSampleDistance(d * voxel);
            v->SetProperty(property);
            v->SetMapper(mapper);
          });
        this->RunVTK(scene, projection, "vtkGPUVolumeRayCastMapper", d, reference8);
      }
    }
    if (this->Opt.Paired)
    {
      this->Pair(scene.Name, projection);
    }
    this->Setups.clear();
    this->Renderer->RemoveAllViewProps();
  }

  /// Error against sample distance for the exact and Taylor models (no early termination, so
  /// only the discretisation is measured), and the observed order log2(e(h) / e(h/2)).
  void Convergence(const Scene& scene)
  {
    const int size = this->Opt.Smoke ? this->Opt.Size : std::min(this->Opt.Size, 256);
    vtkNew<vtkVolume> volume;
    volume->SetProperty(MakeProperty(scene, scene.Linear));
    this->Renderer->RemoveAllViewProps();
    this->Renderer->AddVolume(volume);
    vtkNew<vtkVGReferenceMapper> reference;
    reference->SetInputData(scene.Data);
    volume->SetMapper(reference);
    PlaceCamera(this->Renderer, volume, false);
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
        this->ConvergenceRows.push_back(
          { taylor ? "taylor" : "exact", d, e, this->Metrics->GetMaxAbsError(), order });
        std::printf("%-7s sd %-7g RMSE %8.4f/255  max %8.4f/255  order %s\n",
          taylor ? "taylor" : "exact", d, 255 * e, 255 * this->Metrics->GetMaxAbsError(),
          std::isnan(order) ? "-" : Format("%.2f", order).c_str());
        previous = e;
      }
    }
    this->ConvergenceScene = scene.Name;
    this->Renderer->RemoveAllViewProps();
  }

  /// Reads the rows of an earlier run (results.csv and convergence.csv in `dir`), to write its
  /// Markdown and plots again without rendering. Returns false if results.csv is unreadable.
  bool Load(const std::string& dir)
  {
    std::ifstream csv(dir + "/results.csv");
    std::string line;
    if (!std::getline(csv, line))
    {
      return false;
    }
    auto split = [](const std::string& text)
    {
      std::vector<std::string> fields;
      std::stringstream stream(text);
      std::string field;
      while (std::getline(stream, field, ','))
      {
        fields.push_back(field);
      }
      return fields;
    };
    while (std::getline(csv, line))
    {
      const std::vector<std::string> f = split(line);
      if (f.size() < 23)
      {
        continue;
      }
      Row r;
      r.Scene = f[0];
      r.Projection = f[1];
      r.Technique = f[2];
      r.Config = f[3];
      r.SampleVoxels = std::atof(f[4].c_str());
      r.ERT = std::atof(f[5].c_str());
      r.Opacity = f[6];
      r.Classification = f[7];
      r.Interpolation = f[8];
      r.SpaceLeaping = f[9] == "1";
      r.MedianMs = std::atof(f[10].c_str());
      r.MinMs = std::atof(f[11].c_str());
      r.Frames = std::atoi(f[12].c_str());
      r.RMSE = std::atof(f[13].c_str());
      r.PSNR = std::atof(f[14].c_str());
      r.MaxAbs = std::atof(f[15].c_str());
      r.Over1 = std::atof(f[16].c_str());
      r.Over4 = std::atof(f[17].c_str());
      r.SSIM = std::atof(f[18].c_str());
      r.IsoMismatch = std::atof(f[19].c_str());
      r.IsoDepthRMS = std::atof(f[20].c_str());
      r.PeakMB = std::atof(f[21].c_str());
      r.Samples = std::atoll(f[22].c_str());
      r.Skipped = f.size() > 23 ? std::atoll(f[23].c_str()) : 0;
      if (f.size() > 26)
      {
        r.FloatRMSE = std::atof(f[24].c_str());
        r.FloatPSNR = std::atof(f[25].c_str());
        r.FloatMaxAbs = std::atof(f[26].c_str());
      }
      if (f.size() > 28)
      {
        r.WindowDigest = f[27];
        r.FloatDigest = f[28];
      }
      // The nearest sweep of a trilinear scene is labelled so (RunScene) and measured against
      // the nearest reference.
      r.SceneReference = r.Config.find(" nearest") == std::string::npos;
      const std::pair<std::string, std::string> key(r.Scene, r.Projection);
      if (std::find(this->SceneKeys.begin(), this->SceneKeys.end(), key) == this->SceneKeys.end())
      {
        this->SceneKeys.push_back(key);
      }
      this->Rows.push_back(r);
    }
    std::ifstream floors(dir + "/floors.csv");
    std::getline(floors, line);
    while (std::getline(floors, line))
    {
      const std::vector<std::string> f = split(line);
      if (f.size() >= 3)
      {
        this->Floors[{ f[0], f[1] }] = std::atof(f[2].c_str());
      }
    }
    std::ifstream conv(dir + "/convergence.csv");
    std::getline(conv, line);
    while (std::getline(conv, line))
    {
      const std::vector<std::string> f = split(line);
      if (f.size() >= 6)
      {
        this->ConvergenceScene = f[0];
        this->ConvergenceRows.push_back(
          { f[1], std::atof(f[2].c_str()), std::atof(f[3].c_str()), std::atof(f[4].c_str()),
            f[5] == "nan" || f[5] == "-nan" ? NAN : std::atof(f[5].c_str()) });
      }
    }
    return true;
  }

  void Write(bool rows = true)
  {
    mkdir(this->Opt.Out.c_str(), 0755);
    const std::string dir = this->Opt.Out + "/";
    if (rows)
    {
      this->WriteCSV(dir);
    }
    if (!this->Paired.empty())
    {
      std::ofstream csv(dir + "paired.csv");
      csv.precision(17);
      csv << "scene,projection,vtk_technique,vtk_config,ours_technique,ours_config,rounds,"
             "ours_ms,vtk_ms,ratio,ratio_min,ratio_max,candidates\n";
      for (const PairedRow& p : this->Paired)
      {
        const Row& v = this->Rows[p.VTK];
        const Row& o = this->Rows[p.Ours];
        csv << v.Scene << "," << v.Projection << "," << v.Technique << "," << v.Config << ","
            << o.Technique << "," << o.Config << "," << p.Rounds << "," << p.OursMs << ","
            << p.VTKMs << "," << p.Ratio << "," << p.RatioLo << "," << p.RatioHi << ","
            << p.Candidates << "\n";
      }
    }
    this->WriteMarkdown(dir + "results.md");
    for (const auto& key : this->SceneKeys)
    {
      this->Plot(key.first, key.second, dir);
    }
  }

  bool LossyLeaping = false;

private:
  void WriteCSV(const std::string& dir)
  {
    std::ofstream csv(dir + "results.csv");
    // Round-trip precision: --report re-reads these numbers, and the headline's thresholds
    // (e.g. a maximum error of exactly 4/255) must compare the same as in the run.
    csv.precision(17);
    csv << "scene,projection,technique,config,sample_distance_voxels,early_termination,"
           "opacity_model,classification,interpolation,space_leaping,median_ms,min_ms,frames,"
           "rmse,psnr_db,max_abs,frac_over_1,frac_over_4,ssim,iso_mask_mismatch,"
           "iso_depth_rms_voxels,peak_mb,samples,skipped_splats,float_rmse,float_psnr_db,"
           "float_max_abs,window_digest,float_digest\n";
    for (const Row& r : this->Rows)
    {
      csv << r.Scene << "," << r.Projection << "," << r.Technique << "," << r.Config << ","
          << r.SampleVoxels << "," << r.ERT << "," << r.Opacity << "," << r.Classification << ","
          << r.Interpolation << "," << (r.SpaceLeaping ? 1 : 0) << "," << r.MedianMs << ","
          << r.MinMs << "," << r.Frames << "," << r.RMSE << "," << r.PSNR << "," << r.MaxAbs << ","
          << r.Over1 << "," << r.Over4 << "," << r.SSIM << "," << r.IsoMismatch << ","
          << r.IsoDepthRMS << "," << r.PeakMB << "," << r.Samples << "," << r.Skipped << ","
          << r.FloatRMSE << "," << r.FloatPSNR << "," << r.FloatMaxAbs << "," << r.WindowDigest
          << "," << r.FloatDigest << "\n";
    }
    std::ofstream floors(dir + "floors.csv");
    floors.precision(17);
    floors << "scene,projection,floor_psnr_db\n";
    for (const auto& f : this->Floors)
    {
      floors << f.first.first << "," << f.first.second << "," << f.second << "\n";
    }
    std::ofstream conv(dir + "convergence.csv");
    conv << "scene,opacity_model,sample_distance_voxels,rmse,max_abs,order\n";
    for (const ConvergenceRow& c : this->ConvergenceRows)
    {
      conv << this->ConvergenceScene << "," << c.Model << "," << c.SampleVoxels << "," << c.RMSE
           << "," << c.MaxAbs << "," << c.Order << "\n";
    }
  }

  struct ConvergenceRow
  {
    std::string Model;
    double SampleVoxels, RMSE, MaxAbs, Order;
  };

  Row NewRow(const Scene& scene, const std::string& projection, const std::string& technique,
    const std::string& config)
  {
    Row row;
    row.Scene = scene.Name;
    row.Projection = projection;
    row.Technique = technique;
    row.Config = config;
    const std::pair<std::string, std::string> key(scene.Name, projection);
    if (std::find(this->SceneKeys.begin(), this->SceneKeys.end(), key) == this->SceneKeys.end())
    {
      this->SceneKeys.push_back(key);
    }
    return row;
  }

  /// Median and minimum of the frames after a warm-up, and the peak memory above the resident
  /// set before them.
  void Time(Row& row)
  {
    const double before = ReadStatusMB("VmRSS:");
    ResetPeakMemory();
    const std::vector<double> t = vgexample::TimeFrames(this->Window, this->Opt.Frames);
    row.PeakMB = std::max(0.0, ReadStatusMB("VmHWM:") - before);
    row.MedianMs = 1e3 * Median(t);
    row.MinMs = 1e3 * t.front();
    row.Frames = this->Opt.Frames;
  }

  /// Times and measures the VTK mapper configuration that Apply has just put in place.
  void RunVTK(const Scene& scene, const std::string& projection, const char* technique,
    double sampleVoxels, vtkImageData* reference)
  {
    Row row = this->NewRow(scene, projection, technique, "sd " + Format("%g", sampleVoxels));
    row.SampleVoxels = sampleVoxels;
    row.Interpolation = scene.Linear ? "linear" : "nearest";
    this->Time(row);
    auto image = vgexample::Capture(this->Window);
    Measure(row, this->Metrics, reference, image);
    this->Print(row);
  }

  /// Puts the mapper, property and settings of the row about to be measured in place, and
  /// with --paired keeps `setup` to do it again for that row (the next one Print adds).
  void Apply(const std::function<void()>& setup)
  {
    setup();
    if (this->Opt.Paired)
    {
      this->Setups[this->Rows.size()] = setup;
    }
  }

  /// The fastest row of ours for which AsAccurate(row, v) holds, or null.
  const Row* OursAsAccurate(const Row& v) const
  {
    const Row* best = nullptr;
    for (const Row& r : this->Rows)
    {
      if (this->AsAccurate(r, v) && (!best || r.MedianMs < best->MedianMs))
      {
        best = &r;
      }
    }
    return best;
  }

  /// True when r is a row of ours (ray caster or splatter) of v's scene and projection,
  /// measured against the scene's reference, whose RMSE and maximum error are both at most v's.
  bool AsAccurate(const Row& r, const Row& v) const
  {
    return r.Scene == v.Scene && r.Projection == v.Projection &&
      r.Technique.rfind("vtkVG", 0) == 0 && r.SceneReference && r.RMSE <= v.RMSE &&
      r.MaxAbs <= v.MaxAbs;
  }

  /// The rows of ours that --paired times against VTK row v: the rows AsAccurate to v, fastest
  /// first, within PairedSlack of the fastest's sweep time, at most PairedCandidates of them.
  std::vector<std::size_t> OursCandidates(const Row& v) const
  {
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < this->Rows.size(); ++i)
    {
      if (this->AsAccurate(this->Rows[i], v))
      {
        rows.push_back(i);
      }
    }
    auto ms = [this](std::size_t i)
    {
      return this->Rows[i].MedianMs;
    };
    std::stable_sort(
      rows.begin(), rows.end(), [&ms](std::size_t a, std::size_t b) { return ms(a) < ms(b); });
    std::size_t keep = 0;
    while (keep < rows.size() && keep < static_cast<std::size_t>(this->Opt.PairedCandidates) &&
      ms(rows[keep]) <= (1 + this->Opt.PairedSlack) * ms(rows[0]))
    {
      ++keep;
    }
    rows.resize(keep);
    return rows;
  }

  /// --paired: each VTK row of this scene and projection (GPU rows only under PairedLimitMs)
  /// against OursCandidates, timed again in alternating rounds: in each round every candidate,
  /// then the VTK configuration. The candidate with the lowest median ratio is kept.
  void Pair(const std::string& scene, const std::string& projection)
  {
    for (std::size_t i = 0; i < this->Rows.size(); ++i)
    {
      const Row& v = this->Rows[i];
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
          oursMs[c].push_back(1e3 * Median(vgexample::TimeFrames(this->Window, this->Opt.Frames)));
        }
        vtkSetup->second();
        vtkMs.push_back(1e3 * Median(vgexample::TimeFrames(this->Window, this->Opt.Frames)));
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
        v.Technique.c_str(), v.Config.c_str(), this->Rows[p.Ours].Config.c_str(), p.Candidates,
        p.OursMs, p.VTKMs, p.Ratio, p.RatioLo, p.RatioHi);
      std::fflush(stdout);
      this->Paired.push_back(p);
    }
  }

  void Print(const Row& r)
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
    this->Rows.push_back(r);
  }

  /// The headline criterion: RMSE <= 1/255 and maximum error <= 4/255.
  static bool MeetsHeadline(const Row& r)
  {
    return r.RMSE <= 1.0 / 255 && r.MaxAbs <= 4.0 / 255;
  }

  const Row* Fastest(const std::string& scene, const std::string& projection,
    const std::string& technique, bool headline) const
  {
    const Row* best = nullptr;
    for (const Row& r : this->Rows)
    {
      if (r.Scene != scene || r.Projection != projection || r.Technique != technique ||
        !r.SceneReference || (headline && !MeetsHeadline(r)))
      {
        continue;
      }
      if (!best || (headline ? r.MedianMs < best->MedianMs : r.RMSE < best->RMSE))
      {
        best = &r;
      }
    }
    return best;
  }

  void WriteMarkdown(const std::string& path)
  {
    std::ofstream md(path);
    md << "# vgBench results\n\n" << this->Machine << "\n\n";
    md << "## Headline: fastest configuration with RMSE <= 1/255 and max error <= 4/255\n\n";
    md << "Ours is the faster of vtkVGRayCastMapper and vtkVGSplatMapper at the headline error; a "
          "ratio below 1 means ours is faster.\n\n";
    md << "| scene | projection | vtkVGRayCastMapper | vtkVGSplatMapper | FixedPoint | GPU "
          "(llvmpipe) "
          "| ours/FixedPoint | ours/GPU |\n|---|---|---|---|---|---|---|---|\n";
    const char* techniques[4] = { "vtkVGRayCastMapper", "vtkVGSplatMapper",
      "vtkFixedPointVolumeRayCastMapper", "vtkGPUVolumeRayCastMapper" };
    for (const auto& key : this->SceneKeys)
    {
      md << "| " << key.first << " | " << key.second;
      const Row* best[4];
      for (int t = 0; t < 4; ++t)
      {
        best[t] = this->Fastest(key.first, key.second, techniques[t], true);
        const Row* closest = this->Fastest(key.first, key.second, techniques[t], false);
        if (best[t])
        {
          md << " | " << Format("%.1f", best[t]->MedianMs) << " ms (" << best[t]->Config << ")";
        }
        else if (closest)
        {
          md << " | not reached (best RMSE " << Format("%.2f", 255 * closest->RMSE) << "/255, max "
             << Format("%.1f", 255 * closest->MaxAbs) << "/255)";
        }
        else
        {
          md << " | -";
        }
      }
      const Row* ours = best[0];
      if (best[1] && (!ours || best[1]->MedianMs < ours->MedianMs))
      {
        ours = best[1];
      }
      for (int t = 2; t < 4; ++t)
      {
        md << " | "
           << (ours && best[t] ? Format("%.2f", ours->MedianMs / best[t]->MedianMs)
                               : std::string("-"));
      }
      md << " |\n";
    }
    this->WriteWindowTables(md);
    // Per scene and VTK mapper: the ratio at the mapper's most accurate configuration (lowest
    // RMSE), the range over all its configurations, and in how many of them ours is at least
    // 2x faster (issue 4's target) — what the README's table shows.
    auto oursAsAccurate = [this](const Row& v)
    {
      return this->OursAsAccurate(v);
    };
    md
      << "\n## Per scene: ours against each VTK mapper at equal or lower error\n\n"
         "Ratio ours/VTK (below 1: ours is faster) at the VTK mapper's most accurate "
         "configuration (lowest RMSE), its range over all the mapper's configurations, and the "
         "number of those configurations where ours is at least 2x faster.\n\n"
         "| scene | proj | VTK mapper | at its most accurate config | range | ours >= 2x faster |\n"
         "|---|---|---|---|---|---|\n";
    for (const auto& key : this->SceneKeys)
    {
      for (const char* mapper : { "vtkFixedPointVolumeRayCastMapper", "vtkGPUVolumeRayCastMapper" })
      {
        const Row* mostAccurate = nullptr;
        double lo = 1e300, hi = 0;
        int configs = 0, twice = 0, unmatched = 0;
        for (const Row& v : this->Rows)
        {
          if (v.Scene != key.first || v.Projection != key.second || v.Technique != mapper)
          {
            continue;
          }
          ++configs;
          if (!mostAccurate || v.RMSE < mostAccurate->RMSE)
          {
            mostAccurate = &v;
          }
          const Row* ours = oursAsAccurate(v);
          if (!ours)
          {
            ++unmatched;
            continue;
          }
          const double ratio = ours->MedianMs / v.MedianMs;
          lo = std::min(lo, ratio);
          hi = std::max(hi, ratio);
          twice += ratio <= 0.5 ? 1 : 0;
        }
        if (!mostAccurate)
        {
          continue;
        }
        const Row* ours = oursAsAccurate(*mostAccurate);
        md << "| " << key.first << " | " << key.second << " | "
           << (std::string(mapper) == "vtkGPUVolumeRayCastMapper" ? "GPU" : "FixedPoint") << " | ";
        if (ours)
        {
          md << Format("%.2f", ours->MedianMs / mostAccurate->MedianMs) << " ("
             << mostAccurate->Config << ", " << Format("%.0f", mostAccurate->MedianMs)
             << " ms vs ours " << (ours->Technique == "vtkVGSplatMapper" ? "splat " : "")
             << ours->Config << " " << Format("%.0f", ours->MedianMs) << " ms)";
        }
        else
        {
          md << "none as accurate (" << mostAccurate->Config << ")";
        }
        md << " | " << (hi > 0 ? Format("%.2f", lo) + "–" + Format("%.2f", hi) : std::string("-"))
           << (unmatched ? " (" + std::to_string(unmatched) + " unmatched)" : std::string())
           << " | " << twice << " of " << configs << " |\n";
      }
    }
    md << "\n## Against each VTK configuration at equal or lower error\n\n"
          "For every configuration of a VTK mapper: the fastest configuration of ours (ray caster "
          "or "
          "splatter) whose RMSE and maximum error are both at most that configuration's, and the "
          "time ratio (below 1: ours is faster).\n\n"
          "| scene | proj | VTK mapper | config | VTK ms | RMSE /255 | max /255 | ours | ours ms | "
          "ours/VTK |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Row& v : this->Rows)
    {
      if (v.Technique.rfind("vtkVG", 0) == 0)
      {
        continue;
      }
      const Row* best = oursAsAccurate(v);
      md << "| " << v.Scene << " | " << v.Projection << " | "
         << (v.Technique == "vtkGPUVolumeRayCastMapper" ? "GPU" : "FixedPoint") << " | " << v.Config
         << " | " << Format("%.1f", v.MedianMs) << " | " << Format("%.2f", 255 * v.RMSE) << " | "
         << Format("%.1f", 255 * v.MaxAbs) << " | ";
      if (best)
      {
        md << (best->Technique == "vtkVGSplatMapper" ? "splat " : "raycast ") << best->Config
           << " | " << Format("%.1f", best->MedianMs) << " | "
           << Format("%.2f", best->MedianMs / v.MedianMs) << " |\n";
      }
      else
      {
        md << "none as accurate | - | - |\n";
      }
    }
    if (!this->Paired.empty())
    {
      int twice = 0;
      for (const PairedRow& p : this->Paired)
      {
        twice += p.Ratio <= 0.5 ? 1 : 0;
      }
      md << "\n## Paired timing (--paired)\n\n"
            "Each VTK configuration (GPU ones only under "
         << Format("%.0f", this->Opt.PairedLimitMs)
         << " ms) timed again, right after the scene's sweep, against the configurations of "
            "ours at equal or lower RMSE and maximum error whose sweep time was within "
         << Format("%.0f", 100 * this->Opt.PairedSlack) << " % of the fastest such (at most "
         << this->Opt.PairedCandidates << "), in " << this->Opt.PairedRounds
         << " alternating rounds of the same frames each (each of ours, then VTK's, then again), "
            "so that both see the machine in the same state. Ours: the candidate with the lowest "
            "ratio; ratio: the median over the rounds of each round's ours/VTK; range: its "
            "minimum and maximum; of: how many candidates were timed. Ours at least 2x faster in "
         << twice << " of " << this->Paired.size()
         << ".\n\n| scene | proj | VTK mapper | config | ours | of | ours ms | VTK ms | ours/VTK "
            "| range |\n|---|---|---|---|---|---|---|---|---|---|\n";
      for (const PairedRow& p : this->Paired)
      {
        const Row& v = this->Rows[p.VTK];
        const Row& o = this->Rows[p.Ours];
        md << "| " << v.Scene << " | " << v.Projection << " | "
           << (v.Technique == "vtkGPUVolumeRayCastMapper" ? "GPU" : "FixedPoint") << " | "
           << v.Config << " | " << (o.Technique == "vtkVGSplatMapper" ? "splat " : "raycast ")
           << o.Config << " | " << p.Candidates << " | " << Format("%.1f", p.OursMs) << " | "
           << Format("%.1f", p.VTKMs) << " | " << Format("%.2f", p.Ratio) << " | "
           << Format("%.2f", p.RatioLo) << "–" << Format("%.2f", p.RatioHi) << " |\n";
      }
    }
    md << "\n## All configurations\n\n| scene | proj | technique | config | median ms | min ms | "
          "RMSE /255 | max /255 | >1/255 | >4/255 | SSIM | PSNR dB | float RMSE /255 | float max "
          "/255 | float PSNR dB | iso mask / depth RMS vox | peak MB | samples (splats) | splats "
          "skipped |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Row& r : this->Rows)
    {
      md << "| " << r.Scene << " | " << r.Projection << " | " << r.Technique << " | " << r.Config
         << " | " << Format("%.1f", r.MedianMs) << " | " << Format("%.1f", r.MinMs) << " | "
         << Format("%.3f", 255 * r.RMSE) << " | " << Format("%.2f", 255 * r.MaxAbs) << " | "
         << Format("%.4f", r.Over1) << " | " << Format("%.4f", r.Over4) << " | "
         << Format("%.4f", r.SSIM) << " | " << Format("%.1f", r.PSNR) << " | "
         << (r.FloatRMSE >= 0 ? Format("%.3f", 255 * r.FloatRMSE) + " | " +
                  Format("%.2f", 255 * r.FloatMaxAbs) + " | " + Format("%.1f", r.FloatPSNR)
                              : std::string("- | - | -"))
         << " | "
         << (r.IsoMismatch >= 0
                ? Format("%.4f", r.IsoMismatch) + " / " + Format("%.2e", r.IsoDepthRMS)
                : std::string("-"))
         << " | " << Format("%.0f", r.PeakMB) << " | " << r.Samples << " | "
         << (r.Technique == "vtkVGSplatMapper" ? std::to_string(r.Skipped) : std::string("-"))
         << " |\n";
    }
    md << "\n## Convergence (" << this->ConvergenceScene
       << ", perspective, no early termination)\n\n| model | sample distance (voxels) | RMSE /255 "
          "| max /255 | order |\n|---|---|---|---|---|\n";
    for (const ConvergenceRow& c : this->ConvergenceRows)
    {
      md << "| " << c.Model << " | " << c.SampleVoxels << " | " << Format("%.4f", 255 * c.RMSE)
         << " | " << Format("%.3f", 255 * c.MaxAbs) << " | "
         << (std::isnan(c.Order) ? std::string("-") : Format("%.2f", c.Order)) << " |\n";
    }
    if (this->LossyLeaping)
    {
      md << "\n**Space leaping changed the error in some scene (see the log).**\n";
    }
  }

  /// The row of `technique` in a scene with configuration `config`, or null.
  const Row* Find(const std::pair<std::string, std::string>& key, const std::string& technique,
    const std::string& config) const
  {
    for (const Row& r : this->Rows)
    {
      if (r.Scene == key.first && r.Projection == key.second && r.Technique == technique &&
        r.Config == config)
      {
        return &r;
      }
    }
    return nullptr;
  }

  /// What a user sees: per scene, the window's PSNR of each mapper at each sample distance (ours
  /// at its default settings but the step), and the time each technique needs to reach the best
  /// error VTK's two mappers reach in the run.
  void WriteWindowTables(std::ofstream& md) const
  {
    md << "\n## Window PSNR per sample distance\n\n"
          "PSNR (dB) of the 8-bit window capture against the reference rounded to 8 bits, every "
          "mapper measured the same way; ours at its default settings except the sample "
          "distance (configurations `sd N`), with its float RenderToImage PSNR against the float "
          "reference in brackets. The 8-bit floor is the PSNR of the rounded reference against "
          "the float one: what a perfect 8-bit image scores against the exact image.\n";
    const char* vtkMappers[2] = { "vtkFixedPointVolumeRayCastMapper", "vtkGPUVolumeRayCastMapper" };
    for (const auto& key : this->SceneKeys)
    {
      std::vector<double> steps;
      for (const Row& r : this->Rows)
      {
        if (r.Scene == key.first && r.Projection == key.second &&
          r.Config == "sd " + Format("%g", r.SampleVoxels) &&
          std::find(steps.begin(), steps.end(), r.SampleVoxels) == steps.end())
        {
          steps.push_back(r.SampleVoxels);
        }
      }
      std::sort(steps.rbegin(), steps.rend());
      auto floor = this->Floors.find(key);
      md << "\n### " << key.first << ", " << key.second;
      if (floor != this->Floors.end())
      {
        md << " (8-bit floor " << Format("%.1f", floor->second) << " dB)";
      }
      md << "\n\n| sample distance (voxels) | ours window [float] | FixedPoint window | GPU "
            "window |\n|---|---|---|---|\n";
      for (const double d : steps)
      {
        const std::string config = "sd " + Format("%g", d);
        md << "| " << Format("%g", d) << " | ";
        if (const Row* o = this->Find(key, "vtkVGRayCastMapper", config))
        {
          md << Format("%.1f", o->PSNR) << " [" << Format("%.1f", o->FloatPSNR) << "]";
        }
        else
        {
          md << "-";
        }
        for (const char* mapper : vtkMappers)
        {
          const Row* v = this->Find(key, mapper, config);
          md << " | " << (v ? Format("%.1f", v->PSNR) : std::string("-"));
        }
        md << " |\n";
      }
    }

    md << "\n## Time to reach the best error of VTK's mappers\n\n"
          "Per scene: the most accurate configuration of either VTK mapper in this run (lowest "
          "window RMSE), and for each technique the fastest configuration whose window RMSE and "
          "maximum error are both at most that one's.\n\n"
          "| scene | proj | VTK's best | RMSE /255 | max /255 | PSNR dB | raycast | splat | "
          "FixedPoint | GPU |\n|---|---|---|---|---|---|---|---|---|---|\n";
    const char* techniques[4] = { "vtkVGRayCastMapper", "vtkVGSplatMapper", vtkMappers[0],
      vtkMappers[1] };
    for (const auto& key : this->SceneKeys)
    {
      const Row* target = nullptr;
      for (const Row& r : this->Rows)
      {
        if (r.Scene == key.first && r.Projection == key.second &&
          (r.Technique == vtkMappers[0] || r.Technique == vtkMappers[1]) &&
          (!target || r.RMSE < target->RMSE))
        {
          target = &r;
        }
      }
      if (!target)
      {
        continue;
      }
      md << "| " << key.first << " | " << key.second << " | "
         << (target->Technique == vtkMappers[1] ? "GPU " : "FixedPoint ") << target->Config << " | "
         << Format("%.2f", 255 * target->RMSE) << " | " << Format("%.1f", 255 * target->MaxAbs)
         << " | " << Format("%.1f", target->PSNR);
      for (const char* technique : techniques)
      {
        const Row* best = nullptr;
        for (const Row& r : this->Rows)
        {
          if (r.Scene == key.first && r.Projection == key.second && r.Technique == technique &&
            r.SceneReference && r.RMSE <= target->RMSE && r.MaxAbs <= target->MaxAbs &&
            (!best || r.MedianMs < best->MedianMs))
          {
            best = &r;
          }
        }
        md << " | "
           << (best ? Format("%.1f", best->MedianMs) + " ms (" + best->Config + ")"
                    : std::string("not reached"));
      }
      md << " |\n";
    }
  }

  /// Time against RMSE, one point series per technique, the Pareto front (no other point both
  /// faster and more accurate) as a line.
  void Plot(const std::string& scene, const std::string& projection, const std::string& dir)
  {
    vtkNew<vtkContextView> view;
    view->GetRenderWindow()->SetSize(640, 480);
    view->GetRenderWindow()->OffScreenRenderingOn();
    view->GetRenderer()->SetBackground(1, 1, 1);
    vtkNew<vtkChartXY> chart;
    view->GetScene()->AddItem(chart);
    chart->SetShowLegend(true);
    chart->SetTitle(scene + " (" + projection + "): time against error");
    chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("median frame time (ms)");
    chart->GetAxis(vtkAxis::LEFT)->SetTitle("RMSE vs reference (/255)");
    chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(true);
    chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
    const char* techniques[4] = { "vtkVGRayCastMapper", "vtkVGSplatMapper",
      "vtkFixedPointVolumeRayCastMapper", "vtkGPUVolumeRayCastMapper" };
    const unsigned char colours[4][3] = { { 200, 30, 30 }, { 230, 140, 0 }, { 30, 90, 200 },
      { 30, 150, 60 } };
    std::vector<std::pair<double, double>> all;
    for (int t = 0; t < 4; ++t)
    {
      vtkNew<vtkTable> table;
      vtkNew<vtkFloatArray> x, y;
      x->SetName("time");
      y->SetName(techniques[t]);
      for (const Row& r : this->Rows)
      {
        if (r.Scene == scene && r.Projection == projection && r.Technique == techniques[t])
        {
          const double e = std::max(255 * r.RMSE, 1e-3);
          x->InsertNextValue(static_cast<float>(r.MedianMs));
          y->InsertNextValue(static_cast<float>(e));
          all.emplace_back(r.MedianMs, e);
        }
      }
      if (x->GetNumberOfTuples() == 0)
      {
        continue;
      }
      table->AddColumn(x);
      table->AddColumn(y);
      vtkPlot* points = chart->AddPlot(vtkChart::POINTS);
      points->SetInputData(table, 0, 1);
      points->SetColor(colours[t][0], colours[t][1], colours[t][2], 255);
      points->SetWidth(1.0);
      vtkPlotPoints::SafeDownCast(points)->SetMarkerSize(9);
      this->Tables.push_back(table);
    }
    // Pareto front over all techniques: sorted by time, keep points improving the error.
    std::sort(all.begin(), all.end());
    vtkNew<vtkTable> front;
    vtkNew<vtkFloatArray> fx, fy;
    fx->SetName("time");
    fy->SetName("Pareto front");
    double bestError = 1e300;
    for (const auto& p : all)
    {
      if (p.second < bestError)
      {
        bestError = p.second;
        fx->InsertNextValue(static_cast<float>(p.first));
        fy->InsertNextValue(static_cast<float>(p.second));
      }
    }
    front->AddColumn(fx);
    front->AddColumn(fy);
    if (fx->GetNumberOfTuples() > 1)
    {
      vtkPlot* line = chart->AddPlot(vtkChart::LINE);
      line->SetInputData(front, 0, 1);
      line->SetColor(0, 0, 0, 255);
      line->SetWidth(1.5);
    }
    view->GetRenderWindow()->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(view->GetRenderWindow());
    grab->Update();
    const std::string name = FileKey(scene + "_" + projection);
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName((dir + "plot_" + name + ".png").c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
  }

public:
  std::string Machine;

private:
  Options Opt;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkVGImageMetrics> Metrics;
  std::vector<Row> Rows;
  std::vector<ConvergenceRow> ConvergenceRows;
  /// --paired: what re-creates the configuration of row i (its mapper, property and settings),
  /// for the rows of the scene being run; and the paired timings of every run so far.
  std::map<std::size_t, std::function<void()>> Setups;
  struct PairedRow
  {
    std::size_t VTK, Ours;          // indices into Rows
    double OursMs, VTKMs;           // medians over the rounds of each round's median frame
    double Ratio, RatioLo, RatioHi; // median, min and max over the rounds of ours/VTK
    int Rounds;
    int Candidates; // how many configurations of ours were timed in each round
  };
  std::vector<PairedRow> Paired;
  std::string ConvergenceScene;
  std::vector<std::pair<std::string, std::string>> SceneKeys;
  /// Per scene and projection: PSNR of the reference rounded to 8 bits against the float one.
  std::map<std::pair<std::string, std::string>, double> Floors;
  std::vector<vtkSmartPointer<vtkTable>> Tables;
};

std::vector<Node> SkinNodes()
{
  return { { 0, 0, 0, 0, 0 }, { 40, 0.55, 0.25, 0.15, 0 }, { 80, 0.9, 0.6, 0.45, 0.3 },
    { 120, 1.0, 0.85, 0.75, 0.5 }, { 255, 1, 1, 1, 0.6 } };
}
// High intensities of the T1 MRI (white matter and marrow; cortical bone is dark in T1).
std::vector<Node> BoneNodes()
{
  return { { 0, 0, 0, 0, 0 }, { 100, 0.8, 0.75, 0.6, 0 }, { 140, 0.95, 0.9, 0.8, 0.25 },
    { 255, 1, 1, 1, 0.8 } };
}
std::vector<Node> MarschnerLobbNodes()
{
  return { { 0.0, 0.1, 0.2, 1.0, 0 }, { 0.3, 0.5, 0.6, 1.0, 0 }, { 0.5, 1, 1, 1, 0.12 },
    { 0.9, 1.0, 0.3, 0.1, 0.35 }, { 1.0, 1.0, 0.2, 0.1, 0.35 } };
}
// A few AAL regions (labels 37–42: hippocampi, parahippocampal gyri, amygdalae) opaque, all
// others transparent: a sparse scene.
std::vector<Node> SparseLabelNodes()
{
  return { { 0, 0, 0, 0, 0 }, { 36.5, 0, 0, 0, 0 }, { 37, 1.0, 0.4, 0.2, 0.9 },
    { 39.5, 0.3, 0.9, 0.3, 0.9 }, { 42, 0.2, 0.5, 1.0, 0.9 }, { 42.5, 0, 0, 0, 0 },
    { 255, 0, 0, 0, 0 } };
}
} // namespace

int main(int argc, char* argv[])
{
  Options opt;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> std::string
    {
      if (i + 1 >= argc)
      {
        std::fprintf(stderr, "vgBench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--quick")
      opt.Quick = true;
    else if (a == "--smoke")
      opt.Smoke = true;
    else if (a == "--no-gpu")
      opt.GPU = false;
    else if (a == "--no-fixed")
      opt.Fixed = false;
    else if (a == "--out")
      opt.Out = next();
    else if (a == "--frames")
      opt.Frames = std::max(1, std::atoi(next().c_str()));
    else if (a == "--size")
      opt.Size = std::max(8, std::atoi(next().c_str()));
    else if (a == "--only")
      opt.Only = next();
    else if (a == "--skip")
      opt.Skip = next();
    else if (a == "--report")
      opt.Report = next();
    else if (a == "--ch2")
      opt.Ch2 = next();
    else if (a == "--aal")
      opt.AAL = next();
    else if (a == "--reference-cache")
      opt.ReferenceCache = next();
    else if (a == "--projection")
      opt.Projection = next();
    else if (a == "--paired")
      opt.Paired = true;
    else
    {
      std::fprintf(stderr, "vgBench: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (opt.Smoke)
  {
    opt.Size = std::min(opt.Size, 64);
    opt.Frames = std::min(opt.Frames, 2);
  }
  else if (opt.Quick)
  {
    // A few minutes: small images, 3 frames, a 96³ large volume, no shaded scene (its reference
    // is the slowest to converge).
    opt.Size = std::min(opt.Size, 160);
    opt.Frames = std::min(opt.Frames, 3);
  }

  if (!opt.Report.empty())
  {
    // Re-writes results.md and the plots of an earlier run from its CSV files, into --out.
    Bench report(opt);
    if (!report.Load(opt.Report))
    {
      std::fprintf(stderr, "vgBench: cannot read %s/results.csv\n", opt.Report.c_str());
      return 1;
    }
    std::ifstream md(opt.Report + "/results.md");
    std::string header, machine;
    std::getline(md, header);
    std::getline(md, machine);
    std::getline(md, machine);
    report.Machine = machine;
    report.Write(opt.Out != opt.Report);
    std::printf("wrote %s/results.md and plots from %s\n", opt.Out.c_str(), opt.Report.c_str());
    return 0;
  }

  std::vector<Scene> scenes;
  vtkNew<vtkNIFTIImageReader> ch2, aal;
  vtkNew<vtkVGMarschnerLobbSource> ml, big;
  ml->SetDimensions(opt.Smoke ? 17 : 41, opt.Smoke ? 17 : 41, opt.Smoke ? 17 : 41);
  ml->Update();
  Scene mlComposite{ "ML41 composite", ml->GetOutput(), MarschnerLobbNodes(), 0.1 };
  mlComposite.NearestSweep = true;
  mlComposite.Splat = true;
  Scene mlIso{ "ML41 iso 0.5", ml->GetOutput(), MarschnerLobbNodes(), 0.1 };
  mlIso.Blend = vtkVolumeMapper::ISOSURFACE_BLEND;
  mlIso.Iso = 0.5;
  mlIso.Shade = true;
  mlIso.Nodes[2].A = 1.0; // the iso value is shown opaque
  if (opt.Smoke)
  {
    mlComposite.Name = "ML17 composite";
    scenes = { mlComposite };
  }
  else
  {
    ch2->SetFileName(opt.Ch2.c_str());
    ch2->Update();
    aal->SetFileName(opt.AAL.c_str());
    aal->Update();
    const int n = opt.Quick ? 96 : 320;
    big->SetDimensions(n, n, n);
    big->Update();
    Scene skin{ "ch2 skin", ch2->GetOutput(), SkinNodes(), 1.0 };
    skin.NearestSweep = true;
    skin.Splat = true;
    Scene bone{ "ch2 bone", ch2->GetOutput(), BoneNodes(), 1.0 };
    bone.Splat = true;
    Scene shaded{ "ch2 skin shaded", ch2->GetOutput(), SkinNodes(), 1.0 };
    shaded.Shade = true;
    Scene mip{ "ch2 MIP", ch2->GetOutput(), BoneNodes(), 1.0 };
    mip.Blend = vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
    mip.Nodes = { { 0, 0, 0, 0, 0 }, { 255, 1, 1, 1, 1 } };
    Scene labels{ "aal sparse", aal->GetOutput(), SparseLabelNodes(), 1.0 };
    labels.Linear = false; // labels are not interpolated
    labels.Splat = true;
    Scene large{ "ML" + std::to_string(n) + " composite", big->GetOutput(), MarschnerLobbNodes(),
      2.0 / n * 4 };
    scenes = { skin, bone, shaded, mip, mlComposite, mlIso, labels, large };
    if (opt.Quick)
    {
      scenes.erase(scenes.begin() + 2);
    }
  }

  if (!opt.ReferenceCache.empty())
  {
    mkdir(opt.ReferenceCache.c_str(), 0755);
  }
  Bench bench(opt);
  char machine[256];
  std::snprintf(machine, sizeof(machine),
    "%dx%d, %u hardware threads (all used), median and minimum of %d frames after a warm-up; "
    "x86-64 baseline code path (no -march=native)%s",
    opt.Size, opt.Size, std::thread::hardware_concurrency(), opt.Frames,
#if defined(__AVX2__)
    ", AVX2 enabled at build time"
#else
    ""
#endif
  );
  bench.Machine = machine;
  std::printf("vgBench: %s\n", machine);
  for (const Scene& scene : scenes)
  {
    if ((!opt.Only.empty() && scene.Name.find(opt.Only) == std::string::npos) ||
      (!opt.Skip.empty() && scene.Name.find(opt.Skip) != std::string::npos))
    {
      continue;
    }
    for (bool parallel : { true, false })
    {
      if ((opt.Smoke && parallel) ||
        (!opt.Projection.empty() && opt.Projection != (parallel ? "ortho" : "persp")))
      {
        continue;
      }
      bench.Run(scene, parallel);
    }
  }
  bench.Convergence(mlComposite);
  bench.Write();
  std::printf("\nwrote %s/results.csv, results.md, convergence.csv and plots\n", opt.Out.c_str());
  return 0;
}
