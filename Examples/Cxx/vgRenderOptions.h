/**
 * @file vgRenderOptions.h
 * @brief The command line of `vg render` (vgRender): what it accepts, parsed strictly so that
 * a typo is an error rather than a silently different picture.
 */
#ifndef vgRenderOptions_h
#define vgRenderOptions_h

#include <string>

namespace vgrender
{

/// Exit codes: 0 success, 1 bad input data or a failed render, 2 a bad command line (or a
/// technique this build lacks).
enum ExitCode
{
  ExitSuccess = 0,
  ExitBadInput = 1,
  ExitUsage = 2
};

struct Options
{
  std::string Input;
  std::string Output;
  std::string Technique = "raycast"; // raycast | splat
  std::string Mode = "composite";    // composite | mip | minip | average | additive | iso
  std::string Preset;                // a built-in name, or a name inside TransferFunctionFile
  std::string TransferFunctionFile;  // ParaView colour-map preset JSON
  std::string TransferFunctionRange = "auto"; // auto | data | preset (see vgRenderPresets.h)
  int Width = 512;
  int Height = 512;
  double AzimuthDegrees = 0.0;
  double ElevationDegrees = 0.0;
  double Zoom = 1.0;
  bool Parallel = false;
  bool Shade = false;
  bool ExactExtremum = false; // mip/minip: the exact extreme of the reconstruction per ray
  int Refinement = 0;         // mip/minip: halvings of the step about the extreme sample
  bool HaveIsoValue = false;
  double IsoValue = 0.0;
  double SampleDistanceWorld = 0.0; // 0: the mapper's default (half the smallest spacing)
  int Threads = 0;                  // 0: all cores
  double Background[3] = { 0.0, 0.0, 0.0 };
  bool Help = false;
};

/// `text` on one line: line breaks and tabs become spaces, runs of spaces one, none at the end.
std::string OneLine(std::string text);

/// The usage text printed by --help.
const char* Usage();

/**
 * Parses argv[1..argc-1] (options as "--name value" or "--name=value", the volume as the one
 * positional argument). Returns false with a one-line `error` on an unknown option, a missing
 * or malformed value, a value out of range, or a missing volume or -o. --help sets Help and
 * returns true without checking the rest.
 */
bool ParseOptions(int argc, char* argv[], Options& options, std::string& error);

} // namespace vgrender

#endif
