/**
 * @file vgSetters.h
 * @brief The one rule for double settings of every VolumeGraphics mapper and filter
 * (docs/input-policy.md): a non-finite value (NaN, ±Inf) is refused with an error naming the
 * setting and the value, and the setting keeps its value; a finite one is clamped to the
 * setting's documented range, as vtkSetClampMacro does.
 *
 * vtkSetClampMacro cannot be kept for doubles: it clamps with comparisons, and every comparison
 * with NaN is false, so NaN passes through and later renders a blank image without a word.
 * Module-private: the public headers declare plain `virtual void SetX(double)` methods (which
 * the wrappers see as any other method) and their .cxx files define them with this macro.
 */
#ifndef vgSetters_h
#define vgSetters_h

#include "vtkSetGet.h"

#include <algorithm>
#include <cmath>

/**
 * Defines `void cls::Set<name>(double value)` for the member `name`: non-finite values refused
 * with vtkErrorMacro (the member unchanged), finite ones clamped to [lo, hi]; Modified() only
 * on a change.
 */
#define vgSetFiniteClampMacro(cls, name, lo, hi)                                                   \
  void cls::Set##name(double value)                                                                \
  {                                                                                                \
    if (!std::isfinite(value))                                                                     \
    {                                                                                              \
      vtkErrorMacro("Set" #name "("                                                                \
        << value << ") refused: the value must be finite; " #name " stays " << this->name << "."); \
      return;                                                                                      \
    }                                                                                              \
    value = std::min(std::max(value, static_cast<double>(lo)), static_cast<double>(hi));           \
    if (this->name != value)                                                                       \
    {                                                                                              \
      this->name = value;                                                                          \
      this->Modified();                                                                            \
    }                                                                                              \
  }

/// Defines `void cls::Set<name>(double value)` that refuses non-finite values, unclamped.
#define vgSetFiniteMacro(cls, name)                                                                \
  vgSetFiniteClampMacro(cls, name, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX)

#endif
