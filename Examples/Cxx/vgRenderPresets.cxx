#include "vgRenderPresets.h"
#include "vgRenderOptions.h"

#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"
#include "vtk_jsoncpp.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace vgrender
{

const std::vector<Preset>& BuiltInPresets()
{
  static const std::vector<Preset> presets = {
    // T1 MRI, positions as fractions of the data range (on 0..255: 0, 60, 100, 160, 255).
    { "mri", "RGB",
      { 0.0, 0.0, 0.0, 0.0, 0.235, 0.55, 0.25, 0.15, 0.39, 0.9, 0.6, 0.45, 0.63, 1.0, 0.9, 0.8, 1.0,
        1.0, 1.0, 1.0 },
      { 0.0, 0.0, 0.5, 0.0, 0.18, 0.0, 0.5, 0.0, 0.35, 0.08, 0.5, 0.0, 0.59, 0.5, 0.5, 0.0, 1.0,
        0.8, 0.5, 0.0 },
      Preset::DataRange },
    // CT in Hounsfield units: soft tissue transparent, bone from 200 HU ivory and opaque.
    { "ct-bone", "RGB",
      { -1024.0, 0.0, 0.0, 0.0, 150.0, 0.55, 0.25, 0.15, 300.0, 0.9, 0.8, 0.65, 1000.0, 1.0, 1.0,
        0.95, 3071.0, 1.0, 1.0, 1.0 },
      { -1024.0, 0.0, 0.5, 0.0, 150.0, 0.0, 0.5, 0.0, 300.0, 0.4, 0.5, 0.0, 1000.0, 0.85, 0.5, 0.0,
        3071.0, 0.9, 0.5, 0.0 },
      Preset::PresetRange },
    // CT in Hounsfield units: air transparent, the air/skin boundary opaque and skin-coloured.
    { "ct-skin", "RGB",
      { -1024.0, 0.0, 0.0, 0.0, -500.0, 0.55, 0.25, 0.15, -100.0, 0.88, 0.6, 0.48, 200.0, 1.0, 0.85,
        0.75, 3071.0, 1.0, 1.0, 1.0 },
      { -1024.0, 0.0, 0.5, 0.0, -700.0, 0.0, 0.5, 0.0, -350.0, 0.6, 0.5, 0.0, 3071.0, 0.6, 0.5,
        0.0 },
      Preset::PresetRange },
  };
  return presets;
}

namespace
{
std::string Format(double value)
{
  std::ostringstream out;
  out << value;
  return out.str();
}

// Reads `member` of `object`: an array of finite numbers, 4 per node, at least `minNodes`
// nodes, positions (every 4th) non-decreasing, the other three of each node in [0, 1].
bool ReadNodes(const Json::Value& object, const char* member, size_t minNodes,
  std::vector<double>& values, std::string& error)
{
  const Json::Value& array = object[member];
  if (!array.isArray())
  {
    error = std::string(member) + " must be an array of numbers";
    return false;
  }
  if (array.size() % 4 != 0 || array.size() < 4 * minNodes)
  {
    error = std::string(member) + " must hold 4 numbers per node and at least " +
      std::to_string(minNodes) + " node" + (minNodes > 1 ? "s" : "") + ", not " +
      std::to_string(array.size()) + " numbers";
    return false;
  }
  values.clear();
  for (Json::ArrayIndex i = 0; i < array.size(); ++i)
  {
    if (!array[i].isNumeric() || !std::isfinite(array[i].asDouble()))
    {
      error = std::string(member) + "[" + std::to_string(i) + "] is not a finite number";
      return false;
    }
    const double v = array[i].asDouble();
    if (i % 4 == 0 && !values.empty() && v < values[values.size() - 4])
    {
      error = std::string(member) + ": positions must not decrease (" + Format(v) + " after " +
        Format(values[values.size() - 4]) + ")";
      return false;
    }
    if (i % 4 != 0 && (v < 0.0 || v > 1.0))
    {
      error =
        std::string(member) + "[" + std::to_string(i) + "] = " + Format(v) + " is outside [0, 1]";
      return false;
    }
    values.push_back(v);
  }
  return true;
}

bool ReadPreset(const Json::Value& object, Preset& preset, std::string& error)
{
  if (!object.isObject())
  {
    error = "is not a JSON object";
    return false;
  }
  if (object.isMember("Name"))
  {
    if (!object["Name"].isString())
    {
      error = "Name must be a string";
      return false;
    }
    preset.Name = object["Name"].asString();
  }
  if (!object.isMember("RGBPoints"))
  {
    error = "has no RGBPoints (indexed colour maps are not supported)";
    return false;
  }
  if (!ReadNodes(object, "RGBPoints", 2, preset.RGBPoints, error))
  {
    return false;
  }
  if (!(preset.RGBPoints[preset.RGBPoints.size() - 4] > preset.RGBPoints[0]))
  {
    error = "RGBPoints span no range (first and last position are equal)";
    return false;
  }
  if (object.isMember("Points") && !ReadNodes(object, "Points", 1, preset.OpacityPoints, error))
  {
    return false;
  }
  if (object.isMember("ColorSpace"))
  {
    static const char* const spaces[] = { "RGB", "HSV", "Lab", "Lab/CIEDE2000", "Diverging",
      "Step" };
    const Json::Value& space = object["ColorSpace"];
    bool known = false;
    for (const char* s : spaces)
    {
      known = known || (space.isString() && space.asString() == s);
    }
    if (!known)
    {
      error = "ColorSpace must be one of RGB, HSV, Lab, Lab/CIEDE2000, Diverging, Step";
      return false;
    }
    preset.ColorSpace = space.asString();
  }
  return true;
}
} // namespace

bool ReadPresets(const std::string& fileName, std::vector<Preset>& presets, std::string& error)
{
  std::ifstream stream(fileName);
  if (!stream)
  {
    error = "cannot read transfer function file '" + fileName + "'";
    return false;
  }
  Json::CharReaderBuilder builder;
  Json::CharReaderBuilder::strictMode(&builder.settings_);
  Json::Value root;
  std::string parseErrors;
  if (!Json::parseFromStream(builder, stream, &root, &parseErrors))
  {
    error = fileName + ": not valid JSON: " + OneLine(parseErrors);
    return false;
  }
  Json::Value list = root;
  if (root.isObject())
  {
    list = Json::Value(Json::arrayValue);
    list.append(root);
  }
  if (!list.isArray() || list.empty())
  {
    error = fileName + ": expected a preset object or a non-empty array of presets";
    return false;
  }
  presets.clear();
  for (Json::ArrayIndex i = 0; i < list.size(); ++i)
  {
    Preset preset;
    preset.DefaultRange = Preset::DataRange;
    if (!ReadPreset(list[i], preset, error))
    {
      const std::string name =
        list[i].isObject() && list[i]["Name"].isString() ? list[i]["Name"].asString() : "";
      error = fileName + ": preset " + std::to_string(i + 1) +
        (name.empty() ? "" : " ('" + name + "')") + " " + error;
      return false;
    }
    presets.push_back(preset);
  }
  return true;
}

const Preset* FindPreset(
  const std::vector<Preset>& presets, const std::string& name, std::string& error)
{
  std::string names;
  for (const Preset& p : presets)
  {
    if (p.Name == name)
    {
      return &p;
    }
    names += (names.empty() ? "" : ", ") + p.Name;
  }
  error = "no preset named '" + name + "' (there are: " + names + ")";
  return nullptr;
}

void ApplyPreset(const Preset& preset, Preset::RangeType range, const double dataRange[2],
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity)
{
  const double low = preset.RGBPoints.front();
  const double high = preset.RGBPoints[preset.RGBPoints.size() - 4];
  double scale = 1.0, shift = 0.0;
  if (range == Preset::DataRange)
  {
    // x' = d0 + (x - low)(d1 - d0)/(high - low): exact up to double rounding (relative 1e-16).
    const double d0 = dataRange[0];
    const double d1 = dataRange[1] > dataRange[0] ? dataRange[1] : dataRange[0] + 1.0;
    scale = (d1 - d0) / (high - low);
    shift = d0 - low * scale;
  }
  auto map = [&](double x)
  {
    return shift + scale * x;
  };

  color->RemoveAllPoints();
  const std::string& space = preset.ColorSpace;
  if (space == "HSV")
  {
    color->SetColorSpaceToHSV();
  }
  else if (space == "Lab")
  {
    color->SetColorSpaceToLab();
  }
  else if (space == "Lab/CIEDE2000")
  {
    color->SetColorSpaceToLabCIEDE2000();
  }
  else if (space == "Diverging")
  {
    color->SetColorSpaceToDiverging();
  }
  else if (space == "Step")
  {
    color->SetColorSpaceToStep();
  }
  else
  {
    color->SetColorSpaceToRGB();
  }
  // A later node at the same position replaces the earlier one (vtkColorTransferFunction).
  const std::vector<double>& c = preset.RGBPoints;
  for (size_t i = 0; i < c.size(); i += 4)
  {
    color->AddRGBPoint(map(c[i]), c[i + 1], c[i + 2], c[i + 3]);
  }

  opacity->RemoveAllPoints();
  const std::vector<double>& o = preset.OpacityPoints;
  if (o.empty())
  {
    opacity->AddPoint(map(low), 0.0);
    opacity->AddPoint(map(high), 1.0);
  }
  for (size_t i = 0; i < o.size(); i += 4)
  {
    opacity->AddPoint(map(o[i]), o[i + 1], o[i + 2], o[i + 3]);
  }
}

} // namespace vgrender
