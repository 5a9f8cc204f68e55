/**
 * @file vgBenchReport.h
 * @brief What vgBench writes from its Results: the CSV files, results.md (the headline, the
 * window's PSNR per step, ours against each VTK mapper at equal error, the paired timings, all
 * rows, the convergence study) and one time-against-error plot per scene and projection.
 */
#ifndef vgBenchReport_h
#define vgBenchReport_h

#include "vgBenchOptions.h"
#include "vgBenchResults.h"

#include <string>

namespace vgbench
{
/// Everything into `opt.Out`; the CSV files of the rows only with `rows` (--report into the
/// run's own folder leaves them as they are).
void WriteReport(const Results& results, const Options& opt, bool rows = true);

/// results.md: every table of the run (`opt` says how --paired timed).
void WriteMarkdown(const Results& results, const Options& opt, const std::string& path);

/// plot_<scene>_<projection>.png in `dir`: time against RMSE, one point series per technique,
/// and the Pareto front (no other point both faster and more accurate) as a line.
void Plot(const Results& results, const SceneKey& key, const std::string& dir);
} // namespace vgbench

#endif
