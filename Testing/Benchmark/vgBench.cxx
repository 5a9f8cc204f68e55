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
// rounded reference itself against the float one. Each run first measures this machine's
// ceiling for a sample's work (vgCeiling.h) and reports our samples/s as a fraction of it.
// Output in the output folder (default out/bench): results.csv, results.md (all rows, the
// headline table, the ceiling, the convergence study), one plot_<scene>.png per scene (time
// against RMSE, Pareto front), convergence.csv, ceiling.csv.
//
// usage: vgBench [--quick | --smoke] [--out DIR] [--frames N] [--size N] [--no-gpu]
//                [--no-fixed] [--only SUBSTRING] [--skip SUBSTRING] [--ch2 FILE] [--aal FILE]
//        vgBench --report RUN_DIR [--out DIR]   (Markdown and plots again from RUN_DIR's CSVs)
//        vgBench --ceiling [--out DIR]          (the ceiling alone, into ceiling.csv)
// Where each part lives: vgBenchScenes (scenes and configurations swept), vgBenchReference
// (the converged references and their cache), vgBenchRunner (the sweeps and --paired),
// vgBenchMeasure (timing, error, digests), vgBenchResults (the rows and their CSV),
// vgCeiling (the machine's ceiling, Highway SIMD),
// vgBenchReport (Markdown and plots).
#include "vgBenchOptions.h"
#include "vgBenchReport.h"
#include "vgBenchResults.h"
#include "vgBenchRunner.h"
#include "vgBenchScenes.h"
#include "vgCeiling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <thread>
#include <vector>

namespace
{
/// The command line into `opt`; false (after a message) on an unknown option or a missing value.
bool ParseOptions(int argc, char* argv[], vgbench::Options& opt)
{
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
    else if (a == "--ceiling")
      opt.CeilingOnly = true;
    else
    {
      std::fprintf(stderr, "vgBench: unknown option %s\n", a.c_str());
      return false;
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
  return true;
}

/// --report: results.md and the plots of an earlier run again, from its CSV files, into --out.
int Report(const vgbench::Options& opt)
{
  vgbench::Results results;
  if (!results.Load(opt.Report))
  {
    std::fprintf(stderr, "vgBench: cannot read %s/results.csv\n", opt.Report.c_str());
    return 1;
  }
  std::ifstream md(opt.Report + "/results.md");
  std::string header, machine;
  std::getline(md, header);
  std::getline(md, machine);
  std::getline(md, machine);
  results.Machine = machine;
  vgbench::WriteReport(results, opt, opt.Out != opt.Report);
  std::printf("wrote %s/results.md and plots from %s\n", opt.Out.c_str(), opt.Report.c_str());
  return 0;
}

/// The run's line about the machine and how it timed.
std::string MachineLine(const vgbench::Options& opt)
{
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
  return machine;
}

/// Measures the ceiling (briefly in the smoke run) and prints it.
std::vector<vgceiling::Result> MeasureCeiling(const vgbench::Options& opt)
{
  std::printf("\n== this machine's ceiling (one thread, M samples/s)\n");
  std::fflush(stdout);
  const std::vector<vgceiling::Result> ceiling =
    vgceiling::Measure(opt.Smoke ? 0.02 : 0.3, opt.Smoke);
  for (const vgceiling::Result& c : ceiling)
  {
    std::printf("%-8s %2d lanes  %-32s %-6s %3d^3 %8.1f\n", c.Path.c_str(), c.Lanes,
      vgceiling::Name(c.What), vgceiling::Name(c.From), c.Size, 1e-6 * c.SamplesPerSecond);
  }
  // Every path does the same work: their results agree to float rounding, or a loop is wrong.
  const double worst = vgceiling::WorstChecksumDifference(ceiling);
  std::printf("paths agree to %.2g (relative, largest checksum difference)\n", worst);
  if (!(worst <= 1e-4))
  {
    std::fprintf(stderr, "vgBench: the ceiling's loops disagree (%.3g): a loop is wrong\n", worst);
    std::exit(1);
  }
  return ceiling;
}
} // namespace

int main(int argc, char* argv[])
{
  vgbench::Options opt;
  opt.Threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (!ParseOptions(argc, argv, opt))
  {
    return 2;
  }
  if (!opt.Report.empty())
  {
    return Report(opt);
  }
  if (opt.CeilingOnly)
  {
    const std::vector<vgceiling::Result> ceiling = MeasureCeiling(opt);
    mkdir(opt.Out.c_str(), 0755);
    vgbench::WriteCeilingCSV(ceiling, opt.Out + "/ceiling.csv");
    std::printf("wrote %s/ceiling.csv\n", opt.Out.c_str());
    return 0;
  }
  const vgbench::SceneSet scenes(opt);
  if (!opt.ReferenceCache.empty())
  {
    mkdir(opt.ReferenceCache.c_str(), 0755);
  }
  vgbench::Results results;
  results.Ceiling = MeasureCeiling(opt);
  vgbench::Bench bench(opt, results);
  results.Machine = MachineLine(opt);
  std::printf("vgBench: %s\n", results.Machine.c_str());
  for (const vgbench::Scene& scene : scenes.Scenes)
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
  bench.Convergence(scenes.Convergence);
  vgbench::WriteReport(results, opt);
  std::printf("\nwrote %s/results.csv, results.md, convergence.csv and plots\n", opt.Out.c_str());
  return 0;
}
