/**
 * @file vgVTKMappers.h
 * @brief VTK's own volume mappers set up for a comparison with ours: each samples every ray at
 * exactly the sample distance asked for, one ray per pixel, so a difference measured is a
 * difference of method, not of settings VTK adapts behind the caller's back.
 */
#ifndef vgVTKMappers_h
#define vgVTKMappers_h

#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkGPUVolumeRayCastMapper.h"

namespace vgexample
{
/// The fixed-point mapper at sample distance `d` (world units): no automatic adjustment (of
/// either the sample or the image distance), not locked to the input spacing, one ray per pixel.
inline void FixSampleDistance(vtkFixedPointVolumeRayCastMapper* mapper, double d)
{
  mapper->AutoAdjustSampleDistancesOff();
  mapper->LockSampleDistanceToInputSpacingOff();
  mapper->SetImageSampleDistance(1.0);
  mapper->SetSampleDistance(d);
  mapper->SetInteractiveSampleDistance(d);
}

/// The GPU mapper at sample distance `d` (world units): no automatic adjustment, not locked to
/// the input spacing, and no jitter (so its images are deterministic).
inline void FixSampleDistance(vtkGPUVolumeRayCastMapper* mapper, double d)
{
  mapper->AutoAdjustSampleDistancesOff();
  mapper->LockSampleDistanceToInputSpacingOff();
  mapper->UseJitteringOff();
  mapper->SetSampleDistance(d);
}
} // namespace vgexample

#endif
