#include "vtkVGImageMetrics.h"
#include "vgSetters.h"
#include "vgMapperSupport.h"

#include "vgImageMetrics.h"
#include "vgRayGeneration.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"

#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkVGImageMetrics);

// Non-finite values are refused, finite ones clamped (docs/input-policy.md).
vgSetFiniteClampMacro(vtkVGImageMetrics, VoxelSize, 1e-300, VTK_DOUBLE_MAX);

namespace
{
/// The first `channels` components of every point scalar as floats in [0, 1] (unsigned char
/// divided by 255), 4 per pixel; false if the scalars are missing or too narrow.
bool Channels(vtkImageData* image, int channels, std::vector<float>& out)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfComponents() < channels)
  {
    return false;
  }
  const double scale = scalars->GetDataType() == VTK_UNSIGNED_CHAR ? 1.0 / 255.0 : 1.0;
  const vtkIdType n = scalars->GetNumberOfTuples();
  out.assign(4 * static_cast<std::size_t>(n), 0.0f);
  for (vtkIdType p = 0; p < n; ++p)
  {
    for (int c = 0; c < channels; ++c)
    {
      out[4 * p + c] = static_cast<float>(scalars->GetComponent(p, c) * scale);
    }
  }
  return true;
}

bool SameSize(vtkImageData* a, vtkImageData* b)
{
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  return da[0] == db[0] && da[1] == db[1] && da[2] == db[2];
}
} // namespace

//------------------------------------------------------------------------------
bool vtkVGImageMetrics::Compare(vtkImageData* a, vtkImageData* b)
{
  if (!a || !b || !SameSize(a, b))
  {
    vtkErrorMacro("Compare needs two images of the same dimensions.");
    return false;
  }
  std::vector<float> pa, pb;
  if (!Channels(a, this->NumberOfChannels, pa) || !Channels(b, this->NumberOfChannels, pb))
  {
    vtkErrorMacro("Both images need point scalars with at least " << this->NumberOfChannels
                                                                  << " components.");
    return false;
  }
  int dims[3];
  a->GetDimensions(dims);
  const vg::ImageErrorMetrics m = vg::CompareImages(
    pa.data(), pb.data(), dims[0], dims[1] * dims[2], 4, this->NumberOfChannels);
  this->RMSE = m.RMSE;
  this->PSNR = m.PSNR;
  this->MaxAbsError = m.MaxAbs;
  this->FractionOver1 = m.FractionOver1;
  this->FractionOver4 = m.FractionOver4;
  this->SSIM = m.SSIM;
  this->NumberOfNonFinitePixels = static_cast<vtkIdType>(m.NonFinite);
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkVGImageMetrics::CompareHits(vtkImageData* a, vtkImageData* b, vtkRenderer* ren)
{
  vtkDataArray* da = a ? a->GetPointData()->GetArray("Depth") : nullptr;
  vtkDataArray* db = b ? b->GetPointData()->GetArray("Depth") : nullptr;
  if (!da || !db || !SameSize(a, b) || !ren || !ren->GetActiveCamera())
  {
    vtkErrorMacro("CompareHits needs two images of the same size with \"Depth\" arrays and a "
                  "renderer with a camera.");
    return false;
  }
  int dims[3];
  a->GetDimensions(dims);
  const int width = dims[0], height = dims[1];
  vtkMatrix4x4* viewProjection = ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    static_cast<double>(width) / static_cast<double>(height), -1, 1);
  const vg::RayGenerator rays = vg::RayGenerator::FromInverseViewProjection(
    glm::inverse(vgmapper::ToGlm(viewProjection)), width, height);
  const std::size_t n = static_cast<std::size_t>(width) * height;
  std::vector<double> ta(n), tb(n);
  const double none = std::numeric_limits<double>::quiet_NaN();
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const std::size_t p = static_cast<std::size_t>(j) * width + i;
      const double za = da->GetComponent(static_cast<vtkIdType>(p), 0);
      const double zb = db->GetComponent(static_cast<vtkIdType>(p), 0);
      ta[p] = za < 1.0 ? rays.DistanceAtDepth(i, j, za) / this->VoxelSize : none;
      tb[p] = zb < 1.0 ? rays.DistanceAtDepth(i, j, zb) / this->VoxelSize : none;
    }
  }
  const vg::HitMapMetrics m = vg::CompareHitMaps(ta.data(), tb.data(), n);
  this->HitMaskMismatch = m.MaskMismatch;
  this->DepthRMS = m.DepthRMS;
  this->DepthMax = m.DepthMax;
  this->FractionOtherSurface = m.FractionOtherSurface;
  this->SameSurfaceDepthRMS = m.SameSurfaceDepthRMS;
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
void vtkVGImageMetrics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfChannels: " << this->NumberOfChannels << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "RMSE: " << this->RMSE << "\n";
  os << indent << "PSNR: " << this->PSNR << "\n";
  os << indent << "MaxAbsError: " << this->MaxAbsError << "\n";
  os << indent << "FractionOver1: " << this->FractionOver1 << "\n";
  os << indent << "FractionOver4: " << this->FractionOver4 << "\n";
  os << indent << "SSIM: " << this->SSIM << "\n";
  os << indent << "NumberOfNonFinitePixels: " << this->NumberOfNonFinitePixels << "\n";
  os << indent << "HitMaskMismatch: " << this->HitMaskMismatch << "\n";
  os << indent << "DepthRMS: " << this->DepthRMS << "\n";
  os << indent << "DepthMax: " << this->DepthMax << "\n";
  os << indent << "FractionOtherSurface: " << this->FractionOtherSurface << "\n";
  os << indent << "SameSurfaceDepthRMS: " << this->SameSurfaceDepthRMS << "\n";
}
