// Writes the volumes the `vg render` tests read: the input NIfTI volume re-written as VTK XML
// image (.vti, vtkXMLImageDataWriter), MetaImage (.mha, vtkMetaImageWriter) and NRRD (.nrrd:
// VTK has no NRRD writer, so a NRRD0004 header and the raw little-endian voxels are written
// here), for the round-trip test (each must render exactly like the NIfTI file); and volumes
// that are images but not renderable ones, for the bad-input tests: a 2-D slice, a
// 3-component volume, an all-NaN float volume, an empty file, and a NRRD whose header
// promises more voxels than it holds.
//
// usage: TestVGRenderWriteFormats input.nii.gz outdir
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMetaImageWriter.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkXMLImageDataWriter.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>

namespace
{
// Inline (base64) data, not VTK's default appended block: Debian 12's expat (2.5.0 with the
// reparse-deferral security backport) makes ParaView 5.11's vtkXMLDataParser stop at an appended
// block ("junk after document element"), a VTK bug fixed in VTK 9.3.1; vg render reports that
// error in one line with a hint.
bool WriteXML(vtkImageData* image, const std::string& path)
{
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetDataModeToBinary();
  writer->SetFileName(path.c_str());
  return writer->Write() == 1;
}

// A NRRD0004 file with the voxels inline after the blank line that ends the header.
// `declaredSlices` lets the header claim more slices than the data holds.
bool WriteNrrd(vtkImageData* image, const std::string& path, int declaredSlices)
{
  int dims[3];
  image->GetDimensions(dims);
  const double* spacing = image->GetSpacing();
  const double* origin = image->GetOrigin();
  std::ofstream out(path, std::ios::binary);
  out << "NRRD0004\n"
      << "type: unsigned char\n"
      << "dimension: 3\n"
      << "space dimension: 3\n"
      << "sizes: " << dims[0] << " " << dims[1] << " " << declaredSlices << "\n"
      << "space directions: (" << spacing[0] << ",0,0) (0," << spacing[1] << ",0) (0,0,"
      << spacing[2] << ")\n"
      << "space origin: (" << origin[0] << "," << origin[1] << "," << origin[2] << ")\n"
      << "encoding: raw\n"
      << "endian: little\n\n";
  const auto* voxels = static_cast<const char*>(image->GetScalarPointer());
  out.write(voxels, static_cast<std::streamsize>(image->GetNumberOfPoints()));
  return static_cast<bool>(out);
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::fprintf(stderr, "usage: %s input.nii.gz outdir\n", argv[0]);
    return EXIT_FAILURE;
  }
  const std::string dir = argv[2];
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  vtkImageData* volume = reader->GetOutput();
  if (volume->GetScalarType() != VTK_UNSIGNED_CHAR || volume->GetNumberOfPoints() < 8)
  {
    std::fprintf(stderr, "%s: expected an unsigned char volume\n", argv[1]);
    return EXIT_FAILURE;
  }
  int dims[3];
  volume->GetDimensions(dims);

  bool ok = WriteXML(volume, dir + "/volume.vti");
  vtkNew<vtkMetaImageWriter> meta;
  meta->SetInputData(volume);
  meta->SetFileName((dir + "/volume.mha").c_str());
  meta->SetCompression(false);
  meta->Write();
  ok = ok && meta->GetErrorCode() == 0;
  ok = ok && WriteNrrd(volume, dir + "/volume.nrrd", dims[2]);
  ok = ok && WriteNrrd(volume, dir + "/truncated.nrrd", dims[2] + 10);

  // One slice: an image, not a volume.
  vtkNew<vtkImageData> slice;
  slice->SetDimensions(dims[0], dims[1], 1);
  slice->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  slice->GetPointData()->GetScalars()->Fill(0);
  ok = ok && WriteXML(slice, dir + "/slice.vti");
  // Three components per voxel (a colour volume the renderer does not take).
  vtkNew<vtkImageData> rgb;
  rgb->SetDimensions(8, 8, 8);
  rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  rgb->GetPointData()->GetScalars()->Fill(0);
  ok = ok && WriteXML(rgb, dir + "/rgb.vti");
  // Float voxels that are all NaN: no finite value to place a transfer function on.
  vtkNew<vtkImageData> nan;
  nan->SetDimensions(4, 4, 4);
  nan->AllocateScalars(VTK_FLOAT, 1);
  nan->GetPointData()->GetScalars()->Fill(std::numeric_limits<double>::quiet_NaN());
  ok = ok && WriteXML(nan, dir + "/nan.vti");
  ok = ok && static_cast<bool>(std::ofstream(dir + "/empty.nii"));
  if (!ok)
  {
    std::fprintf(stderr, "could not write the test volumes into %s\n", dir.c_str());
    return EXIT_FAILURE;
  }
  std::printf(
    "wrote volume.vti, volume.mha, volume.nrrd and the bad inputs into %s\n", dir.c_str());
  return EXIT_SUCCESS;
}
