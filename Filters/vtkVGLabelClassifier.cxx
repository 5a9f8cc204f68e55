#include "vtkVGLabelClassifier.h"

#include "vtkAbstractArray.h"
#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLookupTable.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace
{
// Dense lookup (an array indexed by label - min) when the listed labels span at most this many
// values, or at most DensePerLabel values per listed label up to DenseSpanMax; else a hash map.
constexpr std::uint64_t DenseSpanAlways = std::uint64_t(1) << 16;
constexpr std::uint64_t DenseSpanMax = std::uint64_t(1) << 24;
constexpr std::uint64_t DensePerLabel = 16;
// A floating-point annotated value may stand for an interval of integer labels (all those that
// round to it); wider intervals than this are refused.
constexpr std::uint64_t MaxLabelsPerAnnotation = std::uint64_t(1) << 16;
// Voxels per block between progress reports and abort checks.
constexpr vtkIdType BlockVoxels = vtkIdType(1) << 20;

// The label -> RGBA map of one table for one label type. Slot i holds the i-th listed label in
// ascending order; slot Labels.size() is the unlisted slot, (0,0,0,0).
struct LabelMapBase
{
  virtual ~LabelMapBase() = default;
  std::vector<vtkVariant> Labels;
  std::vector<std::array<unsigned char, 4>> Bytes;
  std::vector<std::array<float, 4>> Floats;
  bool Dense = true;
  std::string Error; // set when the table cannot be turned into a map
};

template <typename T>
struct LabelMap : LabelMapBase
{
  using U = std::make_unsigned_t<T>;
  T Min = 0;
  std::uint64_t Span = 0; // entries of DenseSlots
  std::vector<std::uint32_t> DenseSlots;
  std::unordered_map<T, std::uint32_t> HashSlots;
  std::uint32_t Unlisted = 0;

  std::uint32_t DenseSlot(T v) const
  {
    // Modular unsigned difference: no overflow for any pair of labels of any width.
    const std::uint64_t offset = static_cast<U>(static_cast<U>(v) - static_cast<U>(this->Min));
    return offset < this->Span ? this->DenseSlots[offset] : this->Unlisted;
  }
  std::uint32_t HashSlot(T v) const
  {
    const auto it = this->HashSlots.find(v);
    return it == this->HashSlots.end() ? this->Unlisted : it->second;
  }
};

template <typename T>
bool InRange(std::int64_t a)
{
  if (std::is_signed<T>::value)
  {
    return a >= static_cast<std::int64_t>(std::numeric_limits<T>::min()) &&
      a <= static_cast<std::int64_t>(std::numeric_limits<T>::max());
  }
  return a >= 0 &&
    static_cast<std::uint64_t>(a) <= static_cast<std::uint64_t>(std::numeric_limits<T>::max());
}

template <typename T>
bool InRange(std::uint64_t a)
{
  return a <= static_cast<std::uint64_t>(std::numeric_limits<T>::max());
}

/// Appends label c to `out` if VTK's own comparison matches it with `value` and it is not
/// listed yet.
template <typename T>
void OfferLabel(const vtkVariant& value, T c, std::vector<T>& out)
{
  if (value == vtkVariant(c) && std::find(out.begin(), out.end(), c) == out.end())
  {
    out.push_back(c);
  }
}

/// A string is compared with the label's ToString(): its decimal form, or for 1-byte types
/// possibly the character itself. Both readings are offered.
template <typename T>
void AppendStringLabels(const vtkVariant& value, std::vector<T>& out)
{
  const std::string s = value.ToString();
  if (s.size() == 1 && sizeof(T) == 1)
  {
    OfferLabel(value, static_cast<T>(s[0]), out);
  }
  if (s.empty())
  {
    return;
  }
  char* end = nullptr;
  errno = 0;
  const long long a = std::strtoll(s.c_str(), &end, 10);
  if (errno == 0 && end && *end == '\0' && InRange<T>(static_cast<std::int64_t>(a)))
  {
    OfferLabel(value, static_cast<T>(a), out);
  }
  errno = 0;
  const unsigned long long b = std::strtoull(s.c_str(), &end, 10);
  if (errno == 0 && end && *end == '\0' && s[0] != '-' && InRange<T>(static_cast<std::uint64_t>(b)))
  {
    OfferLabel(value, static_cast<T>(b), out);
  }
}

/// Labels are compared after conversion to float (double): rounding is monotone, so the labels
/// equal to f form one interval, which holds the in-range integer nearest to f when it is not
/// empty. Start there and widen while labels still compare equal. False (with `error`) when
/// the interval holds more than MaxLabelsPerAnnotation labels.
template <typename T>
bool AppendFloatLabels(const vtkVariant& value, std::vector<T>& out, std::string& error)
{
  auto matches = [&](T c)
  {
    return value == vtkVariant(c);
  };
  const double f = value.ToDouble();
  if (!std::isfinite(f))
  {
    return true;
  }
  const T lowest = std::numeric_limits<T>::min();
  const T highest = std::numeric_limits<T>::max();
  const double lo = static_cast<double>(lowest);                              // 0 or -2^k: exact
  const double hiExclusive = std::ldexp(1.0, std::numeric_limits<T>::digits); // max + 1
  T start = f <= lo ? lowest : (f >= hiExclusive ? highest : static_cast<T>(std::floor(f)));
  if (!matches(start))
  {
    if (start == highest || !matches(static_cast<T>(start + 1)))
    {
      return true;
    }
    start = static_cast<T>(start + 1);
  }
  T first = start, last = start;
  std::uint64_t count = 1;
  while (first != lowest && matches(static_cast<T>(first - 1)))
  {
    first = static_cast<T>(first - 1);
    ++count;
    if (count > MaxLabelsPerAnnotation)
    {
      break;
    }
  }
  while (count <= MaxLabelsPerAnnotation && last != highest && matches(static_cast<T>(last + 1)))
  {
    last = static_cast<T>(last + 1);
    ++count;
  }
  if (count > MaxLabelsPerAnnotation)
  {
    std::ostringstream message;
    message.precision(17);
    message << "The annotated value " << f << " stands for more than " << MaxLabelsPerAnnotation
            << " labels of the input's type (all round to it); "
            << "annotate integer labels with integer values.";
    error = message.str();
    return false;
  }
  for (T c = first;; c = static_cast<T>(c + 1))
  {
    out.push_back(c); // matched while widening; distinct by construction
    if (c == last)
    {
      break;
    }
  }
  return true;
}

/**
 * Appends to `out` every label c of type T with `value == vtkVariant(c)`, the comparison that
 * vtkScalarsToColors::GetAnnotatedValueIndex makes. Candidates come from the value and each is
 * confirmed with vtkVariant's own operator==, so nothing is listed that VTK would not match;
 * each case says why no label VTK would match is missed. Returns false (with `error`) for a
 * floating-point value that stands for more than MaxLabelsPerAnnotation labels.
 */
template <typename T>
bool AppendEqualLabels(const vtkVariant& value, std::vector<T>& out, std::string& error)
{
  if (!value.IsValid() || value.IsVTKObject())
  {
    return true; // equal to no number
  }
  if (value.IsString())
  {
    AppendStringLabels(value, out);
    return true;
  }
  if (value.IsFloat() || value.IsDouble())
  {
    return AppendFloatLabels(value, out, error);
  }
  // Integer values compare numerically (signed against unsigned correctly): the value itself,
  // read as signed and as unsigned, is the only candidate.
  bool valid = false;
  const vtkTypeInt64 a = value.ToTypeInt64(&valid);
  if (valid && InRange<T>(static_cast<std::int64_t>(a)))
  {
    OfferLabel(value, static_cast<T>(a), out);
  }
  const vtkTypeUInt64 b = value.ToTypeUInt64(&valid);
  if (valid && InRange<T>(static_cast<std::uint64_t>(b)))
  {
    OfferLabel(value, static_cast<T>(b), out);
  }
  return true;
}

// Builds the map for label type T: annotation j stands for the labels equal to it, and the
// first annotation equal to a label decides its entry (j modulo the number of table values),
// as in vtkScalarsToColors::GetAnnotatedValueIndexInternal; the colour is GetIndexedColor().
template <typename T>
std::unique_ptr<LabelMapBase> BuildLabelMap(vtkScalarsToColors* table)
{
  auto map = std::unique_ptr<LabelMap<T>>(new LabelMap<T>);
  vtkAbstractArray* values = table->GetAnnotatedValues();
  const vtkIdType numberOfValues = values ? values->GetMaxId() + 1 : 0;
  const vtkIdType numberOfColors = table->GetNumberOfAvailableColors();
  std::map<T, vtkIdType> entryOfLabel;
  std::vector<T> equal;
  for (vtkIdType j = 0; j < numberOfValues; ++j)
  {
    equal.clear();
    if (!AppendEqualLabels<T>(values->GetVariantValue(j), equal, map->Error))
    {
      return map;
    }
    const vtkIdType entry = numberOfColors > 0 ? j % numberOfColors : j;
    for (T c : equal)
    {
      entryOfLabel.emplace(c, entry); // keeps the first annotation's entry
    }
  }

  for (const auto& labelEntry : entryOfLabel)
  {
    double rgba[4];
    table->GetIndexedColor(labelEntry.second, rgba);
    std::array<unsigned char, 4> bytes;
    std::array<float, 4> floats;
    for (int c = 0; c < 4; ++c)
    {
      const double v = std::min(std::max(rgba[c], 0.0), 1.0);
      // vtkLookupTable::GetColorAsUnsignedChars' rounding: the table's own bytes come back.
      bytes[c] = static_cast<unsigned char>(v * 255.0 + 0.5);
      floats[c] = static_cast<float>(v);
    }
    map->Labels.emplace_back(labelEntry.first);
    map->Bytes.push_back(bytes);
    map->Floats.push_back(floats);
  }
  map->Unlisted = static_cast<std::uint32_t>(entryOfLabel.size());
  map->Bytes.push_back({ { 0, 0, 0, 0 } });
  map->Floats.push_back({ { 0.f, 0.f, 0.f, 0.f } });

  if (entryOfLabel.empty())
  {
    map->Dense = true; // Span 0: every voxel is unlisted
    return map;
  }
  using U = typename LabelMap<T>::U;
  const T lowest = entryOfLabel.begin()->first;
  const T highest = entryOfLabel.rbegin()->first;
  const std::uint64_t spanMinusOne =
    static_cast<U>(static_cast<U>(highest) - static_cast<U>(lowest));
  const std::uint64_t labels = entryOfLabel.size();
  map->Dense = spanMinusOne < DenseSpanAlways ||
    (spanMinusOne < DenseSpanMax && spanMinusOne < DensePerLabel * labels);
  std::uint32_t slot = 0;
  if (map->Dense)
  {
    map->Min = lowest;
    map->Span = spanMinusOne + 1;
    map->DenseSlots.assign(map->Span, map->Unlisted);
    for (const auto& labelEntry : entryOfLabel)
    {
      map->DenseSlots[static_cast<U>(static_cast<U>(labelEntry.first) - static_cast<U>(lowest))] =
        slot++;
    }
  }
  else
  {
    map->HashSlots.reserve(entryOfLabel.size());
    for (const auto& labelEntry : entryOfLabel)
    {
      map->HashSlots.emplace(labelEntry.first, slot++);
    }
  }
  return map;
}

// Maps [begin, end) of the labels into 4-per-voxel output, counting unlisted voxels (counts[0])
// or every slot (counts[slot]).
template <bool CountAll, bool Dense, typename Range, typename T, typename OutT>
void MapBlock(const Range& labels, const LabelMap<T>& map, const std::array<OutT, 4>* colors,
  OutT* out, std::vector<vtkIdType>& counts)
{
  vtkIdType unlisted = 0;
  for (const T v : labels)
  {
    const std::uint32_t slot = Dense ? map.DenseSlot(v) : map.HashSlot(v);
    const std::array<OutT, 4>& rgba = colors[slot];
    out[0] = rgba[0];
    out[1] = rgba[1];
    out[2] = rgba[2];
    out[3] = rgba[3];
    out += 4;
    if (CountAll)
    {
      ++counts[slot];
    }
    else
    {
      unlisted += slot == map.Unlisted ? 1 : 0;
    }
  }
  if (!CountAll)
  {
    counts[0] += unlisted;
  }
}

struct MapContext
{
  vtkVGLabelClassifier* Self = nullptr;
  const LabelMapBase* Map = nullptr;
  void* Output = nullptr; // unsigned char or float, 4 per voxel
  bool Float = false;
  bool CountAll = false;
  int Threads = 0;
  bool Aborted = false;
  std::vector<vtkIdType> Counts; // per slot (CountAll) or just the unlisted count
};

struct MapWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, MapContext& ctx)
  {
    using T = vtk::GetAPIType<ArrayT>;
    const LabelMap<T>& map = static_cast<const LabelMap<T>&>(*ctx.Map);
    if (ctx.Float)
    {
      this->Run<T>(array, map, map.Floats.data(), static_cast<float*>(ctx.Output), ctx);
    }
    else
    {
      this->Run<T>(array, map, map.Bytes.data(), static_cast<unsigned char*>(ctx.Output), ctx);
    }
  }

  template <typename T, typename ArrayT, typename OutT>
  void Run(ArrayT* array, const LabelMap<T>& map, const std::array<OutT, 4>* colors, OutT* output,
    MapContext& ctx)
  {
    const vtkIdType n = array->GetNumberOfValues();
    const std::size_t countSize = ctx.CountAll ? map.Labels.size() + 1 : 1;
    vtkSMPThreadLocal<std::vector<vtkIdType>> localCounts;
    auto block = [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<vtkIdType>& counts = localCounts.Local();
      if (counts.empty())
      {
        counts.assign(countSize, 0);
      }
      const auto labels = vtk::DataArrayValueRange<1>(array, begin, end);
      OutT* out = output + 4 * begin;
      if (ctx.CountAll)
      {
        map.Dense ? MapBlock<true, true>(labels, map, colors, out, counts)
                  : MapBlock<true, false>(labels, map, colors, out, counts);
      }
      else
      {
        map.Dense ? MapBlock<false, true>(labels, map, colors, out, counts)
                  : MapBlock<false, false>(labels, map, colors, out, counts);
      }
    };
    ctx.Counts.assign(countSize, 0);
    // ParaView's VTK defaults to the Sequential SMP backend: ask for threads explicitly. The
    // thread-local counts are read inside the scope, where their backend is the one in use.
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ ctx.Threads, "STDThread", false },
      [&]()
      {
        vtkIdType done = 0;
        while (done < n)
        {
          if (ctx.Self->GetAbortExecute())
          {
            ctx.Aborted = true;
            std::fill(output + 4 * done, output + 4 * n, OutT(0));
            break;
          }
          const vtkIdType end = std::min(n, done + BlockVoxels);
          vtkSMPTools::For(done, end, 1 << 14, block);
          done = end;
          ctx.Self->UpdateProgress(static_cast<double>(done) / static_cast<double>(n));
        }
        for (const std::vector<vtkIdType>& counts : localCounts)
        {
          for (std::size_t s = 0; s < counts.size(); ++s)
          {
            ctx.Counts[s] += counts[s];
          }
        }
      });
  }
};

