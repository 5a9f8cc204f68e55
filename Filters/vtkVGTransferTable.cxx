#include "vtkVGTransferTable.h"
#include "vgSetters.h"

#include "vtkColorTransferFunction.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkVGTransferTable);

// Non-finite values are refused, finite ones clamped (docs/input-policy.md).
vgSetFiniteClampMacro(vtkVGTransferTable, Tolerance, 1e-9, 1.0);

namespace
{
// True for the function vtkVolumeProperty creates when none was set: two nodes, (0, v0) and
// (1024, v1), default midpoint and sharpness.
bool IsPlaceholder(vtkPiecewiseFunction* f, double v0, double v1)
{
  double a[4], b[4];
  return f && f->GetSize() == 2 && f->GetNodeValue(0, a) == 1 && f->GetNodeValue(1, b) == 1 &&
    a[0] == 0 && a[1] == v0 && a[2] == 0.5 && a[3] == 0 && b[0] == 1024 && b[1] == v1 &&
    b[2] == 0.5 && b[3] == 0;
}
bool IsPlaceholder(vtkColorTransferFunction* f)
{
  double a[6], b[6];
  return f && f->GetSize() == 2 && f->GetNodeValue(0, a) == 1 && f->GetNodeValue(1, b) == 1 &&
    a[0] == 0 && a[1] == 0 && a[2] == 0 && a[3] == 0 && b[0] == 1024 && b[1] == 1 && b[2] == 1 &&
    b[3] == 1;
}

// The first node of f with a non-finite position, value, midpoint or sharpness, described for
// an error message ("node 2 (0.5, nan)"); empty when every node is finite.
std::string NonFiniteNode(vtkPiecewiseFunction* f)
{
  double node[4];
  for (int i = 0; f && i < f->GetSize(); ++i)
  {
    if (f->GetNodeValue(i, node) == 1 &&
      !(std::isfinite(node[0]) && std::isfinite(node[1]) && std::isfinite(node[2]) &&
        std::isfinite(node[3])))
    {
      std::ostringstream text;
      text << "node " << i << " (" << node[0] << ", " << node[1] << ", midpoint " << node[2]
           << ", sharpness " << node[3] << ")";
      return text.str();
    }
  }
  return std::string();
}
std::string NonFiniteNode(vtkColorTransferFunction* f)
{
  double node[6];
  for (int i = 0; f && i < f->GetSize(); ++i)
  {
    if (f->GetNodeValue(i, node) == 1 &&
      !std::all_of(node, node + 6, [](double v) { return std::isfinite(v); }))
    {
      std::ostringstream text;
      text << "node " << i << " (" << node[0] << "; " << node[1] << ", " << node[2] << ", "
           << node[3] << ", midpoint " << node[4] << ", sharpness " << node[5] << ")";
      return text.str();
    }
  }
  return std::string();
}

double Clamp01(double v)
{
  return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; // NaN → 0
}

bool IsIntegerType(int type)
{
  switch (type)
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
      return true;
    default:
      return false;
  }
}

// Node positions and the positions of each segment's midpoint parameter (where a curved
// segment bends most, and where a sharpness-1 segment steps). A node holds `Values` numbers,
// the midpoint at index `Midpoint` (vtkPiecewiseFunction: x, y, midpoint, sharpness;
// vtkColorTransferFunction: x, r, g, b, midpoint, sharpness).
template <int Values, int Midpoint, typename Function>
void AddCheckPointsOf(Function* f, std::vector<double>& points)
{
  double node[Values], next[Values];
  for (int i = 0; i < f->GetSize(); ++i)
  {
    f->GetNodeValue(i, node);
    points.push_back(node[0]);
    if (i + 1 < f->GetSize() && f->GetNodeValue(i + 1, next) == 1)
    {
      points.push_back(node[0] + node[Midpoint] * (next[0] - node[0]));
    }
  }
}
void AddCheckPoints(vtkPiecewiseFunction* f, std::vector<double>& points)
{
  AddCheckPointsOf<4, 2>(f, points);
}
void AddCheckPoints(vtkColorTransferFunction* f, std::vector<double>& points)
{
  AddCheckPointsOf<6, 4>(f, points);
}
} // namespace

