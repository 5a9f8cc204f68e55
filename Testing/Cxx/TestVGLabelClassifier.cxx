// Guards vtkVGLabelClassifier against disagreeing with VTK's own indexed lookup: for every
// integer label type, labels that are not contiguous, negative, at the type's limits, annotated
// as int, double, float, string or the native type, with more annotations than table values
// (the index wraps) and duplicates, every voxel must equal what
// vtkLookupTable::GetAnnotatedValueIndex + GetIndexedColor give, unlisted labels (0,0,0,0) and
// counted. Also: dense and hash lookups, 1 vs 2 threads bit-identical, float annotations that
// stand for several large labels, re-execution on a table change, progress and abort, and every
// bad input reporting an error. Windowless: runs under ASan/UBSan.
#include "vtkVGLabelClassifier.h"

#include "vtkBitArray.h"
#include "vtkCellData.h"
#include "vtkCharArray.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVariantArray.h"

#include "vgTestUtilities.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
int failures = 0;
void Expect(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cout << "FAILED: " << what << "\n";
    ++failures;
  }
}

// An image of the given VTK integer type whose voxels cycle through `labels`.
template <typename T>
vtkSmartPointer<vtkImageData> LabelImage(
  int vtkType, const std::vector<T>& labels, int nx, int ny, int nz, unsigned seed = 0)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(0.5, 1.0, 2.0);
  image->SetOrigin(-3, 4, 5);
  image->AllocateScalars(vtkType, 1);
  T* p = static_cast<T*>(image->GetScalarPointer());
  std::mt19937 random(seed);
  const vtkIdType n = image->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    p[i] = seed ? labels[random() % labels.size()] : labels[i % labels.size()];
  }
  return image;
}

// Four entries with distinct colours and opacities 1, 0.5, 0.2, 0 (alpha per label).
vtkSmartPointer<vtkLookupTable> FourEntryTable()
{
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(4);
  table->SetTableValue(0, 1.0, 0.0, 0.0, 1.0);
  table->SetTableValue(1, 0.0, 1.0, 0.0, 0.5);
  table->SetTableValue(2, 0.0, 0.0, 1.0, 0.2);
  table->SetTableValue(3, 1.0, 1.0, 0.0, 0.0);
  table->IndexedLookupOn();
  return table;
}

// What VTK's indexed lookup gives for one label: entry colour as bytes, or (0,0,0,0).
void Expected(
  vtkLookupTable* table, const vtkVariant& label, unsigned char bytes[4], float floats[4])
{
  const vtkIdType index = table->GetAnnotatedValueIndex(label);
  double rgba[4] = { 0, 0, 0, 0 };
  if (index >= 0)
  {
    table->GetIndexedColor(index, rgba);
  }
  vtkLookupTable::GetColorAsUnsignedChars(rgba, bytes);
  for (int c = 0; c < 4; ++c)
  {
    floats[c] = static_cast<float>(rgba[c]);
  }
}

