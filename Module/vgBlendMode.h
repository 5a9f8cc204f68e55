/**
 * @file vgBlendMode.h
 * @brief The blend modes every technique of the core implements, on their own (no kernel).
 */
#ifndef vgBlendMode_h
#define vgBlendMode_h

namespace vg
{

/// VTK's blend modes, with VTK's meaning (see RayCaster).
enum class BlendMode
{
  Composite,
  MaximumIntensity,
  MinimumIntensity,
  AverageIntensity,
  Additive,
  Isosurface
};

} // namespace vg

#endif
