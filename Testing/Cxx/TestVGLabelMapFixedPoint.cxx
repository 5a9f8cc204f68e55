// Guards the label-map path end to end: mricron's AAL atlas → vtkVGLabelClassifier (unsigned
// char, non-premultiplied RGBA) → VTK's vtkFixedPointVolumeRayCastMapper with
// IndependentComponents off, in an offscreen window, against a committed baseline. Beyond the
// baseline it asserts what a wrong classification, colour bleeding or a lost table change
// would break: almost every covered pixel shows exactly one region's table colour, many
// regions are visible, and a region hidden through its table alpha disappears from the next
// frame (the table change reaches the mapper through the classifier's MTime).
//
// How VTK's mapper reads RGBA (IndependentComponents off, 4 components, unsigned char): the
// first three components are the colour, used directly (the colour transfer function is
// ignored); the fourth goes through the scalar-opacity function, which VTK takes from
// component 0's slot of the property and applies to component 3's value. The test sets it to
// the identity ramp 0 → 0, 255 → 1, so a voxel's opacity is its table alpha. The table's
// regions are opaque (alpha 1, which VTK's opacity correction for the sample distance keeps at
// 1) and the background transparent, so each ray shows the first region it meets.
//
// Interpolation: NEAREST. Trilinear interpolation of the RGBA output would average the colours
// of neighbouring labels at every boundary (colour bleeding: a pixel the colour of no region);
// nearest-label reconstruction shows each sample with exactly one label's colour, at the price
// of voxel-sized steps on the surface. The remaining mixed pixels come from the display
// helper's linear texture filtering (see TestVGCrossCheckFixedPoint), at region borders only.
//
// usage: TestVGLabelMapFixedPoint aal.nii.gz -V LabelMapFixedPoint.png -T tempdir
#include "vgTestChecks.h"
#include "vgTestScenes.h"
#include "vgVTKMappers.h" // FixSampleDistance
#include "vtkVGLabelClassifier.h"

#include "vtkCamera.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include "vgLabelTables.h"
#include "vgTestCompare.h"
#include "vgTestUtilities.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <set>
#include <string>

namespace
{
vgtest::Checks Expect;

struct RegionColours
{
  int Label = 0;
  unsigned char RGB[3];
};

// What the pixels of a frame show: covered pixels, those within `tolerance` per channel of a
// region colour, the regions seen, and the pixels showing one given region.
struct FrameStats
{
  vtkIdType Covered = 0;
  vtkIdType Pure = 0;
  vtkIdType Interior = 0; // covered pixels whose 8 neighbours have the same colour
  vtkIdType InteriorPure = 0;
  std::set<int> Regions;
  vtkIdType OfTarget = 0;
};

FrameStats Analyse(vtkImageData* frame, const std::vector<RegionColours>& regions, int target)
{
  const int tolerance = 6;
  FrameStats stats;
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(frame->GetPointData()->GetScalars());
  const int nc = rgb->GetNumberOfComponents();
  int dims[3];
  frame->GetDimensions(dims);
  auto near = [](const unsigned char* a, const unsigned char* b, int within)
  {
    return std::abs(a[0] - b[0]) <= within && std::abs(a[1] - b[1]) <= within &&
      std::abs(a[2] - b[2]) <= within;
  };
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      const unsigned char* c = rgb->GetPointer(nc * (x + dims[0] * y));
      if (c[0] <= 2 && c[1] <= 2 && c[2] <= 2)
      {
        continue;
      }
      ++stats.Covered;
      bool interior = x > 0 && y > 0 && x + 1 < dims[0] && y + 1 < dims[1];
      for (int dy = -1; interior && dy <= 1; ++dy)
      {
        for (int dx = -1; interior && dx <= 1; ++dx)
        {
          interior = near(c, rgb->GetPointer(nc * (x + dx + dims[0] * (y + dy))), 2);
        }
      }
      stats.Interior += interior ? 1 : 0;
      for (const RegionColours& region : regions)
      {
        if (near(c, region.RGB, tolerance))
        {
          ++stats.Pure;
          stats.InteriorPure += interior ? 1 : 0;
          stats.Regions.insert(region.Label);
          stats.OfTarget += region.Label == target ? 1 : 0;
          break; // region colours are at least 51/255 apart: at most one matches
        }
      }
    }
  }
  return stats;
}