// Runs the classifier and compares every voxel and the counts with VTK's lookup.
template <typename T>
void CheckAgainstVTK(
  vtkImageData* image, vtkLookupTable* table, const std::string& what, bool expectDense)
{
  vtkNew<vtkVGLabelClassifier> classifier;
  classifier->SetInputData(image);
  classifier->SetLookupTable(table);
  classifier->ComputeLabelCountsOn();
  for (int asFloat = 0; asFloat < 2; ++asFloat)
  {
    if (asFloat)
    {
      classifier->SetOutputScalarTypeToFloat();
    }
    classifier->Update();
    vtkImageData* out = classifier->GetOutput();
    vtkDataArray* rgba = out->GetPointData()->GetScalars();
    const std::string mode = what + (asFloat ? " (float)" : " (uchar)");
    Expect(rgba && rgba->GetNumberOfComponents() == 4 &&
        rgba->GetDataType() == (asFloat ? VTK_FLOAT : VTK_UNSIGNED_CHAR) &&
        rgba->GetNumberOfTuples() == image->GetNumberOfPoints(),
      mode + ": 4-component output of the chosen type, one tuple per voxel");
    if (!rgba)
    {
      continue;
    }
    Expect(out->GetExtent()[1] == image->GetExtent()[1] && out->GetSpacing()[2] == 2.0 &&
        out->GetOrigin()[0] == -3,
      mode + ": output keeps the input's structure");
    Expect(classifier->GetLastLookupDense() == (expectDense ? 1 : 0),
      mode + (expectDense ? ": dense lookup used" : ": hash lookup used"));
    const T* labels = static_cast<const T*>(image->GetScalarPointer());
    vtkIdType wrong = 0, unlisted = 0;
    std::vector<std::pair<T, vtkIdType>> histogram;
    for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
    {
      unsigned char bytes[4];
      float floats[4];
      Expected(table, vtkVariant(labels[i]), bytes, floats);
      unlisted += table->GetAnnotatedValueIndex(vtkVariant(labels[i])) < 0 ? 1 : 0;
      for (int c = 0; c < 4; ++c)
      {
        if (asFloat)
        {
          wrong += static_cast<vtkFloatArray*>(rgba)->GetValue(4 * i + c) != floats[c] ? 1 : 0;
        }
        else
        {
          wrong += static_cast<vtkUnsignedCharArray*>(rgba)->GetValue(4 * i + c) != bytes[c];
        }
      }
      bool found = false;
      for (auto& entry : histogram)
      {
        if (entry.first == labels[i])
        {
          ++entry.second;
          found = true;
        }
      }
      if (!found)
      {
        histogram.emplace_back(labels[i], 1);
      }
    }
    Expect(wrong == 0, mode + ": every voxel equals GetAnnotatedValueIndex + GetIndexedColor");
    Expect(classifier->GetNumberOfUnlistedVoxels() == unlisted,
      mode + ": unlisted voxels counted (" + std::to_string(unlisted) + ")");
    for (const auto& entry : histogram)
    {
      const bool listed = table->GetAnnotatedValueIndex(vtkVariant(entry.first)) >= 0;
      Expect(
        classifier->GetLabelVoxelCount(vtkVariant(entry.first)) == (listed ? entry.second : -1),
        mode + ": count of label " + vtkVariant(entry.first).ToString());
    }
  }
}

template <typename T>
void CheckType(int vtkType, const char* name)
{
  const T lowest = std::numeric_limits<T>::lowest();
  const T highest = std::numeric_limits<T>::max();
  const bool wide = sizeof(T) > 1;
  std::vector<T> present = { 0, 7, 42, static_cast<T>(wide ? 300 : 100), 99, lowest, highest };
  if (std::numeric_limits<T>::is_signed)
  {
    present.push_back(static_cast<T>(-5));
  }
  vtkSmartPointer<vtkLookupTable> table = FourEntryTable();
  // Six annotations for four entries: the fifth and sixth wrap to entries 0 and 1.
  table->SetAnnotation(vtkVariant(0), "int 0");
  table->SetAnnotation(vtkVariant(7.0), "double 7");
  table->SetAnnotation(vtkVariant(wide ? "300" : "100"), "string");
  table->SetAnnotation(vtkVariant(highest), "native max");
  table->SetAnnotation(vtkVariant(-5), "int -5");
  table->SetAnnotation(vtkVariant(42.0f), "float 42");
  auto image = LabelImage<T>(vtkType, present, 7, 5, 3);
  const std::string what = std::string(name);
  Expect(table->GetAnnotatedValueIndex(vtkVariant(static_cast<T>(42))) == 1,
    what + ": VTK wraps the sixth annotation to entry 1");
  // With the type's maximum annotated, wide types span too much for the dense array.
  CheckAgainstVTK<T>(image, table, what, sizeof(T) <= 2);

  // Duplicate annotated values (possible through SetAnnotations): the first one decides.
  vtkNew<vtkVariantArray> values;
  vtkNew<vtkStringArray> notes;
  for (const vtkVariant& v : { vtkVariant(7), vtkVariant(42), vtkVariant(7.0), vtkVariant(0) })
  {
    values->InsertNextValue(v);
    notes->InsertNextValue(v.ToString());
  }
  table->SetAnnotations(values, notes);
  CheckAgainstVTK<T>(image, table, what + " duplicates", true);
}

