/**
 * @file vgRayCaster.h
 * @brief The ray-casting kernel: one ray through a scalar volume, for every blend mode.
 *
 * A ray asks first which of its sample ranges can contribute (vgBlockGrid's empty-space
 * skipping), then samples, classifies and composites only those, and stops when the pixel is
 * opaque. Everything fixed for a frame (geometry, table, settings) is built outside and passed
 * in; the kernel holds no per-ray state.
 *
 * The ray [t_entry, t_exit] is cut into n = ceil((t_exit - t_entry) / Δs) steps (Δs the world
 * sample distance); step k is [t_entry + kΔs, min(t_entry + (k + 1)Δs, t_exit)]. The integrating
 * modes (composite, additive, average) represent each step by the sample at its midpoint — the
 * midpoint rule, error O(Δs²) for smooth fields, exact for constant ones; the extremum and
 * iso-surface modes sample each step's start (see SampleLattice). Skipping never moves a sample
 * off that lattice.
 */
#ifndef vgRayCaster_h
#define vgRayCaster_h

#include "vgRGBARayCaster.h"
#include "vgRayCasterClassify.h"
#include "vgRayCasterComposite.h"
#include "vgRayCasterCore.h"
#include "vgRayCasterExtremum.h"
#include "vgRayCasterIntegrate.h"
#include "vgRayCasterIsosurface.h"

#endif
