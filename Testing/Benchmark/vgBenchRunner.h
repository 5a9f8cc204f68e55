/**
 * @file vgBenchRunner.h
 * @brief Runs vgBench's sweeps in one window: per scene and projection the reference, then
 * every configuration of our ray caster and splatter and of VTK's two mappers, each timed and
 * measured the same way, and with --paired VTK's configurations timed again against ours in
 * alternating rounds. What it measures goes to a Results.
 */
#ifndef vgBenchRunner_h
#define vgBenchRunner_h

#include "vgBenchOptions.h"
#include "vgBenchResults.h"
#include "vgBenchScenes.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVGImageMetrics.h"

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

class vtkImageData;
class vtkVolume;
class vtkVolumeProperty;

namespace vgbench
{
class ReferenceImages;

class Bench
{
public:
  Bench(const Options& options, Results& results);

  /// Every technique's sweep of `scene` with a parallel or perspective camera.
  void Run(const Scene& scene, bool parallel);

  /// Error against sample distance for the exact and Taylor models (no early termination, so
  /// only the discretisation is measured), and the observed order log2(e(h) / e(h/2)).
  void Convergence(const Scene& scene);

private:
  /// What one scene's sweeps share: the volume, its property, the references and the names.
  struct Sweep
  {
    const Scene& TheScene;
    std::string Projection;
    vtkVolume* Volume;
    vtkVolumeProperty* Property;
    ReferenceImages& References;
  };

  void Floor(Sweep& sweep);
  void RunCaster(Sweep& sweep);
  void RunSplatter(Sweep& sweep);
  /// One of VTK's mappers (vtkFixedPointVolumeRayCastMapper or vtkGPUVolumeRayCastMapper) at
  /// each of SharedDistances, set up by vgexample::FixSampleDistance.
  template <typename MapperT>
  void RunVTKMapper(Sweep& sweep, const char* technique);

  Row NewRow(const Scene& scene, const std::string& projection, const std::string& technique,
    const std::string& config);
  /// Times and measures the VTK mapper configuration that Apply has just put in place.
  void RunVTK(Sweep& sweep, const char* technique, double sampleVoxels);
  /// Puts the mapper, property and settings of the row about to be measured in place, and
  /// with --paired keeps `setup` to do it again for that row (the next one Print adds).
  void Apply(const std::function<void()>& setup);
  /// Prints the row and adds it to the results.
  void Print(const Row& r);

  /// The rows of ours that --paired times against VTK row v: the rows AsAccurate to v, fastest
  /// first, within PairedSlack of the fastest's sweep time, at most PairedCandidates of them.
  std::vector<std::size_t> OursCandidates(const Row& v) const;
  /// --paired: each VTK row of this scene and projection (GPU rows only under PairedLimitMs)
  /// against OursCandidates, timed again in alternating rounds: in each round every candidate,
  /// then the VTK configuration. The candidate with the lowest median ratio is kept.
  void Pair(const std::string& scene, const std::string& projection);
  /// The median frame time (ms) of the configuration in place.
  double MedianMs();

  Options Opt;
  Results& Out;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkVGImageMetrics> Metrics;
  /// --paired: what re-creates the configuration of row i (its mapper, property and settings),
  /// for the rows of the scene being run.
  std::map<std::size_t, std::function<void()>> Setups;
};
} // namespace vgbench

#endif