// Float annotations compare after rounding the label to float: 2^24 and 2^24 + 1 both equal
// 16777216.0f, so one annotation stands for two labels.
void CheckFloatAnnotationIntervals()
{
  std::vector<int> present = { 16777215, 16777216, 16777217, 16777218, 16777219, 16777220 };
  vtkSmartPointer<vtkLookupTable> table = FourEntryTable();
  table->SetAnnotation(vtkVariant(16777216.0f), "float 2^24");
  table->SetAnnotation(vtkVariant(16777218.0), "double 2^24 + 2");
  auto image = LabelImage<int>(VTK_INT, present, 6, 2, 1);
  Expect(table->GetAnnotatedValueIndex(vtkVariant(16777217)) == 0,
    "VTK matches label 2^24 + 1 to the float annotation 2^24");
  CheckAgainstVTK<int>(image, table, "float annotation interval", true);

  // A float annotation near 1e19 stands for 2^40 unsigned 64-bit labels: refused.
  std::vector<unsigned long long> big = { 0, 10000000000000000000ull };
  auto bigImage = LabelImage<unsigned long long>(VTK_UNSIGNED_LONG_LONG, big, 2, 1, 1);
  vtkSmartPointer<vtkLookupTable> bigTable = FourEntryTable();
  bigTable->SetAnnotation(vtkVariant(1e19f), "float 1e19");
  vtkNew<vtkVGLabelClassifier> classifier;
  vtkNew<vgtest::MessageObserver> observer;
  vgtest::ObserveErrors(classifier, observer);
  classifier->SetInputData(bigImage);
  classifier->SetLookupTable(bigTable);
  classifier->Update();
  Expect(observer->ErrorContains("stands for more than"),
    "a float annotation standing for 2^40 labels is refused");
}

// Wide, sparse labels take the hash path; the same voxels must come out.
void CheckHashPath()
{
  std::vector<long long> present = { 0, 7, -2000000000000ll, 3000000000000ll, 99, 123456789 };
  vtkSmartPointer<vtkLookupTable> table = FourEntryTable();
  table->SetAnnotation(vtkVariant(0), "zero");
  table->SetAnnotation(vtkVariant(-2000000000000ll), "very negative");
  table->SetAnnotation(vtkVariant(3000000000000ll), "very positive");
  table->SetAnnotation(vtkVariant(123456789), "int");
  auto image = LabelImage<long long>(VTK_LONG_LONG, present, 9, 4, 2);
  CheckAgainstVTK<long long>(image, table, "sparse long long labels", false);
}

// The output and counts must not depend on the number of threads (dense and hash paths).
template <typename T>
void CheckThreads(
  int vtkType, const std::vector<T>& present, vtkLookupTable* table, const std::string& what)
{
  auto image = LabelImage<T>(vtkType, present, 130, 100, 90, 12345);
  vtkNew<vtkVGLabelClassifier> one, two;
  vtkVGLabelClassifier* classifiers[2] = { one, two };
  for (int k = 0; k < 2; ++k)
  {
    classifiers[k]->SetInputData(image);
    classifiers[k]->SetLookupTable(table);
    classifiers[k]->ComputeLabelCountsOn();
    classifiers[k]->SetNumberOfThreads(k + 1);
    classifiers[k]->Update();
  }
  vtkDataArray* a = one->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* b = two->GetOutput()->GetPointData()->GetScalars();
  Expect(a && b &&
      std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
        static_cast<std::size_t>(a->GetNumberOfValues())) == 0,
    what + ": 1 and 2 threads give identical bytes");
  Expect(one->GetNumberOfUnlistedVoxels() == two->GetNumberOfUnlistedVoxels() &&
      one->GetNumberOfUnlistedVoxels() > 0,
    what + ": same unlisted count");
  bool sameCounts = one->GetNumberOfListedLabels() == two->GetNumberOfListedLabels();
  for (vtkIdType i = 0; sameCounts && i < one->GetNumberOfListedLabels(); ++i)
  {
    sameCounts = one->GetListedLabelVoxelCount(i) == two->GetListedLabelVoxelCount(i);
  }
  Expect(sameCounts, what + ": same per-label counts");
}

