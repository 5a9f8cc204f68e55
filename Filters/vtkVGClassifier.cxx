#include "vtkVGClassifier.h"
#include "vgDispatchArrays.h"

#include "vtkVGTransferTable.h"

#include "vgTransferTable.h"

#include "vtkArrayDispatch.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArrayRange.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageGradient.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkVGClassifier);

namespace
{
// A slab (the unit of progress reports and abort checks) holds whole z slices, about this many
// voxels.
constexpr vtkIdType SlabVoxels = vtkIdType(1) << 18;

using AOSArrays = vg::AOSNumericArrays;

bool IsEmpty(const int e[6])
{
  return e[1] < e[0] || e[3] < e[2] || e[5] < e[4];
}

void Store(unsigned char* out, const vg::StraightRGBA& v)
{
  out[0] = vg::UnitToByte(v.R);
  out[1] = vg::UnitToByte(v.G);
  out[2] = vg::UnitToByte(v.B);
  out[3] = vg::UnitToByte(v.A);
}
void Store(float* out, const vg::StraightRGBA& v)
{
  out[0] = static_cast<float>(v.R);
  out[1] = static_cast<float>(v.G);
  out[2] = static_cast<float>(v.B);
  out[3] = static_cast<float>(v.A);
}

/// One slab of work: output z slices [K0, K1) of the output extent.
struct Slab
{
  int K0;
  int K1;
  // The gradient (3 doubles per voxel) over GradientExtent, which covers the slab; null when
  // gradient opacity is off.
  const double* Gradient = nullptr;
  int GradientExtent[6] = { 0, -1, 0, -1, 0, -1 };
};

/// Everything fixed for one execution.
template <typename OutT>
struct Job
{
  const vg::TransferTable* Table = nullptr;
  const vg::TransferTable* GradientTable = nullptr; // null: no gradient opacity
  // Exact integer tables without gradient opacity: the output value of every table entry,
  // 4 per entry, so a voxel is one copy (bit for bit what Classify + Store give).
  const OutT* Lookup = nullptr;
  std::size_t LookupSize = 0;
  double LookupMin = 0;
  int InExtent[6];
  int OutExtent[6];
  OutT* Out = nullptr;
  std::atomic<vtkIdType>* NonFinite = nullptr;
};

template <typename OutT>
struct ClassifyWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, const Job<OutT>& job, const Slab& slab) const
  {
    const auto values = vtk::DataArrayValueRange<1>(array);
    const int* in = job.InExtent;
    const int* out = job.OutExtent;
    const vtkIdType inNx = in[1] - in[0] + 1;
    const vtkIdType inSlice = inNx * (in[3] - in[2] + 1);
    const vtkIdType nx = out[1] - out[0] + 1;
    const vtkIdType ny = out[3] - out[2] + 1;
    const vtkIdType rows = ny * (slab.K1 - slab.K0);
    const int* g = slab.GradientExtent;
    const vtkIdType gNx = g[1] - g[0] + 1;
    const vtkIdType gSlice = gNx * (g[3] - g[2] + 1);

    // Every voxel on its own: the result does not depend on how the rows are split.
    vtkSMPTools::For(0, rows,
      [&](vtkIdType r0, vtkIdType r1)
      {
        vtkIdType nonFinite = 0;
        for (vtkIdType r = r0; r < r1; ++r)
        {
          const vtkIdType j = out[2] + r % ny;
          const vtkIdType k = slab.K0 + r / ny;
          const vtkIdType inBase = (k - in[4]) * inSlice + (j - in[2]) * inNx + (out[0] - in[0]);
          OutT* o = job.Out + 4 * (((k - out[4]) * ny + (j - out[2])) * nx);
          if (job.Lookup)
          {
            const std::size_t last = job.LookupSize - 1;
            for (vtkIdType i = 0; i < nx; ++i)
            {
              // Integer data: exact in double, and inside the table's range by construction
              // (the clamp only guards against a stale range).
              const double offset = static_cast<double>(values[inBase + i]) - job.LookupMin;
              const std::size_t e =
                offset > 0 ? std::min(static_cast<std::size_t>(offset), last) : 0;
              std::memcpy(o + 4 * i, job.Lookup + 4 * e, 4 * sizeof(OutT));
            }
            continue;
          }
          const double* gradient = slab.Gradient
            ? slab.Gradient + 3 * ((k - g[4]) * gSlice + (j - g[2]) * gNx + (out[0] - g[0]))
            : nullptr;
          for (vtkIdType i = 0; i < nx; ++i)
          {
            const double s = static_cast<double>(values[inBase + i]);
            double c;
            vg::StraightRGBA v{ 0.0, 0.0, 0.0, 0.0 };
            if (job.Table->Coordinate(s, c)) // false only for NaN and ±Inf
            {
              v = job.Table->Classify(c);
              if (gradient)
              {
                const double* d = gradient + 3 * i;
                const double magnitude = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                double gc;
                // A non-finite gradient (a non-finite neighbour) has no defined opacity: A = 0.
                v.A *= job.GradientTable->Coordinate(magnitude, gc)
                  ? job.GradientTable->Classify(gc).A
                  : 0.0;
              }
            }
            else
            {
              ++nonFinite;
            }
            Store(o + 4 * i, v);
          }
        }
        if (nonFinite)
        {
          *job.NonFinite += nonFinite;
        }
      });
  }
};

