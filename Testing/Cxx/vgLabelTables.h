/**
 * @file vgLabelTables.h
 * @brief The AAL label atlas (mricron's aal.nii.gz) as the label tests use it: its region
 * names, a label histogram, and a categorical vtkLookupTable with one annotation per label.
 */
#ifndef vgLabelTables_h
#define vgLabelTables_h

#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace vgtest
{

/// Reads a label map with vtkNIFTIImageReader; nullptr (and a message) when it cannot.
inline vtkSmartPointer<vtkImageData> ReadLabelMap(const std::string& file)
{
  vtkNew<vtkNIFTIImageReader> reader;
  if (!reader->CanReadFile(file.c_str()))
  {
    std::cerr << "Cannot read " << file << " (install mricron-data: ./vg setup).\n";
    return nullptr;
  }
  reader->SetFileName(file.c_str());
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  return image;
}

/// Region names by label from mricron's "<label> <name> <code>" text file next to the atlas
/// (aal.nii.gz → aal.nii.txt); empty when there is none.
inline std::map<int, std::string> ReadRegionNames(const std::string& atlasFile)
{
  std::map<int, std::string> names;
  std::string txt = atlasFile;
  const std::string gz = ".gz";
  if (txt.size() > gz.size() && txt.compare(txt.size() - gz.size(), gz.size(), gz) == 0)
  {
    txt.replace(txt.size() - gz.size(), gz.size(), ".txt");
  }
  std::ifstream in(txt);
  std::string line;
  while (std::getline(in, line))
  {
    std::istringstream fields(line);
    int label = 0;
    std::string name;
    if (fields >> label >> name)
    {
      names[label] = name;
    }
  }
  return names;
}

/// Voxels per value of an unsigned char label map (256 bins).
inline std::vector<vtkIdType> Histogram(vtkImageData* labels)
{
  std::vector<vtkIdType> counts(256, 0);
  auto* values = vtkUnsignedCharArray::SafeDownCast(labels->GetPointData()->GetScalars());
  for (vtkIdType i = 0; values && i < values->GetNumberOfValues(); ++i)
  {
    ++counts[values->GetValue(i)];
  }
  return counts;
}

/// Colour of region label l ≥ 1: a point of the 5-level lattice {0.2, ..., 1}³ (125 colours at
/// least 51/255 apart per channel), visited with stride 37 so neighbouring labels (and the
/// left/right pairs, numbered consecutively) get unrelated colours.
inline void RegionColor(int label, double rgb[3])
{
  const int k = (label * 37) % 125;
  rgb[0] = 0.2 * (1 + k % 5);
  rgb[1] = 0.2 * (1 + (k / 5) % 5);
  rgb[2] = 0.2 * (1 + k / 25);
}

/**
 * A categorical table for the labels present in `histogram`: table entry i and annotation i
 * belong to the i-th present label in ascending order (so GetAnnotatedValueIndex(label) is i),
 * annotated with its region name; label 0 is "Background", black and transparent; the regions
 * are opaque, coloured by RegionColor.
 */
inline vtkSmartPointer<vtkLookupTable> RegionTable(const std::vector<vtkIdType>& histogram,
  const std::map<int, std::string>& names)
{
  std::vector<int> present;
  for (int label = 0; label < static_cast<int>(histogram.size()); ++label)
  {
    if (histogram[label] > 0)
    {
      present.push_back(label);
    }
  }
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(static_cast<vtkIdType>(present.size()));
  table->IndexedLookupOn();
  for (std::size_t i = 0; i < present.size(); ++i)
  {
    const int label = present[i];
    double rgb[3] = { 0, 0, 0 };
    if (label != 0)
    {
      RegionColor(label, rgb);
    }
    table->SetTableValue(static_cast<vtkIdType>(i), rgb[0], rgb[1], rgb[2], label == 0 ? 0.0 : 1.0);
    const auto name = names.find(label);
    table->SetAnnotation(vtkVariant(label),
      label == 0 ? std::string("Background")
                 : (name != names.end() ? name->second : "label " + std::to_string(label)));
  }
  return table;
}

} // namespace vgtest

#endif