// A table change re-executes the filter and reaches the output.
void CheckTableChange()
{
  std::vector<short> present = { 3, 9 };
  vtkSmartPointer<vtkLookupTable> table = FourEntryTable();
  table->SetAnnotation(vtkVariant(3), "three");
  table->SetAnnotation(vtkVariant(9), "nine");
  auto image = LabelImage<short>(VTK_SHORT, present, 4, 1, 1);
  vtkNew<vtkVGLabelClassifier> classifier;
  classifier->SetInputData(image);
  classifier->SetLookupTable(table);
  classifier->Update();
  auto* rgba =
    vtkUnsignedCharArray::SafeDownCast(classifier->GetOutput()->GetPointData()->GetScalars());
  Expect(rgba && rgba->GetValue(0) == 255 && rgba->GetValue(3) == 255, "label 3 is opaque red");
  table->SetTableValue(0, 0.0, 0.0, 1.0, 0.0);
  classifier->Update();
  rgba = vtkUnsignedCharArray::SafeDownCast(classifier->GetOutput()->GetPointData()->GetScalars());
  Expect(rgba && rgba->GetValue(0) == 0 && rgba->GetValue(2) == 255 && rgba->GetValue(3) == 0,
    "after SetTableValue, label 3 is transparent blue (the map was rebuilt)");
  table->RemoveAnnotation(vtkVariant(3));
  classifier->Update();
  Expect(
    classifier->GetNumberOfUnlistedVoxels() == 2, "after RemoveAnnotation, label 3 is unlisted");
}

struct ProgressRecorder : public vtkCommand
{
  static ProgressRecorder* New()
  {
    return new ProgressRecorder;
  }
  void Execute(vtkObject* caller, unsigned long, void* data) override
  {
    const double progress = *static_cast<double*>(data);
    this->Last = progress;
    if (progress < 1.0)
    {
      this->LargestBelowOne = std::max(this->LargestBelowOne, progress);
    }
    ++this->Events;
    if (this->AbortAfterFirstBlock && progress > 0 && progress < 1)
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  }
  double Last = -1;
  double LargestBelowOne = -1;
  int Events = 0;
  bool AbortAfterFirstBlock = false;
};

void CheckProgressAndAbort()
{
  std::vector<unsigned char> present = { 1, 2 };
  auto image = LabelImage<unsigned char>(VTK_UNSIGNED_CHAR, present, 256, 128, 128); // 4 Mi
  vtkSmartPointer<vtkLookupTable> table = FourEntryTable();
  table->SetAnnotation(vtkVariant(1), "one");
  table->SetAnnotation(vtkVariant(2), "two");
  vtkNew<vtkVGLabelClassifier> classifier;
  vtkNew<ProgressRecorder> progress;
  classifier->AddObserver(vtkCommand::ProgressEvent, progress);
  classifier->SetInputData(image);
  classifier->SetLookupTable(table);
  classifier->Update();
  Expect(progress->Events >= 5 && progress->Last == 1.0 && progress->LargestBelowOne == 0.75,
    "progress reported per block of 2^20 voxels, up to 1");

  progress->AbortAfterFirstBlock = true;
  progress->Events = 0;
  progress->LargestBelowOne = -1;
  classifier->Modified();
  classifier->Update();
  auto* rgba =
    vtkUnsignedCharArray::SafeDownCast(classifier->GetOutput()->GetPointData()->GetScalars());
  const vtkIdType last = rgba ? rgba->GetNumberOfValues() - 1 : 0;
  // The executive still reports 1.0 at the end; the filter's own reports stop at 1/4.
  Expect(progress->LargestBelowOne == 0.25 && rgba && rgba->GetValue(0) == 255 &&
      rgba->GetValue(last) == 0,
    "AbortExecute stops after the block in flight; the rest of the output is zero");
}

