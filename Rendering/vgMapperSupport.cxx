#include "vgMapperSupport.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRayCastImageDisplayHelper.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vgmapper
{

glm::dmat4 ToGlm(const vtkMatrix4x4* m)
{
  glm::dmat4 g;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      g[c][r] = m->GetElement(r, c);
    }
  }
  return g;
}

std::string CheckImageInput(vtkVolumeMapper* mapper, vtkImageData*& image, vtkDataArray*& scalars)
{
  std::ostringstream error;
  vtkDataSet* inputData = mapper->GetInput();
  if (!inputData)
  {
    return "No input: connect a vtkImageData with SetInputConnection/SetInputData.";
  }
  image = vtkImageData::SafeDownCast(inputData);
  if (!image)
  {
    error << "The input is a " << inputData->GetClassName() << "; only vtkImageData is supported.";
    return error.str();
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1 || image->GetNumberOfPoints() < 1)
  {
    error << "The input image is empty (dimensions " << dims[0] << " x " << dims[1] << " x "
          << dims[2] << ").";
    return error.str();
  }
  int cellFlag = 0;
  scalars = vtkAbstractMapper::GetScalars(image, mapper->GetScalarMode(),
    mapper->GetArrayAccessMode(), mapper->GetArrayId(), mapper->GetArrayName(), cellFlag);
  if (!scalars)
  {
    return "The input has no scalars to render.";
  }
  if (cellFlag)
  {
    return "Cell scalars are not supported; use point scalars.";
  }
  if (scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    error << "The scalars have " << scalars->GetNumberOfTuples() << " tuples for "
          << image->GetNumberOfPoints() << " points.";
    return error.str();
  }
  return std::string();
}

std::string IndexToWorld(vtkVolume* volume, vtkImageData* image, glm::dmat4& indexToWorld)
{
  vtkNew<vtkMatrix4x4> m;
  vtkMatrix4x4::Multiply4x4(volume->GetMatrix(), image->GetIndexToPhysicalMatrix(), m);
  indexToWorld = ToGlm(m);
  const double det = glm::determinant(glm::dmat3(indexToWorld));
  if (!(std::abs(det) > 0) || !std::isfinite(det))
  {
    return "The volume's index-to-world transform is singular (zero spacing or a degenerate "
           "direction matrix or volume transform).";
  }
  return std::string();
}

void PrepareOutputImage(
  vtkImageData* out, int width, int height, vtkFloatArray*& pixels, vtkFloatArray*& depth)
{
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  rgba->FillValue(0.0f);
  vtkNew<vtkFloatArray> z;
  z->SetName("Depth");
  z->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  z->FillValue(1.0f);
  out->Initialize();
  out->SetDimensions(width, height, 1);
  out->GetPointData()->SetScalars(rgba);
  out->GetPointData()->AddArray(z);
  pixels = rgba;
  depth = z;
}

void DisplayImage(vtkRayCastImageDisplayHelper* helper, vtkRenderer* ren, vtkVolume* vol,
  const int size[2], const std::vector<float>& image, std::vector<unsigned char>& display)
{
  const std::size_t pixels = static_cast<std::size_t>(size[0]) * size[1];
  display.resize(4 * pixels);
  for (std::size_t p = 0; p < 4 * pixels; ++p)
  {
    // Premultiplied [0,1] → 8 bits, rounded to nearest.
    const float v = std::min(std::max(image[p], 0.0f), 1.0f);
    display[p] = static_cast<unsigned char>(v * 255.0f + 0.5f);
  }
  int inUse[2] = { size[0], size[1] };
  int imageSize[2] = { size[0], size[1] };
  int imageOrigin[2] = { 0, 0 };
  // Draw the image at the depth of the volume's nearest bounding-box corner: the mappers stop
  // at opaque geometry themselves, so the image must pass the depth test wherever that geometry
  // lies inside or behind the volume (the helper's default, the volume's centre, would hide
  // the part in front of geometry that cuts through it).
  double bounds[6];
  vol->GetBounds(bounds);
  vtkMatrix4x4* viewProjection = ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    ren->GetTiledAspectRatio(), -1, 1);
  double nearest = 1.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const double p[4] = { bounds[corner & 1], bounds[2 + ((corner >> 1) & 1)],
      bounds[4 + ((corner >> 2) & 1)], 1.0 };
    double q[4];
    viewProjection->MultiplyPoint(p, q);
    const double depth = q[3] > 0 ? 0.5 * (q[2] / q[3] + 1.0) : 0.0;
    nearest = std::min(nearest, depth);
  }
  const float requestedDepth = static_cast<float>(std::min(std::max(nearest, 1e-6), 1.0));
  helper->RenderTexture(
    vol, ren, imageSize, imageSize, inUse, imageOrigin, requestedDepth, display.data());
}

} // namespace vgmapper