//------------------------------------------------------------------------------
std::string vtkVGTransferTable::CheckProperty(vtkVolumeProperty* property, bool needsColor)
{
  if (!property)
  {
    return "No vtkVolumeProperty was given.";
  }
  if (property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D)
  {
    return "2D transfer functions (vtkVolumeProperty TransferFunctionMode TF_2D) are not "
           "supported; use 1D colour and scalar opacity functions.";
  }
  // vtkVolumeProperty's getters silently create placeholder functions when none was set
  // (opacity 1 over [0, 1024], a black-to-white or gray ramp over [0, 1024]); VTK's mappers
  // then render a grey block. Here a never-set function is an error: it is recognised by being
  // exactly that placeholder, node for node.
  const bool gray = property->GetColorChannels(0) == 1;
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  vtkColorTransferFunction* rgb = gray ? nullptr : property->GetRGBTransferFunction(0);
  vtkPiecewiseFunction* grayFunction = gray ? property->GetGrayTransferFunction(0) : nullptr;
  const bool noOpacity = IsPlaceholder(opacity, 1.0, 1.0);
  const bool noColor =
    needsColor && (gray ? IsPlaceholder(grayFunction, 0.0, 1.0) : IsPlaceholder(rgb));
  std::ostringstream error;
  if (noOpacity || noColor)
  {
    error << "The vtkVolumeProperty has no " << (noColor ? "colour" : "scalar opacity")
          << " transfer function for component 0; set one with "
          << (noColor ? "SetColor()." : "SetScalarOpacity().");
    return error.str();
  }
  if (!opacity || opacity->GetSize() == 0)
  {
    return "The scalar opacity function has no points.";
  }
  if (needsColor &&
    ((rgb && rgb->GetSize() == 0) || (grayFunction && grayFunction->GetSize() == 0)))
  {
    return "The colour transfer function has no points.";
  }
  const double unitDistance = property->GetScalarOpacityUnitDistance(0);
  if (!(unitDistance > 0) || !std::isfinite(unitDistance))
  {
    error << "ScalarOpacityUnitDistance must be positive, not " << unitDistance << ".";
    return error.str();
  }
  // A NaN or infinite node has no colour or opacity to give: refused here, so the classifier and
  // every mapper (the reference too) agree, instead of each rendering it in its own way.
  std::string node = NonFiniteNode(opacity);
  const char* function = "scalar opacity";
  if (node.empty() && needsColor)
  {
    node = gray ? NonFiniteNode(grayFunction) : NonFiniteNode(rgb);
    function = "colour";
  }
  if (node.empty() && UsesGradientOpacity(property))
  {
    node = NonFiniteNode(property->GetStoredGradientOpacity(0));
    function = "gradient opacity";
  }
  if (!node.empty())
  {
    error << "The " << function << " transfer function has a non-finite " << node
          << "; every node must be finite.";
    return error.str();
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkVGTransferTable::UsesGradientOpacity(vtkVolumeProperty* property)
{
  if (!property || property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D ||
    !property->HasGradientOpacity(0) || property->GetDisableGradientOpacity(0))
  {
    return false;
  }
  // A function that is 1 at every magnitude (Clamping on, every node 1) multiplies every sample
  // by exactly 1: skipping it changes no finite sample and spares each one its gradient.
  // vtkVolumeProperty::GetGradientOpacity creates such a placeholder, (0, 1) and (255, 1), when
  // asked for a function none was set, and VTK's fixed-point and GPU mappers ask on every
  // render, so a property they have drawn would otherwise cost ours a gradient per sample.
  vtkPiecewiseFunction* gradient = property->GetStoredGradientOpacity(0);
  if (gradient->GetSize() == 0 || !gradient->GetClamping())
  {
    return true; // no points (an error for UpdateGradientOpacity), or 0 outside the nodes
  }
  for (int i = 0; i < gradient->GetSize(); ++i)
  {
    double node[4];
    gradient->GetNodeValue(i, node);
    if (node[1] != 1.0)
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
vg::TableOptions vtkVGTransferTable::Options() const
{
  vg::TableOptions options;
  options.Tolerance = this->Tolerance;
  options.InitialCells = static_cast<std::size_t>(this->InitialNumberOfCells);
  options.MaximumCells = static_cast<std::size_t>(this->MaximumNumberOfCells);
  return options;
}

//------------------------------------------------------------------------------
namespace
{
/// The range a table is built over from the data's finite range: empty becomes 0 0, a span the
/// table cannot resolve (denormal data) a zero range. An error sentence for a scalar type that
/// cannot be classified or a range that is not finite, else empty.
std::string TableRange(int scalarType, const double finiteRange[2], double range[2])
{
  if (!IsIntegerType(scalarType) && scalarType != VTK_FLOAT && scalarType != VTK_DOUBLE)
  {
    std::ostringstream error;
    error << "Scalar type " << scalarType << " is not a numeric type that can be classified.";
    return error.str();
  }
  range[0] = finiteRange[0];
  range[1] = finiteRange[1];
  if (!(range[0] <= range[1]))
  {
    range[0] = range[1] = 0; // no finite value at all: every voxel or sample is empty anyway
  }
  if (!std::isfinite(range[0]) || !std::isfinite(range[1]))
  {
    return "The scalar range must be finite (pass the finite range of the data).";
  }
  if (range[1] - range[0] < vg::SmallestScalarSpan)
  {
    range[1] = range[0]; // denormal data: a range the table cannot resolve is a zero range
  }
  return std::string();
}

/// Where the functions can vary and where the table must be checked: every VTK function is
/// constant outside its nodes (end values with Clamping on; 0, black or the below/above-range
/// colour with it off), so outside the union of the nodes all are; the check points are the
/// nodes (AddCheckPoints).
void FunctionsDomain(vtkPiecewiseFunction* opacity, vtkColorTransferFunction* rgb,
  vtkPiecewiseFunction* gray, double constantOutside[2], std::vector<double>& checkPoints)
{
  double opacityRange[2], colorRange[2];
  opacity->GetRange(opacityRange);
  if (rgb)
  {
    rgb->GetRange(colorRange);
  }
  else
  {
    gray->GetRange(colorRange);
  }
  constantOutside[0] = std::min(opacityRange[0], colorRange[0]);
  constantOutside[1] = std::max(opacityRange[1], colorRange[1]);
  AddCheckPoints(opacity, checkPoints);
  if (rgb)
  {
    AddCheckPoints(rgb, checkPoints);
  }
  else
  {
    AddCheckPoints(gray, checkPoints);
  }
}
} // namespace

//------------------------------------------------------------------------------
bool vtkVGTransferTable::Update(
  vtkVolumeProperty* property, int scalarType, const double finiteRange[2])
{
  this->LastError = CheckProperty(property);
  if (!this->LastError.empty())
  {
    return false;
  }
  const bool integer = IsIntegerType(scalarType);
  double range[2];
  this->LastError = TableRange(scalarType, finiteRange, range);
  if (!this->LastError.empty())
  {
    return false;
  }

  const bool gray = property->GetColorChannels(0) == 1;
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  vtkColorTransferFunction* rgb = gray ? nullptr : property->GetRGBTransferFunction(0);
  vtkPiecewiseFunction* grayFunction = gray ? property->GetGrayTransferFunction(0) : nullptr;
  vtkObject* color = rgb ? static_cast<vtkObject*>(rgb) : grayFunction;
  this->UnitDistance = property->GetScalarOpacityUnitDistance(0);

  // The property's MTime covers its own settings; the functions' MTimes are checked as well so
  // that an edited function rebuilds whatever vtkVolumeProperty::GetMTime covers. The pointers
  // catch a different property or function whose MTime happens to be older than the build.
  const vtkMTimeType sourceTime =
    std::max({ property->GetMTime(), opacity->GetMTime(), color->GetMTime(), this->GetMTime() });
  if (this->NumberOfBuilds > 0 && sourceTime <= this->BuildTime.GetMTime() &&
    this->BuiltProperty == property && this->BuiltOpacity == opacity && this->BuiltColor == color &&
    this->BuiltScalarType == scalarType && this->BuiltRange[0] == range[0] &&
    this->BuiltRange[1] == range[1])
  {
    return true;
  }

  double constantOutside[2];
  std::vector<double> checkPoints;
  FunctionsDomain(opacity, rgb, grayFunction, constantOutside, checkPoints);

  // The VTK functions evaluated at the scalar itself: the reference every entry and every error
  // measurement uses. Called on this thread only (VTK's functions sort lazily, not thread-safe).
  const vg::TransferFunction evaluate = [rgb, grayFunction, opacity](double s)
  {
    double c[3];
    if (rgb)
    {
      rgb->GetColor(s, c);
    }
    else
    {
      c[0] = c[1] = c[2] = grayFunction->GetValue(s);
    }
    return vg::StraightRGBA{ Clamp01(c[0]), Clamp01(c[1]), Clamp01(c[2]),
      Clamp01(opacity->GetValue(s)) };
  };
  this->Report = vg::BuildTransferTable(
    this->Table, evaluate, range, integer, constantOutside, checkPoints, this->Options());

  ++this->NumberOfBuilds;
  this->BuildTime.Modified();
  this->BuiltProperty = property;
  this->BuiltOpacity = opacity;
  this->BuiltColor = color;
  this->BuiltScalarType = scalarType;
  this->BuiltRange[0] = range[0];
  this->BuiltRange[1] = range[1];
  this->Step = -1;
  return true;
}

//------------------------------------------------------------------------------
void vtkVGTransferTable::SetStep(double stepOverUnitDistance, bool exact)
{
  if (this->Step != stepOverUnitDistance || this->StepExact != exact)
  {
    this->Table.SetStep(stepOverUnitDistance, exact);
    this->Step = stepOverUnitDistance;
    this->StepExact = exact;
  }
}

//------------------------------------------------------------------------------
bool vtkVGTransferTable::UpdateGradientOpacity(vtkVolumeProperty* property)
{
  this->LastError.clear();
  if (!UsesGradientOpacity(property))
  {
    this->LastError = "The vtkVolumeProperty has no gradient opacity function for component 0 "
                      "(or DisableGradientOpacity is on).";
    return false;
  }
  vtkPiecewiseFunction* gradient = property->GetStoredGradientOpacity(0);
  if (!gradient || gradient->GetSize() == 0)
  {
    this->LastError = "The gradient opacity function has no points.";
    return false;
  }
  const vtkMTimeType sourceTime =
    std::max({ property->GetMTime(), gradient->GetMTime(), this->GetMTime() });
  if (this->GradientReport.Entries > 0 && sourceTime <= this->GradientBuildTime.GetMTime() &&
    this->BuiltGradientProperty == property && this->BuiltGradientFunction == gradient)
  {
    return true;
  }
  // Gradient magnitudes are >= 0 and unbounded: the table spans the nodes inside [0, ∞) and
  // the out-of-range entries take the constant parts.
  double nodes[2];
  gradient->GetRange(nodes);
  const double magnitudes[2] = { 0.0, std::numeric_limits<double>::max() };
  std::vector<double> checkPoints;
  AddCheckPoints(gradient, checkPoints);
  const vg::TransferFunction evaluate = [gradient](double g)
  {
    return vg::StraightRGBA{ 1.0, 1.0, 1.0, Clamp01(gradient->GetValue(g)) };
  };
  this->GradientReport = vg::BuildTransferTable(
    this->GradientTable, evaluate, magnitudes, false, nodes, checkPoints, this->Options());
  this->GradientBuildTime.Modified();
  this->BuiltGradientProperty = property;
  this->BuiltGradientFunction = gradient;
  return true;
}

//------------------------------------------------------------------------------
void vtkVGTransferTable::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "InitialNumberOfCells: " << this->InitialNumberOfCells << "\n";
  os << indent << "MaximumNumberOfCells: " << this->MaximumNumberOfCells << "\n";
  os << indent << "NumberOfBuilds: " << this->NumberOfBuilds << "\n";
  os << indent << "NumberOfEntries: " << this->Report.Entries
     << (this->Report.ExactPerValue ? " (exact per value)" : "") << "\n";
  os << indent << "MaximumTableError: " << this->Report.MaximumError
     << (this->Report.WithinTolerance ? "" : " (above the tolerance: the cap was reached)") << "\n";
  os << indent << "UnitDistance: " << this->UnitDistance << "\n";
  os << indent << "GradientOpacityEntries: " << this->GradientReport.Entries << "\n";
  os << indent << "MaximumGradientOpacityTableError: " << this->GradientReport.MaximumError << "\n";
  os << indent << "LastError: " << (this->LastError.empty() ? "(none)" : this->LastError) << "\n";
}