struct BuildWorker
{
  template <typename ArrayT>
  void operator()(ArrayT*, vtkScalarsToColors* table, std::unique_ptr<LabelMapBase>& map)
  {
    map = BuildLabelMap<vtk::GetAPIType<ArrayT>>(table);
  }
};

using LabelDispatch = vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Integrals>;

// The time the table last changed, its byte table and annotation arrays included (they can be
// edited through their getters without the table's own Modified()).
vtkMTimeType TableTime(vtkScalarsToColors* table)
{
  vtkMTimeType t = table->GetMTime();
  vtkLookupTable* lut = vtkLookupTable::SafeDownCast(table);
  if (lut && lut->GetTable())
  {
    t = std::max(t, lut->GetTable()->GetMTime());
  }
  if (table->GetAnnotatedValues())
  {
    t = std::max(t, table->GetAnnotatedValues()->GetMTime());
  }
  return t;
}

const char* TypeName(int type)
{
  switch (type)
  {
    case VTK_UNSIGNED_CHAR:
      return "unsigned char";
    case VTK_FLOAT:
      return "float";
    default:
      return "unsupported";
  }
}
} // namespace

struct vtkVGLabelClassifier::Internals
{
  std::unique_ptr<LabelMapBase> Map;
  const vtkScalarsToColors* MapTable = nullptr; // identity only, never dereferenced
  vtkMTimeType MapTableTime = 0;
  int MapScalarType = -1;
  std::vector<vtkIdType> LabelCounts; // per listed label of the last execution; empty if off
};

