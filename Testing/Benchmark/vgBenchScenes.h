/**
 * @file vgBenchScenes.h
 * @brief What vgBench renders: the scenes (volume, transfer function, blend mode), the camera
 * and property every mapper of a scene shares, and the configurations swept per technique.
 */
#ifndef vgBenchScenes_h
#define vgBenchScenes_h

#include "vgBenchOptions.h"

#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVolumeMapper.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkVolumeProperty;

namespace vgbench
{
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

/// The scene's property: its transfer functions, unit distance, shading and iso value, with
/// trilinear (`linear`) or nearest reconstruction.
vtkSmartPointer<vtkVolumeProperty> MakeProperty(const Scene& scene, bool linear);

/// The scenes of a run and the volumes they read (the readers and sources live as long as the
/// set does): the smoke run has one small Marschner-Lobb scene; the quick and full runs the ch2
/// head (skin, bone, shaded skin but in quick, MIP), Marschner-Lobb composite and iso-surface,
/// a sparse AAL label scene and a large Marschner-Lobb volume (96³ quick, 320³ full).
class SceneSet
{
public:
  explicit SceneSet(const Options& opt);
  std::vector<Scene> Scenes;
  /// The scene of the convergence study.
  Scene Convergence;

private:
  vtkNew<vtkNIFTIImageReader> Ch2, AAL;
  vtkNew<vtkVGMarschnerLobbSource> ML, Big;
};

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

/// The sample distances (in voxels) at which VTK's mappers and ours are both swept.
std::vector<double> SharedDistances(bool smoke);

/// The ray caster's configurations for `scene`.
std::vector<CasterConfig> CasterConfigs(const Scene& scene, bool smoke);

/// One configuration of the splatter.
struct SplatConfig
{
  const char* Label;
  int Mode;
  double Radius;
};

/// The splatter's configurations (EWA only in the smoke run).
std::vector<SplatConfig> SplatConfigs(bool smoke);
} // namespace vgbench

#endif