// Each bad input must report an error with the given text (no crash, no output scalars).
void ExpectError(vtkVGLabelClassifier* classifier, const std::string& text, const std::string& what)
{
  vtkNew<vgtest::MessageObserver> observer;
  const unsigned long a = classifier->AddObserver(vtkCommand::ErrorEvent, observer);
  const unsigned long b = classifier->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  classifier->Modified();
  classifier->Update();
  Expect(observer->Errors > 0 && observer->ErrorContains(text),
    what + " reports an error containing '" + text + "' (got: " + observer->AllErrors + ")");
  Expect(!classifier->GetOutput()->GetPointData()->GetArray("RGBA"), what + ": no RGBA output");
  classifier->RemoveObserver(a);
  classifier->GetExecutive()->RemoveObserver(b);
}

/// A new classifier of `input` through `table` refuses them with an error containing `text`.
void ExpectRefused(
  vtkImageData* input, vtkLookupTable* table, const std::string& text, const std::string& what)
{
  vtkNew<vtkVGLabelClassifier> c;
  c->SetInputData(input);
  c->SetLookupTable(table);
  ExpectError(c, text, what);
}

void CheckBadInput()
{
  std::vector<int> present = { 1, 2 };
  auto good = LabelImage<int>(VTK_INT, present, 3, 3, 3);
  vtkSmartPointer<vtkLookupTable> table = FourEntryTable();
  table->SetAnnotation(vtkVariant(1), "one");

  {
    vtkNew<vtkVGLabelClassifier> c;
    c->SetInputData(good);
    ExpectError(c, "No lookup table", "no lookup table");
    // After a successful run, a failing one must not leave the old RGBA behind.
    c->SetLookupTable(table);
    c->Update();
    Expect(c->GetOutput()->GetPointData()->GetArray("RGBA") != nullptr, "a good run has output");
    c->SetLookupTable(nullptr);
    ExpectError(c, "No lookup table", "the table removed after a good run");
  }
  {
    vtkNew<vtkLookupTable> empty;
    empty->SetNumberOfTableValues(0);
    empty->SetAnnotation(vtkVariant(1), "one");
    ExpectRefused(good, empty, "no entries", "a table with no entries");
  }
  {
    vtkSmartPointer<vtkLookupTable> bare = FourEntryTable();
    ExpectRefused(good, bare, "no annotations", "a table without annotations");
  }
  for (int type : { VTK_FLOAT, VTK_DOUBLE })
  {
    vtkNew<vtkImageData> real;
    real->SetDimensions(2, 2, 2);
    real->AllocateScalars(type, 1);
    ExpectRefused(
      real, table, "must be integers", std::string(vtkImageScalarTypeNameMacro(type)) + " input");
  }
  {
    vtkNew<vtkImageData> multi;
    multi->SetDimensions(2, 2, 2);
    multi->AllocateScalars(VTK_INT, 2);
    ExpectRefused(multi, table, "one component", "2-component input");
  }
  {
    vtkNew<vtkImageData> strings;
    strings->SetDimensions(2, 2, 2);
    vtkNew<vtkStringArray> names;
    names->SetName("names");
    names->SetNumberOfValues(8);
    strings->GetPointData()->AddArray(names);
    vtkNew<vtkVGLabelClassifier> c;
    c->SetInputData(strings);
    c->SetLookupTable(table);
    c->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "names");
    ExpectError(c, "not a numeric array", "a string array");
  }
  {
    vtkNew<vtkImageData> bits;
    bits->SetDimensions(2, 2, 2);
    vtkNew<vtkBitArray> b;
    b->SetNumberOfValues(8);
    bits->GetPointData()->SetScalars(b);
    ExpectRefused(bits, table, "integer type", "a bit array");
  }
  {
    vtkNew<vtkImageData> empty;
    ExpectRefused(empty, table, "empty extent", "an empty extent");
  }
  {
    vtkNew<vtkImageData> noScalars;
    noScalars->SetDimensions(2, 2, 2);
    ExpectRefused(noScalars, table, "no label scalars", "no scalars");
  }
  {
    vtkNew<vtkImageData> cells;
    cells->SetDimensions(3, 3, 3);
    vtkNew<vtkIntArray> perCell;
    perCell->SetName("perCell");
    perCell->SetNumberOfValues(8);
    perCell->FillValue(1);
    cells->GetCellData()->AddArray(perCell);
    vtkNew<vtkVGLabelClassifier> c;
    c->SetInputData(cells);
    c->SetLookupTable(table);
    c->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "perCell");
    ExpectError(c, "point data", "cell-data labels");
  }
  {
    vtkNew<vtkVGLabelClassifier> c;
    vtkNew<vgtest::MessageObserver> observer;
    c->AddObserver(vtkCommand::ErrorEvent, observer);
    c->SetOutputScalarType(VTK_INT);
    Expect(observer->ErrorContains("VTK_UNSIGNED_CHAR or VTK_FLOAT") &&
        c->GetOutputScalarType() == VTK_UNSIGNED_CHAR,
      "an unsupported output type is refused and the setting kept");
  }
}