void WritePNG(vtkImageData* image, int argc, char* argv[], const std::string& name)
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-T") == 0)
    {
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputData(image);
      writer->SetFileName((std::string(argv[i + 1]) + "/" + name).c_str());
      writer->Write();
    }
  }
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: " << argv[0] << " aal.nii.gz -V baseline.png -T dir\n";
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkImageData> atlas = vgtest::ReadLabelMap(argv[1]);
  if (!atlas)
  {
    return EXIT_FAILURE;
  }
  const std::vector<vtkIdType> histogram = vgtest::Histogram(atlas);
  vtkSmartPointer<vtkLookupTable> table =
    vgtest::RegionTable(histogram, vgtest::ReadRegionNames(argv[1]));
  std::vector<RegionColours> regions;
  for (vtkIdType i = 0; i < table->GetNumberOfAnnotatedValues(); ++i)
  {
    const int label = table->GetAnnotatedValue(i).ToInt();
    if (label == 0)
    {
      continue;
    }
    double rgba[4];
    table->GetIndexedColor(table->GetAnnotatedValueIndex(vtkVariant(label)), rgba);
    unsigned char bytes[4];
    vtkLookupTable::GetColorAsUnsignedChars(rgba, bytes);
    regions.push_back({ label, { bytes[0], bytes[1], bytes[2] } });
  }

  vtkNew<vtkVGLabelClassifier> classifier;
  classifier->SetInputData(atlas);
  classifier->SetLookupTable(table);
  classifier->SetOutputScalarTypeToUnsignedChar();

  vtkNew<vtkPiecewiseFunction> identity; // opacity = alpha / 255 of component 3
  identity->AddPoint(0.0, 0.0);
  identity->AddPoint(255.0, 1.0);
  vtkNew<vtkVolumeProperty> property;
  property->IndependentComponentsOff();
  property->SetScalarOpacity(identity);
  property->SetScalarOpacityUnitDistance(1.0); // one voxel (1 mm)
  property->SetInterpolationTypeToNearest();
  property->ShadeOff();

  vtkNew<vtkFixedPointVolumeRayCastMapper> mapper;
  mapper->SetInputConnection(classifier->GetOutputPort());
  vgexample::FixSampleDistance(mapper, 0.5);

  auto volume = vgtest::MakeVolume(mapper, property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  auto window = vgtest::OffscreenWindow(renderer, 320, 280);

  // From the left, in front and above (index i runs left to right, j back to front, k up).
  double bounds[6];
  atlas->GetBounds(bounds);
  const double centre[3] = { (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
    (bounds[4] + bounds[5]) / 2 };
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] - 500, centre[1] + 250, centre[2] + 220);
  camera->SetViewUp(0, 0, 1);
  camera->OrthogonalizeViewUp();
  camera->ParallelProjectionOn();
  camera->SetParallelScale(100);
  renderer->ResetCameraClippingRange();

  window->Render();
  auto frame = vgtest::Capture(window);
  WritePNG(frame, argc, argv, "LabelMapFixedPoint_all.png");

  // The region hidden in the second frame: Precentral_L, large and facing the camera.
  const int target = 1;
  const FrameStats all = Analyse(frame, regions, target);
  const double pure = static_cast<double>(all.Pure) / std::max<vtkIdType>(all.Covered, 1);
  const double interiorPure =
    static_cast<double>(all.InteriorPure) / std::max<vtkIdType>(all.Interior, 1);
  std::cout << "all regions: " << all.Covered << " covered pixels, " << 100 * pure
            << "% of them one region's colour; " << all.Interior << " interior pixels, "
            << 100 * interiorPure << "% of them one region's colour; " << all.Regions.size()
            << " regions seen, " << all.OfTarget << " pixels of region " << target << "\n";
  Expect(all.Covered > 320 * 280 / 4, "the brain covers the frame");
  Expect(all.Interior > all.Covered / 2 && interiorPure >= 0.995,
    "away from region borders (3x3 uniform), pixels show exactly one region's table colour");
  // Border pixels mix two colours through the display's linear texture filtering.
  Expect(pure >= 0.8, "at least 80% of all covered pixels show exactly one region's colour");
  Expect(all.Regions.size() >= 25, "at least 25 regions are visible");
  Expect(all.OfTarget >= 500, "Precentral_L is visible");

  // Hide Precentral_L through its table alpha: the classifier re-executes on the next render.
  const vtkIdType entry = table->GetAnnotatedValueIndex(vtkVariant(target));
  double rgba[4];
  table->GetTableValue(entry, rgba);
  table->SetTableValue(entry, rgba[0], rgba[1], rgba[2], 0.0);
  window->Render();
  auto hiddenFrame = vgtest::Capture(window);
  WritePNG(hiddenFrame, argc, argv, "LabelMapFixedPoint_hidden.png");
  const FrameStats hidden = Analyse(hiddenFrame, regions, target);
  std::cout << "region " << target << " hidden: " << hidden.OfTarget << " pixels of its colour, "
            << hidden.Regions.size() << " regions seen\n";
  Expect(hidden.OfTarget * 50 <= all.OfTarget,
    "a region with alpha 0 disappears (under 2% of its pixels left, border mixtures only)");

  // The baseline is the first frame, every region visible.
  table->SetTableValue(entry, rgba);
  Expect(vgtest::MatchesBaseline(argc, argv, frame), "frame matches the baseline");
  return Expect.Finish();
}
