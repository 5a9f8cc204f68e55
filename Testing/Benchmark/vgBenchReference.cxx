#include "vgBenchReference.h"

#include "vgBenchMeasure.h"  // FileKey
#include "vgTestUtilities.h" // ToRGB8

#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"

#include <cstdio>
#include <sys/stat.h>

namespace vgbench
{
ReferenceImages::ReferenceImages(const Scene& scene, const std::string& projection, int size,
  vtkRenderer* renderer, vtkVolume* volume, vtkVolumeProperty* property,
  const std::string& cacheDir)
  : TheScene(scene)
  , Projection(projection)
  , Size(size)
  , Renderer(renderer)
  , Volume(volume)
  , Property(property)
  , CacheDir(cacheDir)
{
  this->Mapper->SetInputData(scene.Data);
  this->Mapper->SetBlendMode(scene.Blend);
}

void ReferenceImages::Mount()
{
  this->Volume->SetMapper(this->Mapper);
}

vtkSmartPointer<vtkImageData> ReferenceImages::Read(const std::string& path, bool linear) const
{
  struct stat info;
  if (stat(path.c_str(), &info) != 0)
  {
    return nullptr;
  }
  vtkNew<vtkXMLImageDataReader> in;
  in->SetFileName(path.c_str());
  in->Update();
  if (!in->GetOutput()->GetPointData()->GetScalars() ||
    in->GetOutput()->GetDimensions()[0] != this->Size)
  {
    return nullptr;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(in->GetOutput());
  std::printf("reference (%s): read from %s\n", linear ? "trilinear" : "nearest", path.c_str());
  return image;
}

void ReferenceImages::Render(vtkImageData* image, bool linear)
{
  this->Volume->SetProperty(MakeProperty(this->TheScene, linear));
  this->Volume->SetMapper(this->Mapper);
  this->Mapper->RenderToImage(this->Renderer, this->Volume, this->Size, this->Size, image);
  std::printf("reference (%s): %.1f s, %lld samples, %lld unconverged pixels, up to %d "
              "halvings\n",
    linear ? "trilinear" : "nearest", this->Mapper->GetLastRenderTimeInSeconds(),
    static_cast<long long>(this->Mapper->GetLastSampleCount()),
    static_cast<long long>(this->Mapper->GetLastUnconvergedPixelCount()),
    this->Mapper->GetLastMaxRefinementsUsed());
  this->Volume->SetProperty(this->Property);
}

vtkImageData* ReferenceImages::Float(bool linear)
{
  auto& image = this->Floats[linear];
  if (image)
  {
    return image;
  }
  std::string cached;
  if (!this->CacheDir.empty())
  {
    cached = this->CacheDir + "/" +
      FileKey(this->TheScene.Name + "_" + this->Projection +
        (linear ? "_trilinear_" : "_nearest_") + std::to_string(this->Size)) +
      ".vti";
    image = this->Read(cached, linear);
  }
  if (!image)
  {
    image = vtkSmartPointer<vtkImageData>::New();
    this->Render(image, linear);
    if (!cached.empty())
    {
      vtkNew<vtkXMLImageDataWriter> out;
      out->SetFileName(cached.c_str());
      out->SetInputData(image);
      // Inline binary: Debian 12's expat cannot parse VTK's appended raw section.
      out->SetDataModeToBinary();
      out->Write();
    }
  }
  return image;
}

vtkImageData* ReferenceImages::Bytes(bool linear)
{
  auto& image = this->Rounded[linear];
  if (!image)
  {
    image = vgtest::ToRGB8(this->Float(linear));
  }
  return image;
}
} // namespace vgbench
