/**
 * @class   vtkVGClassifyInitializationHelper
 * @brief   gives "VG Classify"'s own colour map and opacity function the classified array's range
 *
 * The filter's own colour map and opacity function (the proxies its ColorMap and
 * OpacityFunction domains create) start as ParaView's defaults over [0, 1]. ParaView's domain
 * defaults rescale the opacity function to the array's range when the proxy is initialized
 * (RangedTransferFunctionDomain), but only if the input has executed (the GUI always updates a
 * filter's input first, pvpython does not), and nothing rescales a colour map: the ParaView 5.11
 * RangedTransferFunctionDomain creates piecewise functions only.
 *
 * Named in the proxy's XML hints (<InitializationHelper class="vtkVGClassifyInitializationHelper"/>),
 * this runs when vtkSMParaViewPipelineController::PostInitializeProxy() has applied the domain
 * defaults. If Scalars is unset or a function is still the filter's own: an input that has not
 * executed is updated (then Scalars, if still unset, gets its domain default, the input's point
 * scalars), and each function that is still the filter's own is rescaled to the selected array's
 * finite range, the range vtkVGClassifier tabulates. A colour map or opacity function the user
 * gave (e.g. GetColorTransferFunction('scalars')) is not the filter's own and is used as given.
 */
#ifndef vtkVGClassifyInitializationHelper_h
#define vtkVGClassifyInitializationHelper_h

#include "VolumeGraphicsServerManagerModule.h" // For export macro
#include "vtkSMProxyInitializationHelper.h"

class VOLUMEGRAPHICSSERVERMANAGER_EXPORT vtkVGClassifyInitializationHelper
  : public vtkSMProxyInitializationHelper
{
public:
  static vtkVGClassifyInitializationHelper* New();
  vtkTypeMacro(vtkVGClassifyInitializationHelper, vtkSMProxyInitializationHelper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void PostInitializeProxy(
    vtkSMProxy* proxy, vtkPVXMLElement* xml, vtkMTimeType initializationTimeStamp) override;

protected:
  vtkVGClassifyInitializationHelper();
  ~vtkVGClassifyInitializationHelper() override;

private:
  vtkVGClassifyInitializationHelper(const vtkVGClassifyInitializationHelper&) = delete;
  void operator=(const vtkVGClassifyInitializationHelper&) = delete;
};

#endif
