// Guards against a wrong formula, an off-by-one grid (points not at -1 + 2i/(n-1)) or a wrong
// axis order in vtkVGMarschnerLobbSource: values at known points are checked exactly, and the
// closed-form values at the centre and the poles against hand-computed constants.
#include "vtkVGMarschnerLobbSource.h"

#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include "vgTestUtilities.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

int main()
{
  int failures = 0;
  auto expect = [&](bool ok, const char* what)
  {
    if (!ok)
    {
      std::cerr << "FAILED: " << what << "\n";
      ++failures;
    }
  };

  // Closed forms: r = 0 makes the ripple cos(2π f) = 1 for integer f.
  const double a = 0.25;
  expect(vtkVGMarschnerLobbSource::Evaluate(0, 0, 0, a, 6) == (1.0 + 2 * a) / (2 * (1 + a)),
    "centre value (1 + 2α) / (2(1 + α)) = 0.6");
  expect(std::abs(vtkVGMarschnerLobbSource::Evaluate(0, 0, 1, a, 6) - 0.2) < 1e-15,
    "top pole value 2α / (2(1 + α)) = 0.2");
  expect(std::abs(vtkVGMarschnerLobbSource::Evaluate(0, 0, -1, a, 6) - 1.0) < 1e-15,
    "bottom pole value (2 + 2α) / (2(1 + α)) = 1");
  // r = 1: cos(π/2) = 0 (to rounding), so the ripple is cos(0) = 1 as at the centre.
  expect(std::abs(vtkVGMarschnerLobbSource::Evaluate(1, 0, 0, a, 6) - 0.6) < 1e-12,
    "value at r = 1, z = 0");

  vtkNew<vtkVGMarschnerLobbSource> source;
  source->SetDimensions(41, 33, 25);
  source->Update();
  vtkImageData* image = source->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  expect(dims[0] == 41 && dims[1] == 33 && dims[2] == 25, "dimensions as set");
  double bounds[6];
  image->GetBounds(bounds);
  expect(bounds[0] == -1 && bounds[1] == 1 && bounds[2] == -1 && bounds[3] == 1 &&
      bounds[4] == -1 && bounds[5] == 1,
    "bounds exactly [-1,1]^3");
  vtkFloatArray* values = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  expect(values != nullptr && values->GetNumberOfComponents() == 1, "float, one component");
  if (values)
  {
    double worst = 0;
    for (int k = 0; k < dims[2]; k += 3)
    {
      for (int j = 0; j < dims[1]; j += 2)
      {
        for (int i = 0; i < dims[0]; ++i)
        {
          const double x = -1.0 + 2.0 * i / (dims[0] - 1);
          const double y = -1.0 + 2.0 * j / (dims[1] - 1);
          const double z = -1.0 + 2.0 * k / (dims[2] - 1);
          const float expected =
            static_cast<float>(vtkVGMarschnerLobbSource::Evaluate(x, y, z, a, 6));
          const float got =
            values->GetValue(i + dims[0] * (j + static_cast<vtkIdType>(dims[1]) * k));
          worst = std::max(worst, std::abs(static_cast<double>(got - expected)));
        }
      }
    }
    expect(worst == 0, "every checked voxel equals the double evaluation rounded to float");
    // The centre voxel of an odd grid sits exactly at the origin.
    const vtkIdType centre = 20 + 41 * (16 + 33 * 12);
    expect(values->GetValue(centre) == 0.6f, "centre voxel is 0.6f");
  }

  // Bad dimensions: an error and no output, never a crash.
  vtkNew<vgtest::MessageObserver> observer;
  vtkNew<vtkVGMarschnerLobbSource> bad;
  vgtest::ObserveErrors(bad, observer);
  bad->SetDimensions(1, 10, 10);
  bad->Update();
  expect(
    observer->Errors > 0 && observer->ErrorContains("at least 2"), "dimension 1 reports an error");

  std::cout << (failures ? "FAILED" : "passed") << "\n";
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
