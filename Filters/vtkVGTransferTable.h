/**
 * @class   vtkVGTransferTable
 * @brief   The one place where a vtkVolumeProperty's transfer functions become the core's
 *          vg::TransferTable, for vtkVGClassifier and the mappers alike.
 *
 * Private to the module (neither installed nor wrapped). Update() validates component 0 of a
 * vtkVolumeProperty (RGB or gray colour function, scalar opacity function,
 * ScalarOpacityUnitDistance), and samples it into a vg::TransferTable for scalars of a given
 * VTK type whose finite values lie in a given range; it rebuilds only when the property (or
 * one of its functions), the type, the range or a setting of this object changed. So the
 * filter and the mappers, given the same property and data, look up the very same table.
 *
 * Resolution (vg::BuildTransferTable does the work):
 * - integer types whose range holds at most 65536 values (every 8- and 16-bit range): one
 *   entry per value, exact at every value the data can hold (colours stored as float);
 * - everything else (float, double, wide integer ranges): entries over the part of the data
 *   range where the functions have nodes (outside it every VTK function is constant, and gets
 *   an out-of-range entry of its own, so a Clamping-off jump is exact), 4096 cells doubled
 *   until the error measured against evaluating the VTK functions directly — at every cell
 *   midpoint, every node, every segment's midpoint position and both ends of the data range —
 *   is at most Tolerance (1e-4), or 2^20 cells. GetMaximumTableError() reports the measure.
 *
 * Values outside a function's nodes are whatever the VTK function returns there (its Clamping
 * flag, below/above-range colours): every entry is the VTK function evaluated at the entry's
 * scalar, never an extrapolation. Colours and opacities are clamped to [0, 1].
 *
 * Gradient-magnitude opacity (UpdateGradientOpacity) gets a table of its own over the gradient
 * opacity function's nodes, with the same sizing rule.
 */
#ifndef vtkVGTransferTable_h
#define vtkVGTransferTable_h

#include "VolumeGraphicsModule.h" // For export macro
#include "vgTransferTable.h"      // For vg::TransferTable
#include "vtkObject.h"
#include "vtkTimeStamp.h" // For vtkTimeStamp

#include <string> // For std::string

class vtkColorTransferFunction;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