vtkStandardNewMacro(vtkVGLabelClassifier);
vtkCxxSetObjectMacro(vtkVGLabelClassifier, LookupTable, vtkScalarsToColors);

//------------------------------------------------------------------------------
vtkVGLabelClassifier::vtkVGLabelClassifier()
  : Internal(new Internals)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkVGLabelClassifier::~vtkVGLabelClassifier()
{
  this->SetLookupTable(nullptr);
}

//------------------------------------------------------------------------------
void vtkVGLabelClassifier::SetOutputScalarType(int type)
{
  if (type != VTK_UNSIGNED_CHAR && type != VTK_FLOAT)
  {
    vtkErrorMacro("Output scalar type must be VTK_UNSIGNED_CHAR or VTK_FLOAT, not " << type << ".");
    return;
  }
  if (this->OutputScalarType != type)
  {
    this->OutputScalarType = type;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkVGLabelClassifier::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->LookupTable)
  {
    t = std::max(t, TableTime(this->LookupTable));
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkVGLabelClassifier::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, this->OutputScalarType, 4);
  return 1;
}

//------------------------------------------------------------------------------
/// One execution of RequestData: what its steps find, in the order they run.
struct vtkVGLabelClassifier::Execution
{
  vtkImageData* Input = nullptr;
  vtkImageData* Output = nullptr;
  vtkScalarsToColors* Table = nullptr;
  vtkDataArray* Labels = nullptr;
};

