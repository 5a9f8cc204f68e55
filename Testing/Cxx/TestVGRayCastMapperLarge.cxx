// Guards 64-bit voxel indexing: a volume of more than 2³¹ voxels (1400 x 1300 x 1210 unsigned
// char, 2.20 G voxels, 2.2 GB) whose only non-zero voxels lie in a small cube at the far corner,
// where the linear index exceeds 2³¹. A 32-bit index would wrap there and read the zero voxels
// near the start (or outside the array); the test needs the cube to appear exactly where it is,
// in MIP and in composite, with space leaping on (its block ranges index the same way).
// When the 2.2 GB cannot be allocated it exits with 77, which ctest reports as skipped (not as
// passed).
#include "vgTestScenes.h"
#include "vtkVGRayCastMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdint>
#include <cstring>
#include <iostream>
#include <new>

int main()
{
  const int dims[3] = { 1400, 1300, 1210 };
  const std::int64_t total = std::int64_t(dims[0]) * dims[1] * dims[2];
  vtkNew<vtkUnsignedCharArray> voxels;
  unsigned char* data = nullptr;
  try
  {
    voxels->SetNumberOfTuples(static_cast<vtkIdType>(total));
    data = voxels->GetPointer(0);
  }
  catch (const std::bad_alloc&)
  {
    data = nullptr;
  }
  if (!data)
  {
    std::cout << "SKIPPED: cannot allocate " << total << " voxels\n";
    return 77;
  }
  std::memset(data, 0, static_cast<std::size_t>(total));
  // A 20³ cube of 255 ending 2 voxels before the far corner: every linear index of it lies
  // above 2³¹ (from 2.162e9).
  const int lo[3] = { dims[0] - 22, dims[1] - 22, dims[2] - 22 };
  for (int k = lo[2]; k < lo[2] + 20; ++k)
  {
    for (int j = lo[1]; j < lo[1] + 20; ++j)
    {
      const std::int64_t row = (std::int64_t(k) * dims[1] + j) * dims[0];
      std::memset(data + row + lo[0], 255, 20);
    }
  }
  const std::int64_t firstIndex = (std::int64_t(lo[2]) * dims[1] + lo[1]) * dims[0] + lo[0];
  std::cout << "volume " << total << " voxels; the cube starts at linear index " << firstIndex
            << " (2^31 = " << (std::int64_t(1) << 31) << ")\n";
  if (firstIndex <= (std::int64_t(1) << 31))
  {
    std::cout << "FAILED: the cube does not lie beyond 2^31\n";
    return 1;
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims);
  image->GetPointData()->SetScalars(voxels);

  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 1, 1, 1);
  color->AddRGBPoint(255, 1, 1, 1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0);
  opacity->AddPoint(100, 0);
  opacity->AddPoint(255, 1);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkVGRayCastMapper> mapper;
  mapper->SetInputData(image);
  auto volume = vgtest::MakeVolume(mapper, property);

  // Orthographic view down -z over the cube's corner of the volume: 64 x 64 pixels cover
  // x, y in [dims - 65, dims - 1] (one world unit per pixel), the cube at pixels [43, 63).
  vtkNew<vtkRenderer> ren;
  vtkCamera* camera = ren->GetActiveCamera();
  const double cx = dims[0] - 33.0, cy = dims[1] - 33.0; // the cube spans [dims - 22, dims - 2)
  camera->SetFocalPoint(cx, cy, dims[2] / 2.0);
  camera->SetPosition(cx, cy, dims[2] + 100.0);
  camera->SetViewUp(0, 1, 0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(32);
  camera->SetClippingRange(50, dims[2] + 200.0);
  int failures = 0;
  for (int mode : { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, vtkVolumeMapper::COMPOSITE_BLEND })
  {
    mapper->SetBlendMode(mode);
    mapper->SetSampleDistance(1.0);
    vtkNew<vtkImageData> out;
    mapper->RenderToImage(ren, volume, 64, 64, out);
    auto* rgba = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
    int inside = 0, insideLit = 0, outsideLit = 0;
    for (int j = 0; j < 64; ++j)
    {
      for (int i = 0; i < 64; ++i)
      {
        // Pixel centre (i + 0.5) maps to x = cx - 32 + i + 0.5; the cube spans [lo, lo + 19].
        const double x = cx - 32 + i + 0.5, y = cy - 32 + j + 0.5;
        const bool inCube =
          x > lo[0] + 0.5 && x < lo[0] + 18.5 && y > lo[1] + 0.5 && y < lo[1] + 18.5;
        const bool outCube =
          x < lo[0] - 1.5 || x > lo[0] + 20.5 || y < lo[1] - 1.5 || y > lo[1] + 20.5;
        const float a = rgba->GetTypedComponent(j * 64 + i, 3);
        inside += inCube ? 1 : 0;
        insideLit += inCube && a > 0.9f ? 1 : 0;
        outsideLit += outCube && a > 0.0f ? 1 : 0;
      }
    }
    const bool ok = inside > 0 && insideLit == inside && outsideLit == 0;
    std::cout << (ok ? "ok: " : "FAILED: ")
              << (mode == vtkVolumeMapper::COMPOSITE_BLEND ? "composite" : "MIP") << ": "
              << insideLit << "/" << inside << " pixels over the cube opaque, " << outsideLit
              << " pixels away from it lit (" << mapper->GetLastRenderTimeInSeconds() << " s)\n";
    failures += ok ? 0 : 1;
  }
  std::cout << (failures ? "FAILED" : "PASSED") << "\n";
  return failures ? 1 : 0;
}
