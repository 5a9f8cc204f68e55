/**
 * @file vgRenderPresets.h
 * @brief Transfer functions for `vg render`: ParaView's colour-map preset JSON and three
 * built-in presets, turned into a vtkColorTransferFunction and a vtkPiecewiseFunction.
 *
 * The JSON format is the one ParaView's preset dialog imports and exports (its
 * ColorMaps.json): one preset object or an array of them, each with
 *   "Name": string,
 *   "RGBPoints": [x0, r0, g0, b0, x1, r1, g1, b1, ...]  (colours in [0,1], x non-decreasing),
 *   "Points": [x0, o0, mid0, sharp0, ...]  optional opacity nodes (o, mid, sharpness in [0,1]),
 *   "ColorSpace": "RGB" | "HSV" | "Lab" | "Lab/CIEDE2000" | "Diverging" | "Step"  (default RGB).
 * Other members ("NanColor", "Creator", ...) are ignored; a preset without RGBPoints (an indexed
 * or categorical map) is refused. Without "Points" the opacity is a linear ramp from 0 at the
 * lowest colour position to 1 at the highest, ParaView's default opacity.
 *
 * Where the positions lie (Range):
 * - DataRange: the positions are rescaled linearly so that the lowest and highest RGBPoints
 *   position land on the volume's scalar range; the opacity nodes go through the same map, so
 *   colour and opacity stay aligned. This is what ParaView does when it applies a preset.
 * - PresetRange: the positions are scalar values and used as they are.
 * Built-in presets: "mri" has positions in [0,1] meant for DataRange (a T1 MRI of any value
 * range: background and noise transparent, soft tissue faint and warm, bright tissue opaque);
 * "ct-bone" and "ct-skin" are in Hounsfield units (air -1024, water 0, bone from about +200)
 * meant for PresetRange: bone opaque from 200 to 1000 HU, respectively the air/skin boundary
 * (-700 to -350 HU) opaque.
 */
#ifndef vgRenderPresets_h
#define vgRenderPresets_h

#include <string>
#include <vector>

class vtkColorTransferFunction;
class vtkPiecewiseFunction;

namespace vgrender
{

struct Preset
{
  enum RangeType
  {
    DataRange,
    PresetRange
  };
  std::string Name;
  std::string ColorSpace = "RGB";
  std::vector<double> RGBPoints;      // x, r, g, b per node
  std::vector<double> OpacityPoints;  // x, opacity, midpoint, sharpness per node; may be empty
  RangeType DefaultRange = DataRange; // what "--tf-range auto" means for this preset
};

/// The built-in presets: mri, ct-bone, ct-skin.
const std::vector<Preset>& BuiltInPresets();

/**
 * Reads and validates a ParaView preset JSON file. Returns false with a one-line `error`
 * (naming the file and, for a malformed file, the parser's line and column) on a missing or
 * unreadable file, malformed JSON, or a preset that breaks the rules above.
 */
bool ReadPresets(const std::string& fileName, std::vector<Preset>& presets, std::string& error);

/// The preset called `name` (all presets' names listed in `error` when there is none).
const Preset* FindPreset(
  const std::vector<Preset>& presets, const std::string& name, std::string& error);

/**
 * Fills `color` and `opacity` from `preset`, positions mapped per `range` onto
 * `dataRange` (a constant volume, dataRange[0] == dataRange[1], maps onto [v, v + 1]).
 */
void ApplyPreset(const Preset& preset, Preset::RangeType range, const double dataRange[2],
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity);

} // namespace vgrender

#endif
