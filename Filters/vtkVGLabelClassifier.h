/**
 * @class   vtkVGLabelClassifier
 * @brief   Integer label volume (material tags) → 4-component RGBA through a vtkLookupTable
 *          used as a categorical (indexed) colour map.
 *
 * Each voxel's label L is looked up the way VTK's IndexedLookup defines it: the table entry is
 * `GetAnnotatedValueIndex(vtkVariant(L))` — the position of the first annotated value equal to
 * L under vtkVariant's operator== (so for a short label 7 the annotations 7, 7.0 and "7" all
 * match; for a char label the string must be the character), modulo the number of table
 * values — and the colour and opacity are that entry's `GetIndexedColor()`. Labels need not be
 * contiguous nor start at 0, and every integer VTK type is accepted (char, signed/unsigned char,
 * short, unsigned short, int, unsigned int, long, unsigned long, long long, unsigned long long,
 * vtkIdType), one component.
 *
 * Output: point scalars "RGBA" on the input's structure (extent, spacing, origin, direction),
 * non-premultiplied (colour is the table's colour, not multiplied by alpha), unsigned char
 * (default; the table's own bytes, exactly) or float (those bytes / 255: vtkLookupTable stores
 * 8-bit entries, so float output is no finer). Per-label opacity is the entry's alpha.
 *
 * Policies (each differs from, or is not decided by, vtkLookupTable::MapScalars):
 * - Labels the table does not list map to (0,0,0,0) instead of the table's NanColor; they are
 *   counted (GetNumberOfUnlistedVoxels()).
 * - The table must have annotations: in indexed lookup they are the list of labels, so a table
 *   without any is an error, as is a table with no entries (SetNumberOfTableValues(0)). The
 *   table's IndexedLookup flag itself is not consulted: this filter always looks up indexed.
 * - The table's global Alpha (a render-time blend that vtkScalarsToColors::SetAlpha changes
 *   without a Modified()) is not applied.
 * - Build() is called on the table before use, as VTK's own consumers do (so a table whose
 *   values were never set gets vtkLookupTable's default 256-colour ramp).
 * - A floating-point annotated value stands for every integer label that vtkVariant equality
 *   rounds to it; one that would stand for more than 65536 labels is refused with an error.
 *
 * Errors (vtkErrorMacro, no output): no lookup table, a table with no entries or no
 * annotations, no input scalars, a string array or other non-numeric array, floating-point or
 * bit scalars, more than one component, an empty extent, an array that is not one value per
 * point.
 *
 * The label → RGBA map is built once per change of the table (its MTime and that of its
 * arrays) and of the input's scalar type, from the annotations alone: the cost does not grow
 * with the volume. Voxels then go through a dense array indexed by label − min when the listed
 * labels span at most 65536 values (or at most 16 per listed label, up to 2^24), else a hash
 * map. The mapping is threaded with vtkSMPTools (STDThread backend); the output and the counts
 * do not depend on the number of threads. Progress is reported and AbortExecute honoured
 * between blocks of about a million voxels.
 */
#ifndef vtkVGLabelClassifier_h
#define vtkVGLabelClassifier_h

#include "VolumeGraphicsModule.h" // For export macro
#include "vtkImageAlgorithm.h"
#include "vtkVariant.h" // For the label queries

#include <memory> // For std::unique_ptr

class vtkScalarsToColors;

class VOLUMEGRAPHICS_EXPORT vtkVGLabelClassifier : public vtkImageAlgorithm
{
public:
  static vtkVGLabelClassifier* New();
  vtkTypeMacro(vtkVGLabelClassifier, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The categorical colour map: annotated values are the labels, table entries their RGBA.
   * Usually a vtkLookupTable; any vtkScalarsToColors with annotations works the same way
   * (GetAnnotatedValueIndex, GetIndexedColor, GetNumberOfAvailableColors), among them
   * vtkDiscretizableColorTransferFunction, ParaView's categorical colour maps, whose entries
   * are its indexed colours (opacity 1 unless its indexed opacities say otherwise).
   */
  virtual void SetLookupTable(vtkScalarsToColors*);
  vtkGetObjectMacro(LookupTable, vtkScalarsToColors);
  ///@}

  ///@{
  /**
   * Scalar type of the RGBA output: VTK_UNSIGNED_CHAR (default) or VTK_FLOAT; other values
   * are refused with an error and leave the setting unchanged.
   */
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
  /** Worker threads (vtkSMPTools, STDThread backend); 0 (default) means all cores. */
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Also count the voxels of every listed label (off by default; unlisted voxels are always
   * counted). Read them with GetListedLabelVoxelCount() / GetLabelVoxelCount().
   */
  vtkSetMacro(ComputeLabelCounts, bool);
  vtkGetMacro(ComputeLabelCounts, bool);
  vtkBooleanMacro(ComputeLabelCounts, bool);
  ///@}

  /** Voxels of the last execution whose label the table does not list (output (0,0,0,0)). */
  vtkGetMacro(NumberOfUnlistedVoxels, vtkIdType);

  ///@{
  /**
   * The labels of the last execution's scalar type that the table lists, in ascending order,
   * and (with ComputeLabelCounts on) how many voxels had each; counts are -1 when not computed.
   */
  vtkIdType GetNumberOfListedLabels();
  vtkVariant GetListedLabel(vtkIdType i);
  vtkIdType GetListedLabelVoxelCount(vtkIdType i);
  ///@}

  /**
   * Voxels of the last execution with this label (vtkVariant equality); 0 for a listed label
   * no voxel had, -1 when counts were not computed or the table does not list the label.
   */
  vtkIdType GetLabelVoxelCount(const vtkVariant& label);

  /** 1 when the last execution mapped voxels through the dense label array, 0 for the hash. */
  vtkGetMacro(LastLookupDense, int);

  /** Includes the lookup table's modification time. */
  vtkMTimeType GetMTime() override;

protected:
  vtkVGLabelClassifier();
  ~vtkVGLabelClassifier() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkScalarsToColors* LookupTable = nullptr;
  int OutputScalarType = VTK_UNSIGNED_CHAR;
  int NumberOfThreads = 0;
  bool ComputeLabelCounts = false;
  vtkIdType NumberOfUnlistedVoxels = 0;
  int LastLookupDense = 0;

private:
  vtkVGLabelClassifier(const vtkVGLabelClassifier&) = delete;
  void operator=(const vtkVGLabelClassifier&) = delete;

  struct Internals;

  // RequestData's steps, in the order it runs them; each reports an error and returns false
  // when the execution cannot go on.
  struct Execution;
  bool CheckTable(Execution& e);                                      // the lookup table
  bool CheckLabels(vtkInformationVector** inputVector, Execution& e); // the label array
  bool UpdateMap(Execution& e);                                       // label -> RGBA, cached
  bool MapVoxels(Execution& e);                                       // the output, the counts
  std::unique_ptr<Internals> Internal;
};

#endif
