/**
 * @class   vtkVGClassifier
 * @brief   Classification: scalar volume → RGBA through a vtkVolumeProperty's transfer
 *          functions, as a pipeline filter.
 *
 * Input: vtkImageData with 1-component point scalars of any VTK numeric type (char … double,
 * signed and unsigned; the array to process is the active point scalars unless
 * SetInputArrayToProcess names another point array). Output: the same geometry (extent,
 * origin, spacing, direction) with one 4-component point array "RGBA", unsigned char (default,
 * 0 … 255) or float (0 … 1). The output is *not* premultiplied, as VTK's colour filters
 * (vtkImageMapToColors) produce: R, G, B are component 0's colour function (RGB, or gray
 * replicated) and A its scalar opacity function — the opacity per ScalarOpacityUnitDistance,
 * with no correction for a sample distance — each clamped to [0, 1]. Other input arrays are not
 * passed on.
 *
 * The transfer functions are sampled into the core's vg::TransferTable by the same code the
 * mappers use (vtkVGTransferTable), so the filter and the mappers cannot disagree: per value
 * exact for 8- and 16-bit integers (and any integer range of at most 65536 values), otherwise
 * sized until the measured error against evaluating the VTK functions directly is at most 1e-4
 * (GetMaximumTableError() reports it). Unsigned char output adds the rounding to 8 bits, at most
 * 0.5/255. Values outside a function's nodes get what the VTK function gives there (its
 * Clamping flag, below/above-range colours).
 *
 * Gradient-magnitude opacity follows the property, as VTK's GPU ray caster does: when
 * component 0 has a gradient opacity function (vtkVolumeProperty::SetGradientOpacity) and
 * DisableGradientOpacity is off, A is multiplied by that function of |∇s|. The gradient is
 * VTK's own vtkImageGradient (3D central differences, HandleBoundaries on: at the image border
 * the outside neighbour is the border voxel itself), in scalar units per world unit through the
 * image spacing; the direction matrix is not applied (vtkImageGradient ignores it, and a
 * rotation does not change the magnitude). A voxel next to a non-finite one has no defined
 * gradient: it keeps its colour and gets A = 0.
 *
 * Non-finite voxels (NaN, ±Inf) become (0, 0, 0, 0) and are counted
 * (GetNumberOfNonFiniteVoxels()).
 *
 * Threads: vtkSMPTools with the STDThread backend (ParaView's VTK defaults to Sequential), at
 * most NumberOfThreads (0 = all). Every voxel is computed on its own, so the output is the same
 * bit for bit for any number of threads. The volume is processed in slabs of z slices (about
 * 2^18 voxels each): after each slab the filter reports progress (UpdateProgress) and stops if
 * AbortExecute is set, leaving the slabs it did not reach transparent (all zero).
 *
 * A re-execution (a new transfer function, say) writes into the previous output array when
 * nothing outside the pipeline holds it any more, so it touches no new memory; with the output's
 * ReleaseDataFlag on, no array is kept.
 *
 * Errors (vtkErrorMacro, empty output): no property; a property without a colour or scalar
 * opacity function (the placeholders vtkVolumeProperty creates count as none), with empty
 * functions or a non-positive unit distance; an empty input; no scalars; a non-numeric array
 * (vtkStringArray …); scalars with more than one component; cell scalars.
 */
#ifndef vtkVGClassifier_h
#define vtkVGClassifier_h

#include "VolumeGraphicsModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <memory> // For std::unique_ptr

class vtkColorTransferFunction;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

class VOLUMEGRAPHICS_EXPORT vtkVGClassifier : public vtkImageAlgorithm
{
public:
  static vtkVGClassifier* New();
  vtkTypeMacro(vtkVGClassifier, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The property whose component 0 classifies the scalars. Its MTime is part of this
   * filter's. */
  virtual void SetVolumeProperty(vtkVolumeProperty* property);
  vtkGetObjectMacro(VolumeProperty, vtkVolumeProperty);
  ///@}

  ///@{
  /**
   * For pipelines that hold transfer functions rather than a vtkVolumeProperty (ParaView's
   * "VG Classify" filter, whose colour map and opacity function are separate proxies): set
   * component 0's colour or scalar-opacity function of a property this filter owns, and make
   * that owned property the VolumeProperty. A later SetVolumeProperty() replaces it; calling
   * either setter again switches back to the owned property, which keeps both functions.
   * nullptr removes the function, and the next execution then reports it missing. The getters
   * return what these setters were last given (nullptr if never), without creating anything.
   * The owned property's ScalarOpacityUnitDistance is 1 (the classifier does not use it).
   */
  virtual void SetColorTransferFunction(vtkColorTransferFunction* color);
  vtkColorTransferFunction* GetColorTransferFunction();
  virtual void SetScalarOpacityFunction(vtkPiecewiseFunction* opacity);
  vtkPiecewiseFunction* GetScalarOpacityFunction();
  ///@}

  ///@{
  /** VTK_UNSIGNED_CHAR (default; 0 … 255, rounded to nearest) or VTK_FLOAT (0 … 1). */
  virtual void SetOutputScalarType(int type);
  vtkGetMacro(OutputScalarType, int);
  void SetOutputScalarTypeToUnsignedChar()
  {
    this->SetOutputScalarType(VTK_UNSIGNED_CHAR);
  }
  void SetOutputScalarTypeToFloat()
  {
    this->SetOutputScalarType(VTK_FLOAT);
  }
  ///@}

  ///@{
  /** At most this many threads (0, the default: all the machine has). The output does not
   * depend on it. */
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /** NaN and ±Inf voxels of the last execution (they are output as (0, 0, 0, 0)). */
  vtkGetMacro(NumberOfNonFiniteVoxels, vtkIdType);

  ///@{
  /**
   * The transfer-function table of the last execution: its entry count, whether it is exact per
   * value (integer data), and its maximum error against the VTK functions (colour and opacity
   * channels, in [0, 1] units; see vtkVGTransferTable).
   */
  vtkIdType GetNumberOfTableEntries();
  bool GetTableExactPerValue();
  double GetMaximumTableError();
  ///@}

  ///@{
  /** Whether the last execution applied gradient-magnitude opacity, and the maximum error of
   * the gradient opacity table. */
  vtkGetMacro(UsedGradientOpacity, bool);
  double GetMaximumGradientOpacityTableError();
  ///@}

  /** Includes the volume property's MTime. */
  vtkMTimeType GetMTime() override;

protected:
  vtkVGClassifier();
  ~vtkVGClassifier() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkVolumeProperty* VolumeProperty = nullptr;
  int OutputScalarType = VTK_UNSIGNED_CHAR;
  int NumberOfThreads = 0;
  vtkIdType NumberOfNonFiniteVoxels = 0;
  bool UsedGradientOpacity = false;

private:
  vtkVGClassifier(const vtkVGClassifier&) = delete;
  void operator=(const vtkVGClassifier&) = delete;

  struct Internals;

  // RequestData's steps, in the order it runs them; each reports an error and returns false
  // when the execution cannot go on.
  struct Execution;
  bool CheckInput(vtkInformationVector** inputVector, vtkInformation* outInfo, Execution& e);
  bool UpdateTables(Execution& e);  // the mappers' transfer table, gradient opacity
  void PrepareOutput(Execution& e); // geometry and the RGBA array (reused when possible)
  bool ClassifySlabs(Execution& e); // gradients and classification, slab by slab
  std::unique_ptr<Internals> Internal;
};

#endif