//------------------------------------------------------------------------------
int vtkVGLabelClassifier::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Execution e;
  e.Input = vtkImageData::GetData(inputVector[0]);
  e.Output = vtkImageData::GetData(outputVector);
  this->NumberOfUnlistedVoxels = 0;
  this->Internal->LabelCounts.clear();
  if (!e.Input || !e.Output)
  {
    vtkErrorMacro("No input image.");
    return 0;
  }
  if (this->CheckTable(e) && this->CheckLabels(inputVector, e) && this->UpdateMap(e) &&
    this->MapVoxels(e))
  {
    return 1;
  }
  // A failed execution leaves an empty output, not the previous one's scalars (which
  // vtkImageData keeps across executions for reuse).
  e.Output->Initialize();
  return 0;
}

//------------------------------------------------------------------------------
bool vtkVGLabelClassifier::CheckTable(Execution& e)
{
  vtkScalarsToColors* table = e.Table = this->LookupTable;
  if (!table)
  {
    vtkErrorMacro("No lookup table: SetLookupTable() with one annotated value per label.");
    return false;
  }
  table->Build();
  if (table->GetNumberOfAvailableColors() < 1)
  {
    vtkErrorMacro("The lookup table has no entries (no table values to colour labels with).");
    return false;
  }
  if (table->GetNumberOfAnnotatedValues() < 1)
  {
    vtkErrorMacro("The lookup table has no annotations: in indexed lookup the annotated values "
                  "are the labels, so a table without any lists no label.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkVGLabelClassifier::CheckLabels(vtkInformationVector** inputVector, Execution& e)
{
  const int* extent = e.Input->GetExtent();
  if (extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4])
  {
    vtkErrorMacro("The input has an empty extent ("
      << extent[0] << " " << extent[1] << " " << extent[2] << " " << extent[3] << " " << extent[4]
      << " " << extent[5] << ").");
    return false;
  }
  vtkAbstractArray* abstractLabels = this->GetInputAbstractArrayToProcess(0, inputVector);
  if (!abstractLabels)
  {
    vtkErrorMacro("The input has no label scalars (no point scalars, or the selected array is "
                  "missing).");
    return false;
  }
  vtkDataArray* labels = e.Labels = vtkDataArray::SafeDownCast(abstractLabels);
  if (!labels)
  {
    vtkErrorMacro("The label array '"
      << (abstractLabels->GetName() ? abstractLabels->GetName() : "") << "' is a "
      << abstractLabels->GetClassName() << ", not a numeric array: labels must be integers.");
    return false;
  }
  const int scalarType = labels->GetDataType();
  if (scalarType == VTK_FLOAT || scalarType == VTK_DOUBLE)
  {
    vtkErrorMacro("Labels must be integers; the input is " << labels->GetDataTypeAsString()
                                                           << " (classify densities with "
                                                              "vtkVGClassifier).");
    return false;
  }
  if (labels->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(
      "Labels must have one component; the input has " << labels->GetNumberOfComponents() << ".");
    return false;
  }
  const vtkIdType numberOfVoxels = e.Input->GetNumberOfPoints();
  if (labels->GetNumberOfTuples() != numberOfVoxels)
  {
    vtkErrorMacro("The label array has " << labels->GetNumberOfTuples() << " values for "
                                         << numberOfVoxels
                                         << " points: labels must be point "
                                            "data, one per voxel.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkVGLabelClassifier::UpdateMap(Execution& e)
{
  // The label -> RGBA map, rebuilt only when the table or the label type changed.
  Internals& internal = *this->Internal;
  vtkScalarsToColors* table = e.Table;
  const int scalarType = e.Labels->GetDataType();
  const vtkMTimeType tableTime = TableTime(table);
  if (!internal.Map || internal.MapTable != table || internal.MapTableTime != tableTime ||
    internal.MapScalarType != scalarType)
  {
    BuildWorker build;
    std::unique_ptr<LabelMapBase> map;
    if (!LabelDispatch::Execute(e.Labels, build, table, map))
    {
      vtkErrorMacro("Unsupported label array " << e.Labels->GetClassName() << " ("
                                               << e.Labels->GetDataTypeAsString()
                                               << "): labels must be of an integer type.");
      return false;
    }
    internal.Map = std::move(map);
    internal.MapTable = table;
    internal.MapTableTime = tableTime;
    internal.MapScalarType = scalarType;
  }
  if (!internal.Map->Error.empty())
  {
    vtkErrorMacro(<< internal.Map->Error);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkVGLabelClassifier::MapVoxels(Execution& e)
{
  Internals& internal = *this->Internal;
  vtkImageData* input = e.Input;
  vtkImageData* output = e.Output;
  // AllocateScalars reuses the previous execution's array when nothing else holds it
  // (vtkImageData keeps its scalars across PrepareForNewData; CopyStructure would drop them):
  // a fresh array of this size can cost more in first-touch page faults than the mapping
  // itself.
  output->SetExtent(input->GetExtent());
  output->SetSpacing(input->GetSpacing());
  output->SetOrigin(input->GetOrigin());
  output->SetDirectionMatrix(input->GetDirectionMatrix());
  output->AllocateScalars(this->OutputScalarType, 4);
  vtkDataArray* rgba = output->GetPointData()->GetScalars();
  rgba->SetName("RGBA");

  MapContext ctx;
  ctx.Self = this;
  ctx.Map = internal.Map.get();
  ctx.Output = rgba->GetVoidPointer(0);
  ctx.Float = this->OutputScalarType == VTK_FLOAT;
  ctx.CountAll = this->ComputeLabelCounts;
  ctx.Threads = this->NumberOfThreads;
  MapWorker worker;
  this->UpdateProgress(0.0);
  if (!LabelDispatch::Execute(e.Labels, worker, ctx))
  {
    vtkErrorMacro("Unsupported label array " << e.Labels->GetClassName() << ".");
    return false;
  }

  const std::size_t listed = internal.Map->Labels.size();
  if (ctx.CountAll)
  {
    internal.LabelCounts.assign(ctx.Counts.begin(), ctx.Counts.begin() + listed);
    this->NumberOfUnlistedVoxels = ctx.Counts[listed];
  }
  else
  {
    this->NumberOfUnlistedVoxels = ctx.Counts[0];
  }
  this->LastLookupDense = internal.Map->Dense ? 1 : 0;
  return true;
}

//------------------------------------------------------------------------------
vtkIdType vtkVGLabelClassifier::GetNumberOfListedLabels()
{
  return this->Internal->Map ? static_cast<vtkIdType>(this->Internal->Map->Labels.size()) : 0;
}

//------------------------------------------------------------------------------
vtkVariant vtkVGLabelClassifier::GetListedLabel(vtkIdType i)
{
  if (i < 0 || i >= this->GetNumberOfListedLabels())
  {
    return vtkVariant();
  }
  return this->Internal->Map->Labels[i];
}

//------------------------------------------------------------------------------
vtkIdType vtkVGLabelClassifier::GetListedLabelVoxelCount(vtkIdType i)
{
  const std::vector<vtkIdType>& counts = this->Internal->LabelCounts;
  if (i < 0 || i >= static_cast<vtkIdType>(counts.size()))
  {
    return -1;
  }
  return counts[i];
}

//------------------------------------------------------------------------------
vtkIdType vtkVGLabelClassifier::GetLabelVoxelCount(const vtkVariant& label)
{
  const vtkIdType n = this->GetNumberOfListedLabels();
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (this->Internal->Map->Labels[i] == label)
    {
      return this->GetListedLabelVoxelCount(i);
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
void vtkVGLabelClassifier::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LookupTable: ";
  if (this->LookupTable)
  {
    os << this->LookupTable << " (" << this->LookupTable->GetClassName() << ", "
       << this->LookupTable->GetNumberOfAvailableColors() << " entries, "
       << this->LookupTable->GetNumberOfAnnotatedValues()
       << " annotated values; looked up indexed whatever its IndexedLookup flag)\n";
  }
  else
  {
    os << "(none)\n";
  }
  os << indent << "OutputScalarType: " << TypeName(this->OutputScalarType)
     << " (non-premultiplied RGBA)\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads
     << (this->NumberOfThreads == 0 ? " (all cores)" : "") << "\n";
  os << indent << "ComputeLabelCounts: " << (this->ComputeLabelCounts ? "On" : "Off") << "\n";
  os << indent << "NumberOfUnlistedVoxels: " << this->NumberOfUnlistedVoxels << "\n";
  os << indent << "NumberOfListedLabels: " << this->GetNumberOfListedLabels() << "\n";
  os << indent << "LastLookupDense: " << this->LastLookupDense << "\n";
}
