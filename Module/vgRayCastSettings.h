/**
 * @file vgRayCastSettings.h
 * @brief What a frame of the ray caster is told: blend mode, reconstruction, compositing
 * order, termination, sample and unit distances, opacity model, skipping, extremum search,
 * classification order, shading and iso values.
 */
#ifndef vgRayCastSettings_h
#define vgRayCastSettings_h

#include "vgBlendMode.h"
#include "vgShading.h"

#include <limits>
#include <vector>

namespace vg
{

/// The settings of one frame, fixed for all its rays (RayCaster reads them; the mappers fill
/// them from their own settings and the vtkVolumeProperty).
struct RayCastSettings
{
  BlendMode Mode = BlendMode::Composite;
  bool Linear = true;            ///< trilinear (true) or nearest reconstruction
  bool FrontToBack = true;       ///< composite order
  double TerminationOpacity = 1; ///< front-to-back stops at this accumulated alpha (>= 1: never)
  double SampleDistance = 1;     ///< Δs, world units
  double UnitDistance = 1;       ///< the transfer function's opacity unit distance u, world units
  bool ExactOpacity = true;      ///< 1 - exp(-μΔs) (true) or μΔs
  bool SpaceLeaping = true;      ///< skip blocks that cannot contribute (lossless)
  /// Maximum / minimum intensity with trilinear reconstruction and no region cropping: the
  /// exact extreme of the reconstruction along the ray, found cell by cell (RayCaster's
  /// ExactExtremum), instead of the extreme of samples SampleDistance apart.
  bool ExactExtremum = false;
  /// Sampled maximum / minimum intensity (not ExactExtremum): after the search, this many
  /// halvings of the step around the extreme sample, two samples each (RayCaster's
  /// RefineExtremum); 0: the extreme of the samples as they are.
  int ExtremumRefinement = 0;
  /// Pre-classification (trilinear only): classify the 8 voxels of the cell, then interpolate
  /// their premultiplied colours, instead of interpolating the scalar and classifying it.
  bool ClassifyBeforeInterpolation = false;
  /// Average intensity: only samples with a value in this closed range are averaged.
  double AverageRange[2] = { -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  /// The data's scalar range: additive and average intensity weigh the scalar normalised to
  /// [0, 1] over it, (s - min) / (max - min) (a zero range normalises every value to 1).
  double ScalarRange[2] = { 0, 1 };
  ShadingSettings Shading;
  GradientOpacitySettings GradientOpacity;
  /// Iso-surface mode: the iso values, ascending.
  std::vector<double> IsoValues;
};

} // namespace vg

#endif
