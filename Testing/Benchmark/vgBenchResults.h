/**
 * @file vgBenchResults.h
 * @brief What one vgBench run measured: a row per configuration, the paired re-timings, the
 * convergence study and each scene's 8-bit floor, with the queries the report asks of them
 * ("the fastest of ours at equal or lower error") and their CSV form, which `--report` reads
 * back.
 */
#ifndef vgBenchResults_h
#define vgBenchResults_h

#include "vgCeiling.h"

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace vgbench
{
/// One measured configuration of one technique in one scene and projection.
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
  /// For our ray caster: vgceiling::Name of the ceiling's work its samples do, "-" for the
  /// other techniques and the iso-surface.
  std::string CeilingWork = "-";
};

/// One sample distance of the convergence study.
struct ConvergenceRow
{
  std::string Model;
  double SampleVoxels, RMSE, MaxAbs, Order;
};

/// --paired: one VTK configuration timed again against the best of ours.
struct PairedRow
{
  std::size_t VTK, Ours;          // indices into Results::Rows
  double OursMs, VTKMs;           // medians over the rounds of each round's median frame
  double Ratio, RatioLo, RatioHi; // median, min and max over the rounds of ours/VTK
  int Rounds;
  int Candidates; // how many configurations of ours were timed in each round
};

/// The ceiling's measurements as CSV (path, lanes, work and source as numbers, size, samples/s,
/// checksum).
void WriteCeilingCSV(const std::vector<vgceiling::Result>& ceiling, const std::string& path);

/// (scene name, projection)
using SceneKey = std::pair<std::string, std::string>;

struct Results
{
  std::string Machine; ///< one line: image size, threads, frames, code path
  std::vector<Row> Rows;
  std::vector<ConvergenceRow> ConvergenceRows;
  std::string ConvergenceScene;
  std::vector<PairedRow> Paired;
  /// Every scene and projection in the order first measured.
  std::vector<SceneKey> SceneKeys;
  /// Per scene and projection: PSNR of the reference rounded to 8 bits against the float one.
  std::map<SceneKey, double> Floors;
  /// Set when turning space leaping off changed an image's error (leaping must be lossless).
  bool LossyLeaping = false;
  /// This machine's ceiling, measured in the same run (vgceiling::Measure).
  std::vector<vgceiling::Result> Ceiling;

  void AddSceneKey(const std::string& scene, const std::string& projection);

  /// The headline criterion: RMSE <= 1/255 and maximum error <= 4/255.
  static bool MeetsHeadline(const Row& r);
  /// True when r is a row of ours (ray caster or splatter) of v's scene and projection,
  /// measured against the scene's reference, whose RMSE and maximum error are both at most v's.
  static bool AsAccurate(const Row& r, const Row& v);
  /// The fastest row of ours for which AsAccurate(row, v) holds, or null.
  const Row* OursAsAccurate(const Row& v) const;
  /// With `headline`, the fastest row of `technique` that meets the headline; otherwise its
  /// most accurate row (lowest RMSE). Only rows measured against the scene's reference.
  const Row* Fastest(const std::string& scene, const std::string& projection,
    const std::string& technique, bool headline) const;
  /// The row of `technique` in a scene with configuration `config`, or null.
  const Row* Find(
    const SceneKey& key, const std::string& technique, const std::string& config) const;

  /// The ceiling's samples/s on one thread for a row's CeilingWork, from memory (0: none).
  double CeilingFor(const Row& r) const;

  /// results.csv, floors.csv, convergence.csv and ceiling.csv in `dir` (which ends in '/').
  void WriteCSV(const std::string& dir) const;
  /// paired.csv in `dir`, when there are paired rows.
  void WritePairedCSV(const std::string& dir) const;
  /// Reads the rows of an earlier run (results.csv, floors.csv, convergence.csv and ceiling.csv in
  /// `dir`), to
  /// write its Markdown and plots again without rendering. Returns false if results.csv is
  /// unreadable.
  bool Load(const std::string& dir);
};
} // namespace vgbench

#endif
