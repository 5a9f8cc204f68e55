#include "vgBenchReport.h"

#include "vgBenchMeasure.h" // Format, FileKey

#include "vtkAxis.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPlot.h"
#include "vtkPlotPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sys/stat.h>
#include <utility>
#include <vector>

namespace vgbench
{
namespace
{
const char* const FixedPoint = "vtkFixedPointVolumeRayCastMapper";
const char* const GPU = "vtkGPUVolumeRayCastMapper";
/// The four techniques in the order of every table and plot.
const char* const Techniques[4] = { "vtkVGRayCastMapper", "vtkVGSplatMapper", FixedPoint, GPU };

bool IsOurs(const Row& r)
{
  return r.Technique.rfind("vtkVG", 0) == 0;
}

/// The short name of a VTK mapper's row in the tables.
const char* VTKName(const Row& r)
{
  return r.Technique == GPU ? "GPU" : "FixedPoint";
}

/// The prefix that names which of ours a row is.
const char* OursName(const Row& r)
{
  return r.Technique == "vtkVGSplatMapper" ? "splat " : "raycast ";
}

/// The fastest configuration of each technique at RMSE <= 1/255 and max <= 4/255, and the
/// ratio of the faster of ours to each VTK mapper.
void WriteHeadline(std::ofstream& md, const Results& results)
{
  md << "## Headline: fastest configuration with RMSE <= 1/255 and max error <= 4/255\n\n";
  md << "Ours is the faster of vtkVGRayCastMapper and vtkVGSplatMapper at the headline error; a "
        "ratio below 1 means ours is faster.\n\n";
  md << "| scene | projection | vtkVGRayCastMapper | vtkVGSplatMapper | FixedPoint | GPU "
        "(llvmpipe) "
        "| ours/FixedPoint | ours/GPU |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& key : results.SceneKeys)
  {
    md << "| " << key.first << " | " << key.second;
    const Row* best[4];
    for (int t = 0; t < 4; ++t)
    {
      best[t] = results.Fastest(key.first, key.second, Techniques[t], true);
      const Row* closest = results.Fastest(key.first, key.second, Techniques[t], false);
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
}

/// What a user sees: per scene, the window's PSNR of each mapper at each sample distance (ours
/// at its default settings but the step).
void WriteWindowPSNR(std::ofstream& md, const Results& results)
{
  md << "\n## Window PSNR per sample distance\n\n"
        "PSNR (dB) of the 8-bit window capture against the reference rounded to 8 bits, every "
        "mapper measured the same way; ours at its default settings except the sample "
        "distance (configurations `sd N`), with its float RenderToImage PSNR against the float "
        "reference in brackets. The 8-bit floor is the PSNR of the rounded reference against "
        "the float one: what a perfect 8-bit image scores against the exact image.\n";
  for (const auto& key : results.SceneKeys)
  {
    std::vector<double> steps;
    for (const Row& r : results.Rows)
    {
      if (r.Scene == key.first && r.Projection == key.second &&
        r.Config == "sd " + Format("%g", r.SampleVoxels) &&
        std::find(steps.begin(), steps.end(), r.SampleVoxels) == steps.end())
      {
        steps.push_back(r.SampleVoxels);
      }
    }
    std::sort(steps.rbegin(), steps.rend());
    auto floor = results.Floors.find(key);
    md << "\n### " << key.first << ", " << key.second;
    if (floor != results.Floors.end())
    {
      md << " (8-bit floor " << Format("%.1f", floor->second) << " dB)";
    }
    md << "\n\n| sample distance (voxels) | ours window [float] | FixedPoint window | GPU "
          "window |\n|---|---|---|---|\n";
    for (const double d : steps)
    {
      const std::string config = "sd " + Format("%g", d);
      md << "| " << Format("%g", d) << " | ";
      if (const Row* o = results.Find(key, "vtkVGRayCastMapper", config))
      {
        md << Format("%.1f", o->PSNR) << " [" << Format("%.1f", o->FloatPSNR) << "]";
      }
      else
      {
        md << "-";
      }
      for (const char* mapper : { FixedPoint, GPU })
      {
        const Row* v = results.Find(key, mapper, config);
        md << " | " << (v ? Format("%.1f", v->PSNR) : std::string("-"));
      }
      md << " |\n";
    }
  }
}

/// Per scene: the time each technique needs to reach the best error VTK's two mappers reach in
/// the run.
void WriteTimeToVTKBest(std::ofstream& md, const Results& results)
{
  md << "\n## Time to reach the best error of VTK's mappers\n\n"
        "Per scene: the most accurate configuration of either VTK mapper in this run (lowest "
        "window RMSE), and for each technique the fastest configuration whose window RMSE and "
        "maximum error are both at most that one's.\n\n"
        "| scene | proj | VTK's best | RMSE /255 | max /255 | PSNR dB | raycast | splat | "
        "FixedPoint | GPU |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& key : results.SceneKeys)
  {
    const Row* target = nullptr;
    for (const Row& r : results.Rows)
    {
      if (r.Scene == key.first && r.Projection == key.second &&
        (r.Technique == FixedPoint || r.Technique == GPU) && (!target || r.RMSE < target->RMSE))
      {
        target = &r;
      }
    }
    if (!target)
    {
      continue;
    }
    md << "| " << key.first << " | " << key.second << " | " << VTKName(*target) << " "
       << target->Config << " | " << Format("%.2f", 255 * target->RMSE) << " | "
       << Format("%.1f", 255 * target->MaxAbs) << " | " << Format("%.1f", target->PSNR);
    for (const char* technique : Techniques)
    {
      const Row* best = nullptr;
      for (const Row& r : results.Rows)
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

/// Per scene and VTK mapper: the ratio at the mapper's most accurate configuration (lowest
/// RMSE), the range over all its configurations, and in how many of them ours is at least 2x
/// faster (issue 4's target) — what the README's table shows.
void WritePerScene(std::ofstream& md, const Results& results)
{
  md << "\n## Per scene: ours against each VTK mapper at equal or lower error\n\n"
        "Ratio ours/VTK (below 1: ours is faster) at the VTK mapper's most accurate "
        "configuration (lowest RMSE), its range over all the mapper's configurations, and the "
        "number of those configurations where ours is at least 2x faster.\n\n"
        "| scene | proj | VTK mapper | at its most accurate config | range | ours >= 2x faster |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& key : results.SceneKeys)
  {
    for (const char* mapper : { FixedPoint, GPU })
    {
      const Row* mostAccurate = nullptr;
      double lo = 1e300, hi = 0;
      int configs = 0, twice = 0, unmatched = 0;
      for (const Row& v : results.Rows)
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
        const Row* ours = results.OursAsAccurate(v);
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
      const Row* ours = results.OursAsAccurate(*mostAccurate);
      md << "| " << key.first << " | " << key.second << " | " << VTKName(*mostAccurate) << " | ";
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
         << (unmatched ? " (" + std::to_string(unmatched) + " unmatched)" : std::string()) << " | "
         << twice << " of " << configs << " |\n";
    }
  }
}

/// For every VTK configuration: the fastest of ours at equal or lower error.
void WritePerVTKConfig(std::ofstream& md, const Results& results)
{
  md << "\n## Against each VTK configuration at equal or lower error\n\n"
        "For every configuration of a VTK mapper: the fastest configuration of ours (ray caster "
        "or "
        "splatter) whose RMSE and maximum error are both at most that configuration's, and the "
        "time ratio (below 1: ours is faster).\n\n"
        "| scene | proj | VTK mapper | config | VTK ms | RMSE /255 | max /255 | ours | ours ms | "
        "ours/VTK |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& v : results.Rows)
  {
    if (IsOurs(v))
    {
      continue;
    }
    const Row* best = results.OursAsAccurate(v);
    md << "| " << v.Scene << " | " << v.Projection << " | " << VTKName(v) << " | " << v.Config
       << " | " << Format("%.1f", v.MedianMs) << " | " << Format("%.2f", 255 * v.RMSE) << " | "
       << Format("%.1f", 255 * v.MaxAbs) << " | ";
    if (best)
    {
      md << OursName(*best) << best->Config << " | " << Format("%.1f", best->MedianMs) << " | "
         << Format("%.2f", best->MedianMs / v.MedianMs) << " |\n";
    }
    else
    {
      md << "none as accurate | - | - |\n";
    }
  }
}

/// --paired: the re-timed pairs, and how they were timed.
void WritePaired(std::ofstream& md, const Results& results, const Options& opt)
{
  if (results.Paired.empty())
  {
    return;
  }
  int twice = 0;
  for (const PairedRow& p : results.Paired)
  {
    twice += p.Ratio <= 0.5 ? 1 : 0;
  }
  md << "\n## Paired timing (--paired)\n\n"
        "Each VTK configuration (GPU ones only under "
     << Format("%.0f", opt.PairedLimitMs)
     << " ms) timed again, right after the scene's sweep, against the configurations of "
        "ours at equal or lower RMSE and maximum error whose sweep time was within "
     << Format("%.0f", 100 * opt.PairedSlack) << " % of the fastest such (at most "
     << opt.PairedCandidates << "), in " << opt.PairedRounds
     << " alternating rounds of the same frames each (each of ours, then VTK's, then again), "
        "so that both see the machine in the same state. Ours: the candidate with the lowest "
        "ratio; ratio: the median over the rounds of each round's ours/VTK; range: its "
        "minimum and maximum; of: how many candidates were timed. Ours at least 2x faster in "
     << twice << " of " << results.Paired.size()
     << ".\n\n| scene | proj | VTK mapper | config | ours | of | ours ms | VTK ms | ours/VTK "
        "| range |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const PairedRow& p : results.Paired)
  {
    const Row& v = results.Rows[p.VTK];
    const Row& o = results.Rows[p.Ours];
    md << "| " << v.Scene << " | " << v.Projection << " | " << VTKName(v) << " | " << v.Config
       << " | " << OursName(o) << o.Config << " | " << p.Candidates << " | "
       << Format("%.1f", p.OursMs) << " | " << Format("%.1f", p.VTKMs) << " | "
       << Format("%.2f", p.Ratio) << " | " << Format("%.2f", p.RatioLo) << "–"
       << Format("%.2f", p.RatioHi) << " |\n";
  }
}

/// Every row with every measure.
void WriteAllRows(std::ofstream& md, const Results& results)
{
  md << "\n## All configurations\n\n| scene | proj | technique | config | median ms | min ms | "
        "RMSE /255 | max /255 | >1/255 | >4/255 | SSIM | PSNR dB | float RMSE /255 | float max "
        "/255 | float PSNR dB | iso mask / depth RMS vox | peak MB | samples (splats) | splats "
        "skipped |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : results.Rows)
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
}

/// The ceiling (vgCeiling.h) as measured in this run: M samples/s on one thread per path.
void WriteCeiling(std::ofstream& md, const Results& results)
{
  if (results.Ceiling.empty())
  {
    return;
  }
  md << "\n## This machine's ceiling\n\n"
        "Samples per second on one thread of the best possible loop for the work of one sample "
        "(vgCeiling.h: rays of a tile in lockstep inside the volume, 8-bit voxels, float "
        "arithmetic): plain C++ one ray at a time (`C++`), and rays in SIMD lanes through "
        "Google Highway at each instruction set this CPU has (`SCALAR` is Highway's one-lane "
        "target). The SIMD loops read a table entry's (R, G) and (B, opacity) with one 64-bit "
        "gather "
        "each (docs/ceiling.md); the fraction below divides by the fastest path.\n\n"
        "| path | lanes | work | from | M samples/s |\n|---|---|---|---|---|\n";
  for (const vgceiling::Result& c : results.Ceiling)
  {
    md << "| " << c.Path << " | " << c.Lanes << " | " << vgceiling::Name(c.What) << " | "
       << vgceiling::Name(c.From) << " (" << c.Size << "³) | "
       << Format("%.1f", 1e-6 * c.SamplesPerSecond) << " |\n";
  }
}

/// Our ray caster's samples/s per thread at 1 and 0.5 voxel against the ceiling of its work.
void WriteFractionOfCeiling(std::ofstream& md, const Results& results, int threads)
{
  if (results.Ceiling.empty())
  {
    return;
  }
  md << "\n## Our samples/s against the ceiling\n\n"
        "vtkVGRayCastMapper at its default settings but the step: samples taken over the median "
        "frame time, per thread ("
     << threads
     << " threads), against the fastest path of the ceiling for the same work from memory "
        "(MIP: trilinear; composite: + table; shaded: + gradient). The frame also pays for ray "
        "setup, skipping, early termination and the display.\n\n"
        "| scene | proj | config | M samples/s per thread | ceiling M/s | fraction |\n"
        "|---|---|---|---|---|---|\n";
  for (const Row& r : results.Rows)
  {
    const double ceiling = results.CeilingFor(r);
    if (r.Technique != "vtkVGRayCastMapper" || (r.Config != "sd 1" && r.Config != "sd 0.5") ||
      ceiling <= 0 || r.MedianMs <= 0)
    {
      continue;
    }
    const double perThread = r.Samples / (1e-3 * r.MedianMs) / threads;
    md << "| " << r.Scene << " | " << r.Projection << " | " << r.Config << " | "
       << Format("%.1f", 1e-6 * perThread) << " | " << Format("%.1f", 1e-6 * ceiling) << " | "
       << Format("%.2f", perThread / ceiling) << " |\n";
  }
}

void WriteConvergence(std::ofstream& md, const Results& results)
{
  md << "\n## Convergence (" << results.ConvergenceScene
     << ", perspective, no early termination)\n\n| model | sample distance (voxels) | RMSE /255 "
        "| max /255 | order |\n|---|---|---|---|---|\n";
  for (const ConvergenceRow& c : results.ConvergenceRows)
  {
    md << "| " << c.Model << " | " << c.SampleVoxels << " | " << Format("%.4f", 255 * c.RMSE)
       << " | " << Format("%.3f", 255 * c.MaxAbs) << " | "
       << (std::isnan(c.Order) ? std::string("-") : Format("%.2f", c.Order)) << " |\n";
  }
}
} // namespace

void WriteReport(const Results& results, const Options& opt, bool rows)
{
  mkdir(opt.Out.c_str(), 0755);
  const std::string dir = opt.Out + "/";
  if (rows)
  {
    results.WriteCSV(dir);
  }
  results.WritePairedCSV(dir);
  WriteMarkdown(results, opt, dir + "results.md");
  for (const auto& key : results.SceneKeys)
  {
    Plot(results, key, dir);
  }
}

void WriteMarkdown(const Results& results, const Options& opt, const std::string& path)
{
  std::ofstream md(path);
  md << "# vgBench results\n\n" << results.Machine << "\n\n";
  WriteHeadline(md, results);
  WriteWindowPSNR(md, results);
  WriteTimeToVTKBest(md, results);
  WritePerScene(md, results);
  WritePerVTKConfig(md, results);
  WritePaired(md, results, opt);
  WriteCeiling(md, results);
  WriteFractionOfCeiling(md, results, opt.Threads);
  WriteAllRows(md, results);
  WriteConvergence(md, results);
  if (results.LossyLeaping)
  {
    md << "\n**Space leaping changed the error in some scene (see the log).**\n";
  }
}

void Plot(const Results& results, const SceneKey& key, const std::string& dir)
{
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetSize(640, 480);
  view->GetRenderWindow()->OffScreenRenderingOn();
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetShowLegend(true);
  chart->SetTitle(key.first + " (" + key.second + "): time against error");
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("median frame time (ms)");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("RMSE vs reference (/255)");
  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(true);
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
  const unsigned char colours[4][3] = { { 200, 30, 30 }, { 230, 140, 0 }, { 30, 90, 200 },
    { 30, 150, 60 } };
  std::vector<std::pair<double, double>> all;
  for (int t = 0; t < 4; ++t)
  {
    vtkNew<vtkTable> table;
    vtkNew<vtkFloatArray> x, y;
    x->SetName("time");
    y->SetName(Techniques[t]);
    for (const Row& r : results.Rows)
    {
      if (r.Scene == key.first && r.Projection == key.second && r.Technique == Techniques[t])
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
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName((dir + "plot_" + FileKey(key.first + "_" + key.second) + ".png").c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
}
} // namespace vgbench
