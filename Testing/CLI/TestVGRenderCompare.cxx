// Checks a PNG written by `vg render`: either against a committed baseline with vtkTesting
// ("-V baseline.png -T tempdir", the C++ tests' convention; a missing baseline fails), or pixel
// for pixel against another render ("--same-as other.png": every channel equal), which the
// round-trip test uses to show that a volume renders identically from each file format.
// Either way the image must not be blank: a renderer that silently draws nothing fails.
//
// usage: TestVGRenderCompare image.png (-V baseline.png -T dir | --same-as other.png)
#include "vgTestUtilities.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
vtkSmartPointer<vtkImageData> ReadPNG(const char* path)
{
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path))
  {
    std::fprintf(stderr, "cannot read the PNG %s\n", path);
    return nullptr;
  }
  reader->SetFileName(path);
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(reader->GetOutput());
  return image;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(
      stderr, "usage: %s image.png (-V baseline.png -T dir | --same-as other.png)\n", argv[0]);
    return EXIT_FAILURE;
  }
  auto image = ReadPNG(argv[1]);
  if (!image)
  {
    return EXIT_FAILURE;
  }
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  if (!pixels || pixels->GetNumberOfComponents() != 3)
  {
    std::fprintf(stderr, "%s: expected 8-bit RGB\n", argv[1]);
    return EXIT_FAILURE;
  }
  double range[2];
  pixels->GetRange(range, -1); // the largest tuple norm
  if (!(range[1] > 0))
  {
    std::fprintf(stderr, "%s is blank\n", argv[1]);
    return EXIT_FAILURE;
  }
  if (std::strcmp(argv[2], "--same-as") == 0 && argc == 4)
  {
    auto other = ReadPNG(argv[3]);
    if (!other)
    {
      return EXIT_FAILURE;
    }
    int a[3], b[3];
    image->GetDimensions(a);
    other->GetDimensions(b);
    auto* theirs = vtkUnsignedCharArray::SafeDownCast(other->GetPointData()->GetScalars());
    if (a[0] != b[0] || a[1] != b[1] || !theirs || theirs->GetNumberOfComponents() != 3)
    {
      std::fprintf(stderr, "%s and %s differ in size or layout\n", argv[1], argv[3]);
      return EXIT_FAILURE;
    }
    vtkIdType differing = 0;
    for (vtkIdType i = 0; i < pixels->GetNumberOfValues(); ++i)
    {
      differing += pixels->GetValue(i) != theirs->GetValue(i) ? 1 : 0;
    }
    std::printf("%lld of %lld channel values differ\n", static_cast<long long>(differing),
      static_cast<long long>(pixels->GetNumberOfValues()));
    return differing == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  return vgtest::MatchesBaseline(argc - 1, argv + 1, image) ? EXIT_SUCCESS : EXIT_FAILURE;
}