template <typename OutT>
std::vector<OutT> BuildLookup(const vg::TransferTable& table)
{
  std::vector<OutT> lookup(4 * table.GetSize());
  for (std::size_t e = 0; e < table.GetSize(); ++e)
  {
    Store(lookup.data() + 4 * e, table.ClassifyScalar(table.ScalarOfEntry(e)));
  }
  return lookup;
}
} // namespace

struct vtkVGClassifier::Internals
{
  vtkNew<vtkVGTransferTable> Table;
  // The last output array, kept to be overwritten by the next execution when nothing else holds
  // it any more (re-classifying after a transfer-function edit then touches no new memory).
  vtkSmartPointer<vtkDataArray> Reusable;
  // What SetColorTransferFunction / SetScalarOpacityFunction fill, and what they were given.
  vtkNew<vtkVolumeProperty> OwnProperty;
  vtkSmartPointer<vtkColorTransferFunction> Color;
  vtkSmartPointer<vtkPiecewiseFunction> Opacity;
};

//------------------------------------------------------------------------------
vtkVGClassifier::vtkVGClassifier()
  : Internal(new Internals)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkVGClassifier::~vtkVGClassifier()
{
  this->SetVolumeProperty(nullptr);
}

//------------------------------------------------------------------------------
void vtkVGClassifier::SetVolumeProperty(vtkVolumeProperty* property)
{
  vtkSetObjectBodyMacro(VolumeProperty, vtkVolumeProperty, property);
}

//------------------------------------------------------------------------------
void vtkVGClassifier::SetColorTransferFunction(vtkColorTransferFunction* color)
{
  if (this->Internal->Color != color)
  {
    this->Internal->Color = color;
    this->Internal->OwnProperty->SetColor(0, color);
    this->Modified();
  }
  this->SetVolumeProperty(this->Internal->OwnProperty);
}

//------------------------------------------------------------------------------
vtkColorTransferFunction* vtkVGClassifier::GetColorTransferFunction()
{
  return this->Internal->Color;
}

//------------------------------------------------------------------------------
void vtkVGClassifier::SetScalarOpacityFunction(vtkPiecewiseFunction* opacity)
{
  if (this->Internal->Opacity != opacity)
  {
    this->Internal->Opacity = opacity;
    this->Internal->OwnProperty->SetScalarOpacity(0, opacity);
    this->Modified();
  }
  this->SetVolumeProperty(this->Internal->OwnProperty);
}

//------------------------------------------------------------------------------
vtkPiecewiseFunction* vtkVGClassifier::GetScalarOpacityFunction()
{
  return this->Internal->Opacity;
}