class VOLUMEGRAPHICS_EXPORT vtkVGTransferTable : public vtkObject
{
public:
  static vtkVGTransferTable* New();
  vtkTypeMacro(vtkVGTransferTable, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Makes GetTable() the table of component 0 of `property` for scalars of VTK type
   * `scalarType` whose finite values lie in finiteRange[0] … finiteRange[1] (as
   * vtkDataArray::GetFiniteRange gives; an empty range, min > max, means "no finite value" and
   * is treated as [0, 0]). Rebuilds only when something it depends on changed; a rebuild
   * resets the step correction (call SetStep again). Returns false, leaving the previous table
   * in place, when the property cannot be used: GetLastError() says why, in a sentence the
   * caller reports with vtkErrorMacro.
   */
  bool Update(vtkVolumeProperty* property, int scalarType, const double finiteRange[2]);

  /// Why the last Update (or UpdateGradientOpacity) failed; empty after a success.
  const std::string& GetLastError() const
  {
    return this->LastError;
  }

  ///@{
  /**
   * The table Update built. Non-const for SetStep; prefer this object's SetStep, which skips
   * the work when neither the step nor the model changed since the last build.
   */
  vg::TransferTable& GetTable()
  {
    return this->Table;
  }
  const vg::TransferTable& GetTable() const
  {
    return this->Table;
  }
  ///@}

  /// Corrects the table's opacities for a step of stepOverUnitDistance (Δs / u) with the exact
  /// or the Taylor model (vg::TransferTable::SetStep), unless that is what it holds already.
  void SetStep(double stepOverUnitDistance, bool exact);

  /// ScalarOpacityUnitDistance of component 0 at the last successful Update (u, world units).
  double GetUnitDistance() const
  {
    return this->UnitDistance;
  }

  ///@{
  /** What the last build gave: entries, whether it is exact per value, its measured error. */
  std::size_t GetNumberOfEntries() const
  {
    return this->Report.Entries;
  }
  bool GetExactPerValue() const
  {
    return this->Report.ExactPerValue;
  }
  double GetMaximumTableError() const
  {
    return this->Report.MaximumError;
  }
  bool GetWithinTolerance() const
  {
    return this->Report.WithinTolerance;
  }
  ///@}

  /// How many times Update has (re)built the table: for tests of the MTime cache.
  vtkGetMacro(NumberOfBuilds, vtkIdType);

  ///@{
  /**
   * Sizing of adaptive tables (see the class description): the error to reach, the first and
   * the largest cell counts. Changing one rebuilds at the next Update.
   */
  virtual void SetTolerance(double value);
  vtkGetMacro(Tolerance, double);
  vtkSetClampMacro(InitialNumberOfCells, vtkIdType, 1, vtkIdType(1) << 26);
  vtkGetMacro(InitialNumberOfCells, vtkIdType);
  vtkSetClampMacro(MaximumNumberOfCells, vtkIdType, 1, vtkIdType(1) << 26);
  vtkGetMacro(MaximumNumberOfCells, vtkIdType);
  ///@}

  /**
   * Checks component 0 of a property as Update does; returns the error sentence, or an empty
   * string when the property is usable. A function vtkVolumeProperty created on its own (when
   * none was set it returns a placeholder: opacity 1, or a black-to-white ramp, over
   * [0, 1024]) counts as missing. A node with a non-finite position, value, midpoint or
   * sharpness in the colour, scalar-opacity or (applied) gradient-opacity function is refused
   * (docs/input-policy.md): every mapper and the classifier check through here. With
   * `needsColor` false (dependent RGBA input, whose colour is the data's) the colour function is
   * not checked: it is not used.
   */
  static std::string CheckProperty(vtkVolumeProperty* property, bool needsColor = true);

  /**
   * True when component 0's gradient opacity applies: a gradient opacity function was set
   * (vtkVolumeProperty::HasGradientOpacity) and DisableGradientOpacity is off — the rule of
   * VTK's GPU ray caster — and the function is not 1 at every magnitude (Clamping on and every
   * node 1, such as the placeholder vtkVolumeProperty::GetGradientOpacity creates when asked
   * for a function none was set, which VTK's own mappers do on every render). Such a function
   * multiplies every sample by exactly 1, so it is not applied and no gradient is computed for
   * it; the one difference is that a sample whose gradient is not finite (next to a NaN voxel),
   * which a gradient opacity drops, is kept.
   */
  static bool UsesGradientOpacity(vtkVolumeProperty* property);

  /**
   * Builds (when it changed) the table of component 0's gradient opacity function over
   * gradient magnitudes >= 0: GetGradientOpacityTable().ClassifyScalar(|∇s|).A is the factor.
   * Returns false with GetLastError() set when the property has no usable gradient opacity
   * function (see UsesGradientOpacity) or it has no points.
   */
  bool UpdateGradientOpacity(vtkVolumeProperty* property);
  const vg::TransferTable& GetGradientOpacityTable() const
  {
    return this->GradientTable;
  }
  double GetMaximumGradientOpacityTableError() const
  {
    return this->GradientReport.MaximumError;
  }
  std::size_t GetNumberOfGradientOpacityEntries() const
  {
    return this->GradientReport.Entries;
  }

protected:
  vtkVGTransferTable() = default;
  ~vtkVGTransferTable() override = default;

  vg::TableOptions Options() const;

  double Tolerance = 1e-4;
  vtkIdType InitialNumberOfCells = 4096;
  vtkIdType MaximumNumberOfCells = vtkIdType(1) << 20;
  vtkIdType NumberOfBuilds = 0;

private:
  vtkVGTransferTable(const vtkVGTransferTable&) = delete;
  void operator=(const vtkVGTransferTable&) = delete;

  std::string LastError;

  vg::TransferTable Table;
  vg::TableReport Report;
  double UnitDistance = 1.0;
  // What the table was built from.
  vtkTimeStamp BuildTime;
  const void* BuiltProperty = nullptr;
  const void* BuiltOpacity = nullptr;
  const void* BuiltColor = nullptr;
  int BuiltScalarType = -1;
  double BuiltRange[2] = { 0, 0 };
  // The step correction the table holds (a negative step: none since the last build).
  double Step = -1;
  bool StepExact = true;

  vg::TransferTable GradientTable;
  vg::TableReport GradientReport;
  vtkTimeStamp GradientBuildTime;
  const void* BuiltGradientProperty = nullptr;
  const void* BuiltGradientFunction = nullptr;
};

#endif
