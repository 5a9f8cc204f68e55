#include "vgRenderOptions.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>
#include <vector>

namespace vgrender
{

const char* Usage()
{
  return R"(usage: vg render VOLUME -o OUT.png [options]

Renders VOLUME (NIfTI .nii/.nii.gz, MetaImage .mha/.mhd, VTK XML image .vti, NRRD .nrrd/.nhdr)
with VolumeGraphics' CPU volume renderer into a PNG, without a window.

  -o, --output FILE.png      the image to write (required)
  --technique raycast|splat  renderer (default raycast; splat needs vtkVGSplatMapper)
  --mode MODE                composite (default), mip, minip, average, additive, iso
  --iso VALUE                the iso value of --mode iso (required there)
  --preset NAME              built-in transfer function: mri (default), ct-bone, ct-skin;
                             with --tf, the preset of that name in the file
  --tf FILE.json             ParaView colour-map preset JSON (RGBPoints, optional Points)
  --tf-range auto|data|preset  where the transfer function's positions lie: data = rescale
                             them linearly onto the volume's scalar range (ParaView's way of
                             applying a preset), preset = use them as they are; auto (default):
                             data for --tf files and mri, preset for ct-bone and ct-skin (HU)
  --shade                    Blinn-Phong shading with a headlight (composite; iso always shades)
  --exact-extremum           mip, minip: the exact extreme of the trilinear reconstruction along
                             each ray instead of that of its samples (no sample distance)
  --refine N                 mip, minip: N halvings of the step about each ray's extreme sample
                             (0..16, default 0; no effect with --exact-extremum)
  --size WxH                 image size in pixels (default 512x512)
  --azimuth DEG              rotate the camera about the view-up axis (default 0)
  --elevation DEG            rotate the camera up or down (default 0)
  --zoom FACTOR              > 1 magnifies (default 1: the whole volume fits)
  --parallel                 orthographic projection (default perspective, 30 degree view)
  --sample-distance D        ray sample spacing in world units (default half the voxel spacing)
  --threads N                worker threads (default 0: all cores)
  --background R,G,B         background colour, each in [0,1] (default 0,0,0)
  -h, --help                 this text

The default view looks at the volume's centre along -y with +z up: the front of the head for
RAS-oriented medical images. Exit status: 0 written, 1 bad input data, 2 bad command line.
)";
}

