#include "vgBenchScenes.h"

#include "vgBenchMeasure.h" // Format

#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderer.h"
#include "vtkVGSplatMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

namespace vgbench
{
namespace
{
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

SceneSet::SceneSet(const Options& opt)
{
  const int ml = opt.Smoke ? 17 : 41;
  this->ML->SetDimensions(ml, ml, ml);
  this->ML->Update();
  Scene mlComposite{ "ML41 composite", this->ML->GetOutput(), MarschnerLobbNodes(), 0.1 };
  mlComposite.NearestSweep = true;
  mlComposite.Splat = true;
  if (opt.Smoke)
  {
    mlComposite.Name = "ML17 composite";
    this->Scenes = { mlComposite };
    this->Convergence = mlComposite;
    return;
  }
  Scene mlIso{ "ML41 iso 0.5", this->ML->GetOutput(), MarschnerLobbNodes(), 0.1 };
  mlIso.Blend = vtkVolumeMapper::ISOSURFACE_BLEND;
  mlIso.Iso = 0.5;
  mlIso.Shade = true;
  mlIso.Nodes[2].A = 1.0; // the iso value is shown opaque
  this->Ch2->SetFileName(opt.Ch2.c_str());
  this->Ch2->Update();
  this->AAL->SetFileName(opt.AAL.c_str());
  this->AAL->Update();
  const int n = opt.Quick ? 96 : 320;
  this->Big->SetDimensions(n, n, n);
  this->Big->Update();
  vtkImageData* ch2 = this->Ch2->GetOutput();
  Scene skin{ "ch2 skin", ch2, SkinNodes(), 1.0 };
  skin.NearestSweep = true;
  skin.Splat = true;
  Scene bone{ "ch2 bone", ch2, BoneNodes(), 1.0 };
  bone.Splat = true;
  Scene shaded{ "ch2 skin shaded", ch2, SkinNodes(), 1.0 };
  shaded.Shade = true;
  Scene mip{ "ch2 MIP", ch2, BoneNodes(), 1.0 };
  mip.Blend = vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
  mip.Nodes = { { 0, 0, 0, 0, 0 }, { 255, 1, 1, 1, 1 } };
  Scene labels{ "aal sparse", this->AAL->GetOutput(), SparseLabelNodes(), 1.0 };
  labels.Linear = false; // labels are not interpolated
  labels.Splat = true;
  Scene large{ "ML" + std::to_string(n) + " composite", this->Big->GetOutput(),
    MarschnerLobbNodes(), 2.0 / n * 4 };
  this->Scenes = { skin, bone, shaded, mip, mlComposite, mlIso, labels, large };
  if (opt.Quick)
  {
    // No shaded scene in the quick run: its reference is the slowest to converge.
    this->Scenes.erase(this->Scenes.begin() + 2);
  }
  this->Convergence = mlComposite;
}

std::vector<double> SharedDistances(bool smoke)
{
  return smoke ? std::vector<double>{ 1.0, 0.5 }
               : std::vector<double>{ 2.0, 1.0, 0.5, 0.25, 0.125 };
}

std::vector<CasterConfig> CasterConfigs(const Scene& scene, bool smoke)
{
  std::vector<CasterConfig> configs;
  // Ours also at 4, 3, 2.5, 2.25, 1.75 and 1.5 voxels: its midpoint rule and exact opacity
  // keep the error of a coarse step low, and the comparison is at equal error, not at equal
  // step, so the steps between VTK's find the fastest of ours that reaches each VTK error.
  // (On ch2 bone the fixed-point mapper's error at 2 voxels falls between ours at 2 and at
  // 2.5, and at 1 voxel between ours at 1.5 and 2: without 2.25 and 1.75 the pairing would
  // have to take the next finer step of ours, and its cost, for an error it does not need.)
  if (!smoke)
  {
    for (const double d : { 4.0, 3.0, 2.5, 2.25, 1.75, 1.5 })
    {
      configs.push_back(CasterConfig{ "sd " + Format("%g", d), d });
    }
  }
  for (double d : SharedDistances(smoke))
  {
    configs.push_back(CasterConfig{ "sd " + Format("%g", d), d });
  }
  if (scene.Blend == vtkVolumeMapper::COMPOSITE_BLEND && !smoke)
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
  if (scene.NearestSweep && !smoke)
  {
    configs.push_back(CasterConfig{ "sd 0.5 nearest", 0.5, -1, false, false, true });
  }
  if (scene.Blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
    scene.Blend == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)
  {
    configs.push_back(CasterConfig{ "exact extremum", 1.0, -1, false, false, false, true, true });
    if (!smoke)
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
  return configs;
}

std::vector<SplatConfig> SplatConfigs(bool smoke)
{
  std::vector<SplatConfig> splats = { { "EWA R3", vtkVGSplatMapper::EWA, 3.0 },
    { "axis sheets R3", vtkVGSplatMapper::AXIS_ALIGNED_SHEETS, 3.0 },
    { "image sheets R3", vtkVGSplatMapper::IMAGE_ALIGNED_SHEETS, 3.0 },
    { "EWA R2", vtkVGSplatMapper::EWA, 2.0 } };
  if (smoke)
  {
    splats.erase(std::remove_if(splats.begin(), splats.end(),
                   [](const SplatConfig& c) { return c.Mode != vtkVGSplatMapper::EWA; }),
      splats.end());
  }
  return splats;
}
} // namespace vgbench
