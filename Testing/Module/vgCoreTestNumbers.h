/**
 * @file vgCoreTestNumbers.h
 * @brief The non-finite values the core's tests feed the kernels, named once.
 */
#ifndef vgCoreTestNumbers_h
#define vgCoreTestNumbers_h

#include <limits>

namespace vgcoretest
{
constexpr double Inf = std::numeric_limits<double>::infinity();
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
} // namespace vgcoretest

#endif