std::string OneLine(std::string text)
{
  for (char& c : text)
  {
    c = (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
  }
  std::string out;
  for (char c : text)
  {
    if (!(c == ' ' && (out.empty() || out.back() == ' ')))
    {
      out += c;
    }
  }
  while (!out.empty() && out.back() == ' ')
  {
    out.pop_back();
  }
  return out;
}

namespace
{
bool ParseDouble(const std::string& text, double& value)
{
  if (text.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(value);
}

bool ParseInt(const std::string& text, int& value)
{
  if (text.empty() || text[0] == '+' || std::isspace(static_cast<unsigned char>(text[0])))
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || end != text.c_str() + text.size() || v < -1000000 || v > 1000000)
  {
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

bool ParseSize(const std::string& text, int& width, int& height)
{
  const auto x = text.find('x');
  if (x == std::string::npos)
  {
    return false;
  }
  return ParseInt(text.substr(0, x), width) && ParseInt(text.substr(x + 1), height) && width >= 1 &&
    height >= 1 && width <= 16384 && height <= 16384;
}

bool ParseColour(const std::string& text, double rgb[3])
{
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, ',');)
  {
    parts.push_back(part);
  }
  if (parts.size() != 3 || text.back() == ',')
  {
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    if (!ParseDouble(parts[c], rgb[c]) || rgb[c] < 0.0 || rgb[c] > 1.0)
    {
      return false;
    }
  }
  return true;
}

bool OneOf(const std::string& value, const std::vector<std::string>& allowed)
{
  for (const std::string& a : allowed)
  {
    if (value == a)
    {
      return true;
    }
  }
  return false;
}
using Parser = std::function<bool(const std::string&)>;

/// --name's parser of a finite number into target; positive ones must be > 0.
Parser Number(const char* name, double& target, bool positive, std::string& error)
{
  return [&target, &error, name, positive](const std::string& v)
  {
    if (!ParseDouble(v, target) || (positive && !(target > 0.0)))
    {
      error = std::string("--") + name + " needs a " + (positive ? "number > 0" : "finite number") +
        ", not '" + v + "'";
      return false;
    }
    return true;
  };
}

/// --name's parser of an integer in [lo, hi] into target.
Parser Integer(const char* name, int& target, int lo, int hi, std::string& error)
{
  return [&target, &error, name, lo, hi](const std::string& v)
  {
    if (!ParseInt(v, target) || target < lo || target > hi)
    {
      error = std::string("--") + name + " needs an integer in " + std::to_string(lo) + ".." +
        std::to_string(hi) + ", not '" + v + "'";
      return false;
    }
    return true;
  };
}

/// --name's parser of one of `allowed` into target.
Parser Choice(
  const char* name, std::string& target, std::vector<std::string> allowed, std::string& error)
{
  return [&target, &error, name, allowed](const std::string& v)
  {
    if (!OneOf(v, allowed))
    {
      std::string list;
      for (const std::string& s : allowed)
      {
        list += (list.empty() ? "" : "|") + s;
      }
      error = std::string("--") + name + " must be one of " + list + ", not '" + v + "'";
      return false;
    }
    target = v;
    return true;
  };
}

/// --name's parser of a non-empty text into target.
Parser Text(const char* name, std::string& target, std::string& error)
{
  return [&target, &error, name](const std::string& v)
  {
    if (v.empty())
    {
      error = std::string("--") + name + " needs a non-empty value";
      return false;
    }
    target = v;
    return true;
  };
}

/// The options with a value: each one's parser, which stores into `o` or returns false with
/// `error` set (both must outlive the parsers).
std::map<std::string, Parser> ValuedOptions(Options& o, std::string& error)
{
  return {
    { "output", Text("output", o.Output, error) },
    { "technique", Choice("technique", o.Technique, { "raycast", "splat" }, error) },
    { "mode",
      Choice(
        "mode", o.Mode, { "composite", "mip", "minip", "average", "additive", "iso" }, error) },
    { "preset", Text("preset", o.Preset, error) },
    { "tf", Text("tf", o.TransferFunctionFile, error) },
    { "tf-range",
      Choice("tf-range", o.TransferFunctionRange, { "auto", "data", "preset" }, error) },
    { "size",
      [&](const std::string& v)
      {
        if (!ParseSize(v, o.Width, o.Height))
        {
          error = "--size needs WIDTHxHEIGHT with each in 1..16384, not '" + v + "'";
          return false;
        }
        return true;
      } },
    { "azimuth", Number("azimuth", o.AzimuthDegrees, false, error) },
    { "elevation", Number("elevation", o.ElevationDegrees, false, error) },
    { "zoom", Number("zoom", o.Zoom, true, error) },
    { "iso",
      [&](const std::string& v)
      {
        o.HaveIsoValue = ParseDouble(v, o.IsoValue);
        if (!o.HaveIsoValue)
        {
          error = "--iso needs a finite number, not '" + v + "'";
        }
        return o.HaveIsoValue;
      } },
    { "sample-distance", Number("sample-distance", o.SampleDistanceWorld, true, error) },
    { "refine", Integer("refine", o.Refinement, 0, 16, error) },
    { "threads", Integer("threads", o.Threads, 0, 256, error) },
    { "background",
      [&](const std::string& v)
      {
        if (!ParseColour(v, o.Background))
        {
          error = "--background needs R,G,B with each in [0,1], not '" + v + "'";
          return false;
        }
        return true;
      } },
  };
}

/// The options without a value: the flag each one sets.
std::map<std::string, bool*> FlagOptions(Options& o)
{
  return {
    { "parallel", &o.Parallel },
    { "shade", &o.Shade },
    { "exact-extremum", &o.ExactExtremum },
    { "help", &o.Help },
  };
}

/// Reads the command line: each option through its flag or parser (as --name VALUE or
/// --name=VALUE, -o and -h for --output and --help), the rest into `positional`.
bool ReadArguments(
  int argc, char* argv[], Options& o, std::vector<std::string>& positional, std::string& error)
{
  const std::map<std::string, Parser> valued = ValuedOptions(o, error);
  const std::map<std::string, bool*> flags = FlagOptions(o);
  for (int i = 1; i < argc; ++i)
  {
    std::string arg = argv[i];
    if (arg == "-o")
    {
      arg = "--output";
    }
    else if (arg == "-h")
    {
      arg = "--help";
    }
    if (arg.size() < 2 || arg[0] != '-' || arg == "-")
    {
      positional.push_back(arg);
      continue;
    }
    if (arg.compare(0, 2, "--") != 0)
    {
      error = "unknown option '" + arg + "' (see --help)";
      return false;
    }
    std::string name = arg.substr(2), value;
    const auto equals = name.find('=');
    const bool inlineValue = equals != std::string::npos;
    if (inlineValue)
    {
      value = name.substr(equals + 1);
      name = name.substr(0, equals);
    }
    if (const auto flag = flags.find(name); flag != flags.end())
    {
      if (inlineValue)
      {
        error = "--" + name + " takes no value";
        return false;
      }
      *flag->second = true;
      continue;
    }
    const auto parser = valued.find(name);
    if (parser == valued.end())
    {
      error = "unknown option '--" + name + "' (see --help)";
      return false;
    }
    if (!inlineValue)
    {
      if (i + 1 >= argc)
      {
        error = "--" + name + " needs a value";
        return false;
      }
      value = argv[++i];
    }
    if (!parser->second(value))
    {
      return false;
    }
  }
  return true;
}

/// The rules between options: one volume, an output, --iso with --mode iso only, the extremum
/// options with MIP / MinIP ray casting only.
bool CheckCombination(Options& o, const std::vector<std::string>& positional, std::string& error)
{
  if (o.Help)
  {
    return true;
  }
  if (positional.size() != 1)
  {
    error = positional.empty()
      ? "no volume given (see --help)"
      : "more than one volume given: '" + positional[0] + "' and '" + positional[1] + "'";
    return false;
  }
  o.Input = positional[0];
  if (o.Output.empty())
  {
    error = "no output image given: use -o OUT.png";
    return false;
  }
  if (o.Mode == "iso" && !o.HaveIsoValue)
  {
    error = "--mode iso needs --iso VALUE";
    return false;
  }
  if (o.Mode != "iso" && o.HaveIsoValue)
  {
    error = "--iso applies to --mode iso only";
    return false;
  }
  if (o.ExactExtremum && ((o.Mode != "mip" && o.Mode != "minip") || o.Technique != "raycast"))
  {
    error = "--exact-extremum applies to --mode mip or minip with --technique raycast only";
    return false;
  }
  if (o.Refinement > 0 && ((o.Mode != "mip" && o.Mode != "minip") || o.Technique != "raycast"))
  {
    error = "--refine applies to --mode mip or minip with --technique raycast only";
    return false;
  }
  return true;
}
} // namespace

bool ParseOptions(int argc, char* argv[], Options& o, std::string& error)
{
  std::vector<std::string> positional;
  return ReadArguments(argc, argv, o, positional, error) && CheckCombination(o, positional, error);
}

} // namespace vgrender
