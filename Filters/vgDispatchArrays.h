/**
 * @file vgDispatchArrays.h
 * @brief The array types the module's filters and mappers dispatch on (module-private).
 *
 * Image scalars are contiguous (AOS) arrays of one of VTK's 13 numeric types; dispatching on
 * exactly those (vtkArrayDispatch::DispatchByArray<vg::AOSNumericArrays>) gives each worker a
 * raw typed pointer, and any other array (SOA, implicit) falls through to the caller's error.
 */
#ifndef vgDispatchArrays_h
#define vgDispatchArrays_h

#include "vtkAOSDataArrayTemplate.h"
#include "vtkTypeList.h"

namespace vg
{
using AOSNumericArrays = vtkTypeList::Unique<vtkTypeList::Create<vtkAOSDataArrayTemplate<char>,
  vtkAOSDataArrayTemplate<signed char>, vtkAOSDataArrayTemplate<unsigned char>,
  vtkAOSDataArrayTemplate<short>, vtkAOSDataArrayTemplate<unsigned short>,
  vtkAOSDataArrayTemplate<int>, vtkAOSDataArrayTemplate<unsigned int>,
  vtkAOSDataArrayTemplate<long>, vtkAOSDataArrayTemplate<unsigned long>,
  vtkAOSDataArrayTemplate<long long>, vtkAOSDataArrayTemplate<unsigned long long>,
  vtkAOSDataArrayTemplate<float>, vtkAOSDataArrayTemplate<double>>>::Result;
}

#endif