//------------------------------------------------------------------------------
void vtkVGClassifier::SetOutputScalarType(int type)
{
  if (type != VTK_UNSIGNED_CHAR && type != VTK_FLOAT)
  {
    vtkErrorMacro("OutputScalarType must be VTK_UNSIGNED_CHAR or VTK_FLOAT, not " << type << ".");
    return;
  }
  if (this->OutputScalarType != type)
  {
    this->OutputScalarType = type;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkVGClassifier::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->VolumeProperty)
  {
    t = std::max(t, this->VolumeProperty->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
vtkIdType vtkVGClassifier::GetNumberOfTableEntries()
{
  return static_cast<vtkIdType>(this->Internal->Table->GetNumberOfEntries());
}
bool vtkVGClassifier::GetTableExactPerValue()
{
  return this->Internal->Table->GetExactPerValue();
}
double vtkVGClassifier::GetMaximumTableError()
{
  return this->Internal->Table->GetMaximumTableError();
}
double vtkVGClassifier::GetMaximumGradientOpacityTableError()
{
  return this->Internal->Table->GetMaximumGradientOpacityTableError();
}

//------------------------------------------------------------------------------
int vtkVGClassifier::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkVGClassifier::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Geometry (whole extent, origin, spacing, direction) passes through from the input.
  vtkDataObject::SetPointDataActiveScalarInfo(
    outputVector->GetInformationObject(0), this->OutputScalarType, 4);
  return 1;
}

//------------------------------------------------------------------------------
int vtkVGClassifier::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  if (vtkVGTransferTable::UsesGradientOpacity(this->VolumeProperty) && !IsEmpty(extent))
  {
    // Central differences need one more voxel on each side (clamped to the data).
    int whole[6];
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    for (int a = 0; a < 3; ++a)
    {
      extent[2 * a] = std::max(extent[2 * a] - 1, whole[2 * a]);
      extent[2 * a + 1] = std::min(extent[2 * a + 1] + 1, whole[2 * a + 1]);
    }
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  return 1;
}

//------------------------------------------------------------------------------
/// One execution of RequestData: what its steps find and build, in the order they run.
struct vtkVGClassifier::Execution
{
  vtkImageData* Input = nullptr;
  vtkImageData* Output = nullptr;
  vtkDataArray* Scalars = nullptr;
  int OutExt[6] = { 0, -1, 0, -1, 0, -1 };
  bool GradientOpacity = false;
  vtkSmartPointer<vtkDataArray> RGBA;
};

//------------------------------------------------------------------------------
int vtkVGClassifier::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->NumberOfNonFiniteVoxels = 0;
  this->UsedGradientOpacity = false;
  Execution e;
  if (!this->CheckInput(inputVector, outputVector->GetInformationObject(0), e) ||
    !this->UpdateTables(e))
  {
    return 0;
  }
  this->PrepareOutput(e);
  if (!this->ClassifySlabs(e))
  {
    e.Output->GetPointData()->Initialize();
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkVGClassifier::CheckInput(
  vtkInformationVector** inputVector, vtkInformation* outInfo, Execution& e)
{
  vtkImageData* input = e.Input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = e.Output = vtkImageData::GetData(outInfo);
  if (!input || !output)
  {
    vtkErrorMacro("The input must be a vtkImageData.");
    return false;
  }
  // The previous execution's arrays go first (the output may still hold them): a refused
  // execution leaves no stale RGBA behind.
  output->GetPointData()->Initialize();
  if (!this->VolumeProperty)
  {
    vtkErrorMacro("No vtkVolumeProperty: set one with SetVolumeProperty().");
    return false;
  }

  int* outExt = e.OutExt;
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), outExt);
  const int* inExt = input->GetExtent();
  if (input->GetNumberOfPoints() < 1 || IsEmpty(outExt))
  {
    vtkErrorMacro("The input image is empty (extent "
      << inExt[0] << " " << inExt[1] << " " << inExt[2] << " " << inExt[3] << " " << inExt[4] << " "
      << inExt[5] << ").");
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (outExt[2 * a] < inExt[2 * a] || outExt[2 * a + 1] > inExt[2 * a + 1])
    {
      vtkErrorMacro("The input does not cover the requested extent.");
      return false;
    }
  }

  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkAbstractArray* abstractArray =
    this->GetInputAbstractArrayToProcess(0, inputVector, association);
  if (!abstractArray)
  {
    vtkErrorMacro("The input has no scalars to classify (no active point scalars, or no point "
                  "array of the name given to SetInputArrayToProcess).");
    return false;
  }
  const char* name = abstractArray->GetName() ? abstractArray->GetName() : "(unnamed)";
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    vtkErrorMacro("The array '" << name << "' is not a point array; only point scalars are "
                                << "classified.");
    return false;
  }
  vtkDataArray* scalars = e.Scalars = vtkDataArray::SafeDownCast(abstractArray);
  if (!scalars)
  {
    vtkErrorMacro("The array '" << name << "' is a " << abstractArray->GetClassName()
                                << ", not a numeric array; only numeric scalars are classified.");
    return false;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("Scalars with " << scalars->GetNumberOfComponents()
                                  << " components are not supported (1 component only).");
    return false;
  }
  if (scalars->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    vtkErrorMacro("The scalars have " << scalars->GetNumberOfTuples() << " tuples for "
                                      << input->GetNumberOfPoints() << " points.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkVGClassifier::UpdateTables(Execution& e)
{
  // The table the mappers use for the same property and data.
  vtkVGTransferTable* table = this->Internal->Table;
  double range[2];
  e.Scalars->GetFiniteRange(range, 0);
  if (!table->Update(this->VolumeProperty, e.Scalars->GetDataType(), range))
  {
    vtkErrorMacro(<< table->GetLastError());
    return false;
  }
  e.GradientOpacity = vtkVGTransferTable::UsesGradientOpacity(this->VolumeProperty);
  if (e.GradientOpacity && !table->UpdateGradientOpacity(this->VolumeProperty))
  {
    vtkErrorMacro(<< table->GetLastError());
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkVGClassifier::PrepareOutput(Execution& e)
{
  vtkImageData* output = e.Output;
  output->SetExtent(e.OutExt);
  output->SetOrigin(e.Input->GetOrigin());
  output->SetSpacing(e.Input->GetSpacing());
  output->SetDirectionMatrix(e.Input->GetDirectionMatrix());
  const vtkIdType voxels = output->GetNumberOfPoints();
  // The previous RGBA array is reused if this filter holds the last reference to it.
  vtkSmartPointer<vtkDataArray> rgba = this->Internal->Reusable;
  this->Internal->Reusable = nullptr;
  if (!rgba || rgba->GetReferenceCount() != 1 || rgba->GetDataType() != this->OutputScalarType ||
    rgba->GetNumberOfTuples() != voxels)
  {
    rgba = nullptr;
    if (this->OutputScalarType == VTK_FLOAT)
    {
      rgba = vtkSmartPointer<vtkFloatArray>::New();
    }
    else
    {
      rgba = vtkSmartPointer<vtkUnsignedCharArray>::New();
    }
    rgba->SetNumberOfComponents(4);
    rgba->SetNumberOfTuples(voxels);
  }
  rgba->SetName("RGBA");
  rgba->Modified();
  output->GetPointData()->SetScalars(rgba);
  if (!this->GetOutputInformation(0)->Get(vtkDemandDrivenPipeline::RELEASE_DATA()))
  {
    this->Internal->Reusable = rgba;
  }
  e.RGBA = rgba;
}

//------------------------------------------------------------------------------
namespace
{
/// vtkImageGradient over `scalars` on the input's geometry: 3D, boundaries handled, threaded
/// under the caller's vtkSMPTools scope.
void SetUpGradients(vtkImageGradient* filter, vtkImageData* input, vtkDataArray* scalars)
{
  vtkNew<vtkImageData> gradientInput;
  gradientInput->ShallowCopy(input);
  gradientInput->GetPointData()->SetScalars(scalars);
  filter->SetInputData(gradientInput); // the filter keeps a reference
  filter->SetDimensionality(3);
  filter->HandleBoundariesOn();
  filter->SetEnableSMP(true);
}

/// The job every slab of one execution shares; `lookup` holds the per-value table of exact
/// integer tables (without gradient opacity), which the job points into.
template <typename OutT>
Job<OutT> MakeJob(vtkVGTransferTable& table, bool gradientOpacity, const int inExt[6],
  const int outExt[6], OutT* out, std::atomic<vtkIdType>& nonFinite, std::vector<OutT>& lookup)
{
  Job<OutT> job;
  job.Table = &table.GetTable();
  job.GradientTable = gradientOpacity ? &table.GetGradientOpacityTable() : nullptr;
  if (table.GetExactPerValue() && !gradientOpacity)
  {
    lookup = BuildLookup<OutT>(table.GetTable());
    job.Lookup = lookup.data();
    job.LookupSize = table.GetTable().GetSize();
    job.LookupMin = table.GetTable().GetScalarMin();
  }
  std::copy(inExt, inExt + 6, job.InExtent);
  std::copy(outExt, outExt + 6, job.OutExtent);
  job.Out = out;
  job.NonFinite = &nonFinite;
  return job;
}
} // namespace

//------------------------------------------------------------------------------
bool vtkVGClassifier::ClassifySlabs(Execution& e)
{
  vtkVGTransferTable* table = this->Internal->Table;
  vtkDataArray* scalars = e.Scalars;
  const bool gradientOpacity = e.GradientOpacity;
  const int* outExt = e.OutExt;
  const int* inExt = e.Input->GetExtent();
  const vtkIdType voxels = e.Output->GetNumberOfPoints();
  // Gradients by VTK's own filter, slab by slab (3 doubles per voxel of one slab at a time).
  vtkNew<vtkImageGradient> gradientFilter;
  if (gradientOpacity)
  {
    SetUpGradients(gradientFilter, e.Input, scalars);
  }

  const vtkIdType slice =
    static_cast<vtkIdType>(outExt[1] - outExt[0] + 1) * (outExt[3] - outExt[2] + 1);
  const int slabSlices = static_cast<int>(std::max<vtkIdType>(1, SlabVoxels / slice));
  const int slices = outExt[5] - outExt[4] + 1;
  const int slabs = (slices + slabSlices - 1) / slabSlices;
  std::atomic<vtkIdType> nonFinite{ 0 };
  bool failed = false;

  auto run = [&](auto* out)
  {
    using OutT = std::remove_pointer_t<decltype(out)>;
    std::vector<OutT> lookup;
    const Job<OutT> job = MakeJob(*table, gradientOpacity, inExt, outExt, out, nonFinite, lookup);
    ClassifyWorker<OutT> worker;
    for (int s = 0; s < slabs; ++s)
    {
      Slab slab;
      slab.K0 = outExt[4] + s * slabSlices;
      slab.K1 = std::min(slab.K0 + slabSlices, outExt[5] + 1);
      if (gradientOpacity)
      {
        const int request[6] = { outExt[0], outExt[1], outExt[2], outExt[3], slab.K0, slab.K1 - 1 };
        gradientFilter->UpdateExtent(request);
        vtkImageData* gradient = gradientFilter->GetOutput();
        vtkDoubleArray* g = vtkDoubleArray::SafeDownCast(gradient->GetPointData()->GetScalars());
        if (!g || g->GetNumberOfComponents() != 3)
        {
          vtkErrorMacro("vtkImageGradient did not produce a 3-component double gradient.");
          failed = true;
          break;
        }
        slab.Gradient = g->GetPointer(0);
        gradient->GetExtent(slab.GradientExtent);
      }
      if (!vtkArrayDispatch::DispatchByArray<AOSArrays>::Execute(scalars, worker, job, slab))
      {
        worker(scalars, job, slab); // any other array layout, through the generic API
      }
      this->UpdateProgress(static_cast<double>(s + 1) / slabs);
      if (this->GetAbortExecute() && s + 1 < slabs)
      {
        // The slabs not reached stay transparent rather than uninitialised.
        const vtkIdType done = static_cast<vtkIdType>(slab.K1 - outExt[4]) * slice;
        std::fill(out + 4 * done, out + 4 * voxels, OutT(0));
        break;
      }
    }
  };

  // ParaView's VTK defaults to the Sequential SMP backend: ask for threads explicitly.
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ this->NumberOfThreads, "STDThread", false },
    [&]()
    {
      if (this->OutputScalarType == VTK_FLOAT)
      {
        run(vtkFloatArray::SafeDownCast(e.RGBA)->GetPointer(0));
      }
      else
      {
        run(vtkUnsignedCharArray::SafeDownCast(e.RGBA)->GetPointer(0));
      }
    });
  e.RGBA->Modified(); // new values (the array may be the previous execution's)
  this->NumberOfNonFiniteVoxels = nonFinite;
  this->UsedGradientOpacity = gradientOpacity;
  return !failed;
}

//------------------------------------------------------------------------------
void vtkVGClassifier::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VolumeProperty: ";
  if (this->VolumeProperty)
  {
    os << this->VolumeProperty
       << (this->VolumeProperty == this->Internal->OwnProperty.Get() ? " (owned)" : "") << "\n";
  }
  else
  {
    os << "(none)\n";
  }
  os << indent << "ColorTransferFunction: " << this->Internal->Color.Get() << "\n";
  os << indent << "ScalarOpacityFunction: " << this->Internal->Opacity.Get() << "\n";
  os << indent
     << "OutputScalarType: " << (this->OutputScalarType == VTK_FLOAT ? "float" : "unsigned char")
     << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads
     << (this->NumberOfThreads == 0 ? " (all)" : "") << "\n";
  os << indent << "NumberOfNonFiniteVoxels: " << this->NumberOfNonFiniteVoxels << "\n";
  os << indent << "UsedGradientOpacity: " << (this->UsedGradientOpacity ? "yes" : "no") << "\n";
  os << indent << "NumberOfTableEntries: " << this->GetNumberOfTableEntries()
     << (this->GetTableExactPerValue() ? " (exact per value)" : "") << "\n";
  os << indent << "MaximumTableError: " << this->GetMaximumTableError() << "\n";
  os << indent
     << "MaximumGradientOpacityTableError: " << this->GetMaximumGradientOpacityTableError() << "\n";
}
