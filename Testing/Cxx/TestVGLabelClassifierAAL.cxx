// Guards vtkVGLabelClassifier on a real label map, mricron's AAL atlas (181 x 217 x 181 unsigned
// char, labels 0..116): with one annotation per label present the per-label counts must equal
// the atlas's own histogram, nothing may be unlisted, and every voxel must carry its label's
// table entry; with two labels' annotations removed exactly their voxels become (0,0,0,0) and
// are counted; 1 and 2 threads must give the same bytes. Prints the classification rate.
//
// usage: TestVGLabelClassifierAAL /usr/share/mricron/templates/aal.nii.gz
#include "vgTestChecks.h"
#include "vtkVGLabelClassifier.h"

#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include "vgLabelTables.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

namespace
{
vgtest::Checks Expect;

// Best of five runs after a warm-up, in voxels per second. The warm-up allocates the 27 MiB
// output and pays its first-touch page faults (several times the mapping itself); later runs
// reuse it, so the best run measures the mapping.
double Rate(vtkVGLabelClassifier* classifier, vtkIdType voxels)
{
  classifier->Modified();
  classifier->Update();
  double best = 1e30;
  for (int run = 0; run < 5; ++run)
  {
    classifier->Modified();
    const auto start = std::chrono::steady_clock::now();
    classifier->Update();
    const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
    best = std::min(best, seconds.count());
  }
  return static_cast<double>(voxels) / best;
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string file = argc > 1 ? argv[1] : "/usr/share/mricron/templates/aal.nii.gz";
  vtkSmartPointer<vtkImageData> atlas = vgtest::ReadLabelMap(file);
  if (!atlas)
  {
    return EXIT_FAILURE;
  }
  auto* labels = vtkUnsignedCharArray::SafeDownCast(atlas->GetPointData()->GetScalars());
  Expect(labels != nullptr, "the atlas is unsigned char");
  if (!labels)
  {
    return EXIT_FAILURE;
  }
  const vtkIdType voxels = atlas->GetNumberOfPoints();
  const std::vector<vtkIdType> histogram = vgtest::Histogram(atlas);
  const std::map<int, std::string> names = vgtest::ReadRegionNames(file);
  int present = 0, maxLabel = 0;
  for (int v = 0; v < 256; ++v)
  {
    if (histogram[v])
    {
      ++present;
      maxLabel = v;
    }
  }
  std::cout << file << ": " << voxels << " voxels, " << present << " labels up to " << maxLabel
            << ", " << names.size() << " region names\n";
  Expect(present == 117 && maxLabel == 116, "AAL has labels 0..116");

  vtkSmartPointer<vtkLookupTable> table = vgtest::RegionTable(histogram, names);
  vtkNew<vtkVGLabelClassifier> classifier;
  classifier->SetInputData(atlas);
  classifier->SetLookupTable(table);
  classifier->ComputeLabelCountsOn();
  classifier->SetNumberOfThreads(1);
  classifier->Update();

  Expect(classifier->GetNumberOfUnlistedVoxels() == 0, "every voxel's label is listed");
  Expect(classifier->GetNumberOfListedLabels() == present, "117 listed labels");
  bool countsMatch = true;
  for (int v = 0; v < 256; ++v)
  {
    const vtkIdType count =
      classifier->GetLabelVoxelCount(vtkVariant(static_cast<unsigned char>(v)));
    countsMatch = countsMatch && count == (histogram[v] ? histogram[v] : -1);
  }
  Expect(countsMatch, "per-label counts equal the atlas histogram");
  std::cout << "  background " << histogram[0] << " voxels, " << names.at(1) << " (1) "
            << histogram[1] << ", " << names.at(116) << " (116) " << histogram[116] << "\n";

  auto* rgba =
    vtkUnsignedCharArray::SafeDownCast(classifier->GetOutput()->GetPointData()->GetScalars());
  vtkIdType wrong = 0;
  for (vtkIdType i = 0; rgba && i < voxels; ++i)
  {
    const unsigned char label = labels->GetValue(i);
    double entry[4];
    table->GetIndexedColor(table->GetAnnotatedValueIndex(vtkVariant(label)), entry);
    unsigned char expected[4];
    vtkLookupTable::GetColorAsUnsignedChars(entry, expected);
    wrong += std::memcmp(rgba->GetPointer(4 * i), expected, 4) != 0 ? 1 : 0;
  }
  Expect(
    rgba && wrong == 0, "every voxel carries its label's table entry (background transparent)");

  // The same bytes on two threads.
  vtkNew<vtkVGLabelClassifier> twoThreads;
  twoThreads->SetInputData(atlas);
  twoThreads->SetLookupTable(table);
  twoThreads->SetNumberOfThreads(2);
  twoThreads->Update();
  auto* rgba2 =
    vtkUnsignedCharArray::SafeDownCast(twoThreads->GetOutput()->GetPointData()->GetScalars());
  Expect(rgba && rgba2 && std::memcmp(rgba->GetPointer(0), rgba2->GetPointer(0), 4 * voxels) == 0,
    "1 and 2 threads give identical output");

  // Speed (printed, not asserted): unsigned char output, counts off.
  classifier->ComputeLabelCountsOff();
  const double one = Rate(classifier, voxels);
  const double two = Rate(twoThreads, voxels);
  std::cout << "  classification rate: " << one / 1e6 << " Mvoxel/s on 1 thread, " << two / 1e6
            << " Mvoxel/s on 2 threads\n";

  // Unlisting two regions: exactly their voxels become transparent and are counted.
  table->RemoveAnnotation(vtkVariant(1));
  table->RemoveAnnotation(vtkVariant(116));
  classifier->ComputeLabelCountsOn();
  classifier->Update();
  Expect(classifier->GetNumberOfUnlistedVoxels() == histogram[1] + histogram[116],
    "with labels 1 and 116 unlisted, their " + std::to_string(histogram[1] + histogram[116]) +
      " voxels are counted as unlisted");
  Expect(classifier->GetLabelVoxelCount(vtkVariant(1)) == -1 &&
      classifier->GetLabelVoxelCount(vtkVariant(2)) == histogram[2],
    "label 1 no longer listed, label 2 still counted");
  rgba = vtkUnsignedCharArray::SafeDownCast(classifier->GetOutput()->GetPointData()->GetScalars());
  vtkIdType clearedWrong = 0;
  for (vtkIdType i = 0; rgba && i < voxels; ++i)
  {
    const unsigned char label = labels->GetValue(i);
    if (label == 1 || label == 116)
    {
      const unsigned char* p = rgba->GetPointer(4 * i);
      clearedWrong += (p[0] | p[1] | p[2] | p[3]) != 0 ? 1 : 0;
    }
  }
  Expect(rgba && clearedWrong == 0, "unlisted voxels are (0,0,0,0)");

  return Expect.Finish();
}