void CheckPrintSelf()
{
  vtkNew<vtkVGLabelClassifier> c;
  vtkSmartPointer<vtkLookupTable> table = FourEntryTable();
  c->SetLookupTable(table);
  c->SetNumberOfThreads(3);
  c->SetOutputScalarTypeToFloat();
  std::ostringstream os;
  c->PrintSelf(os, vtkIndent());
  const std::string s = os.str();
  for (const char* key : { "LookupTable: ", "vtkLookupTable, 4 entries", "OutputScalarType: float",
         "NumberOfThreads: 3", "ComputeLabelCounts: Off",
         "NumberOfUnlistedVoxels: ", "NumberOfListedLabels: ", "LastLookupDense: " })
  {
    Expect(s.find(key) != std::string::npos, std::string("PrintSelf prints '") + key + "'");
  }
}

// ParaView's categorical colour maps are vtkDiscretizableColorTransferFunctions, not
// vtkLookupTables: guards against the filter reading them any other way than VTK's indexed
// lookup (annotation -> indexed colour), e.g. through their continuous colour function.
void CheckDiscretizableTable()
{
  vtkNew<vtkDiscretizableColorTransferFunction> map;
  // A continuous function that disagrees with every indexed colour.
  map->AddRGBPoint(0.0, 0.5, 0.5, 0.5);
  map->AddRGBPoint(20.0, 0.5, 0.5, 0.5);
  map->IndexedLookupOn();
  map->SetNumberOfIndexedColors(3);
  map->SetIndexedColor(0, 1.0, 0.0, 0.0);
  map->SetIndexedColor(1, 0.0, 1.0, 0.0);
  map->SetIndexedColor(2, 0.0, 0.0, 1.0);
  map->SetAnnotation(vtkVariant(3), "three");
  map->SetAnnotation(vtkVariant(7), "seven");
  map->SetAnnotation(vtkVariant(11), "eleven");
  auto image = LabelImage<short>(VTK_SHORT, { 3, 7, 11, 5 }, 8, 6, 4);
  vtkNew<vtkVGLabelClassifier> classifier;
  vtkNew<vgtest::MessageObserver> observer;
  vgtest::ObserveErrors(classifier, observer);
  classifier->SetInputData(image);
  classifier->SetLookupTable(map);
  classifier->Update();
  vtkDataArray* rgba = classifier->GetOutput()->GetPointData()->GetScalars();
  Expect(observer->Errors == 0 && rgba && rgba->GetNumberOfComponents() == 4,
    "a vtkDiscretizableColorTransferFunction is accepted as the table");
  if (!rgba)
  {
    return;
  }
  const std::map<int, std::array<double, 4>> want = { { 3, { 255, 0, 0, 255 } },
    { 7, { 0, 255, 0, 255 } }, { 11, { 0, 0, 255, 255 } }, { 5, { 0, 0, 0, 0 } } };
  vtkDataArray* labels = image->GetPointData()->GetScalars();
  bool all = true;
  for (vtkIdType p = 0; p < labels->GetNumberOfTuples(); ++p)
  {
    const auto& w = want.at(static_cast<int>(labels->GetComponent(p, 0)));
    for (int c = 0; c < 4; ++c)
    {
      all = all && rgba->GetComponent(p, c) == w[c];
    }
  }
  Expect(all, "annotated labels get their indexed colours (opacity 1), others are transparent");
  Expect(classifier->GetNumberOfUnlistedVoxels() == labels->GetNumberOfTuples() / 4,
    "the unannotated label 5 is counted as unlisted");
  // An edit of an indexed colour re-executes.
  map->SetIndexedColor(1, 1.0, 1.0, 1.0);
  classifier->Update();
  rgba = classifier->GetOutput()->GetPointData()->GetScalars();
  Expect(rgba->GetComponent(1, 0) == 255 && rgba->GetComponent(1, 2) == 255,
    "an edited indexed colour reaches the output");
}
} // namespace

