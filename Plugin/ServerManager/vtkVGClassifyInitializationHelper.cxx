#include "vtkVGClassifyInitializationHelper.h"

#include "vtkObjectFactory.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkSMDomain.h"
#include "vtkSMDomainIterator.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMProxyListDomain.h"
#include "vtkSMProxyProperty.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTransferFunctionProxy.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

vtkStandardNewMacro(vtkVGClassifyInitializationHelper);

namespace
{
// The proxy's function properties (VolumeGraphics.xml) and its array selection.
const char* const FunctionProperties[] = { "ColorTransferFunction", "ScalarOpacityFunction" };
const char* const ScalarsProperty = "SelectInputScalars";

// The function property `name` holds if it is one its own proxy-list domain created (the
// filter's own function), nullptr if it holds one the user gave (or none).
vtkSMProxy* OwnFunction(vtkSMProxy* proxy, const char* name)
{
  auto* property = vtkSMProxyProperty::SafeDownCast(proxy->GetProperty(name));
  if (!property || property->GetNumberOfProxies() != 1)
  {
    return nullptr;
  }
  auto* domain = property->FindDomain<vtkSMProxyListDomain>();
  vtkSMProxy* function = property->GetProxy(0);
  return domain && domain->HasProxy(function) ? function : nullptr;
}

// The selected array's name; an array selection is 5 elements, element 4 the name.
std::string SelectedArray(vtkSMProxy* proxy)
{
  vtkSMPropertyHelper scalars(proxy, ScalarsProperty);
  const char* name = scalars.GetNumberOfElements() == 5 ? scalars.GetAsString(4) : nullptr;
  return name ? name : "";
}

// Re-reads the property's domains (the input's data information) and resets it to their default.
void ResetToUpdatedDomainDefaults(vtkSMProxy* proxy, const char* name)
{
  vtkSMProperty* property = proxy->GetProperty(name);
  auto domains = vtkSmartPointer<vtkSMDomainIterator>::Take(property->NewDomainIterator());
  for (domains->Begin(); !domains->IsAtEnd(); domains->Next())
  {
    domains->GetDomain()->Update(nullptr);
  }
  property->ResetToDomainDefaults();
}
} // namespace

//------------------------------------------------------------------------------
vtkVGClassifyInitializationHelper::vtkVGClassifyInitializationHelper() = default;

//------------------------------------------------------------------------------
vtkVGClassifyInitializationHelper::~vtkVGClassifyInitializationHelper() = default;

//------------------------------------------------------------------------------
void vtkVGClassifyInitializationHelper::PostInitializeProxy(
  vtkSMProxy* proxy, vtkPVXMLElement*, vtkMTimeType)
{
  if (!proxy || !proxy->GetProperty(ScalarsProperty))
  {
    return;
  }
  std::vector<vtkSMProxy*> own;
  for (const char* name : FunctionProperties)
  {
    if (vtkSMProxy* function = OwnFunction(proxy, name))
    {
      own.push_back(function);
    }
  }
  const bool scalarsUnset = SelectedArray(proxy).empty();
  if (own.empty() && !scalarsUnset)
  {
    return;
  }

  vtkSMPropertyHelper input(proxy, "Input", /*quiet=*/true);
  auto* source = vtkSMSourceProxy::SafeDownCast(input.GetAsProxy(0));
  if (!source)
  {
    return;
  }
  const unsigned int port = input.GetOutputPort(0);
  // Only an input that has not executed lacks the array information; an executed one (the GUI
  // always, pvpython after UpdatePipeline) is not run again.
  if (source->GetDataInformation(port)->GetNumberOfPoints() == 0)
  {
    source->UpdatePipeline();
    if (scalarsUnset)
    {
      ResetToUpdatedDomainDefaults(proxy, ScalarsProperty);
    }
  }

  const std::string array = SelectedArray(proxy);
  vtkPVArrayInformation* info = array.empty()
    ? nullptr
    : source->GetDataInformation(port)->GetArrayInformation(
        array.c_str(), vtkSMPropertyHelper(proxy, ScalarsProperty).GetAsInt(3));
  if (!info || info->GetNumberOfComponents() != 1)
  {
    return;
  }
  // The classifier's own range (vtkVGClassifier: the finite range of component 0).
  double range[2];
  info->GetComponentFiniteRange(0, range);
  if (!(range[0] <= range[1]))
  {
    return;
  }
  for (vtkSMProxy* function : own)
  {
    vtkSMTransferFunctionProxy::RescaleTransferFunction(function, range[0], range[1], false);
  }
  proxy->UpdateVTKObjects();
}

//------------------------------------------------------------------------------
void vtkVGClassifyInitializationHelper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