int main()
{
  CheckType<char>(VTK_CHAR, "char");
  CheckType<signed char>(VTK_SIGNED_CHAR, "signed char");
  CheckType<unsigned char>(VTK_UNSIGNED_CHAR, "unsigned char");
  CheckType<short>(VTK_SHORT, "short");
  CheckType<unsigned short>(VTK_UNSIGNED_SHORT, "unsigned short");
  CheckType<int>(VTK_INT, "int");
  CheckType<unsigned int>(VTK_UNSIGNED_INT, "unsigned int");
  CheckType<long>(VTK_LONG, "long");
  CheckType<unsigned long>(VTK_UNSIGNED_LONG, "unsigned long");
  CheckType<long long>(VTK_LONG_LONG, "long long");
  CheckType<unsigned long long>(VTK_UNSIGNED_LONG_LONG, "unsigned long long");
  CheckType<vtkIdType>(VTK_ID_TYPE, "vtkIdType");
  CheckFloatAnnotationIntervals();
  CheckHashPath();

  {
    // Dense: 40 labels from -300 to 3600 in steps of 100, every third one not annotated.
    std::vector<short> present;
    vtkSmartPointer<vtkLookupTable> table = FourEntryTable();
    for (int k = 0; k < 40; ++k)
    {
      present.push_back(static_cast<short>(-300 + 100 * k));
      if (k % 3)
      {
        table->SetAnnotation(vtkVariant(-300 + 100 * k), std::to_string(k));
      }
    }
    CheckThreads<short>(VTK_SHORT, present, table, "dense short labels");
    // Hash: the same with labels a billion apart.
    std::vector<long long> sparse;
    vtkSmartPointer<vtkLookupTable> sparseTable = FourEntryTable();
    for (int k = 0; k < 40; ++k)
    {
      sparse.push_back(1000000000ll * (k - 20));
      if (k % 3)
      {
        sparseTable->SetAnnotation(vtkVariant(1000000000ll * (k - 20)), std::to_string(k));
      }
    }
    CheckThreads<long long>(VTK_LONG_LONG, sparse, sparseTable, "sparse long long labels");
  }

  CheckTableChange();
  CheckProgressAndAbort();
  CheckBadInput();
  CheckPrintSelf();
  CheckDiscretizableTable();

  std::cout << (failures ? "FAILED" : "passed") << "\n";
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
