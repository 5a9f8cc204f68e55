#include "vgMapperSupport.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkVolumeMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vgSupport
{
std::string CheckInput(vtkVolumeMapper* mapper, vtkRenderer* ren, vtkVolume* vol,
  vtkImageData*& image, vtkDataArray*& scalars)
{
  image = nullptr;
  scalars = nullptr;
  std::ostringstream error;
  if (!ren || !vol)
  {
    return "RenderToImage/Render needs a renderer and a volume.";
  }
  vtkDataSet* inputData = mapper->GetInput();
  if (!inputData)
  {
    return "No input: connect a vtkImageData with SetInputConnection/SetInputData.";
  }
  vtkImageData* input = vtkImageData::SafeDownCast(inputData);
  if (!input)
  {
    error << "The input is a " << inputData->GetClassName()
          << "; only vtkImageData is supported.";
    return error.str();
  }
  int dims[3];
  input->GetDimensions(dims);
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1 || input->GetNumberOfPoints() < 1)
  {
    error << "The input image is empty (dimensions " << dims[0] << " x " << dims[1] << " x "
          << dims[2] << ").";
    return error.str();
  }
  int cellFlag = 0;
  vtkDataArray* array = vtkAbstractMapper::GetScalars(input, mapper->GetScalarMode(),
    mapper->GetArrayAccessMode(), mapper->GetArrayId(), mapper->GetArrayName(), cellFlag);
  if (!array)
  {
    return "The input has no scalars to render.";
  }
  if (cellFlag)
  {
    return "Cell scalars are not supported; use point scalars.";
  }
  if (array->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    error << "The scalars have " << array->GetNumberOfTuples() << " tuples for "
          << input->GetNumberOfPoints() << " points.";
    return error.str();
  }
  image = input;
  scalars = array;
  return std::string();
}

glm::dmat4 ToGlm(const vtkMatrix4x4* m)
{
  glm::dmat4 g;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      g[c][r] = m->GetElement(r, c); // glm is column-major: g[column][row]
    }
  }
  return g;
}

std::vector<vg::ShadingLight> CollectLights(vtkRenderer* ren, vtkCamera* camera)
{
  std::vector<vg::ShadingLight> lights;
  const glm::dvec3 cameraPosition(
    camera->GetPosition()[0], camera->GetPosition()[1], camera->GetPosition()[2]);
  const glm::dvec3 cameraFocal(
    camera->GetFocalPoint()[0], camera->GetFocalPoint()[1], camera->GetFocalPoint()[2]);
  auto add = [&](const glm::dvec3& toLight, vtkLight* light)
  {
    const double length = glm::length(toLight);
    if (!(length > 0))
    {
      return;
    }
    vg::ShadingLight l;
    l.ToLight = toLight / length;
    // Diffuse and specular colours times intensity; the ambient light is the property's white
    // ka (see vg::ShadingSettings), so the light's ambient colour is not used.
    const double intensity = light ? light->GetIntensity() : 1.0;
    double diffuse[3] = { 1, 1, 1 }, specular[3] = { 1, 1, 1 };
    if (light)
    {
      light->GetDiffuseColor(diffuse);
      light->GetSpecularColor(specular);
    }
    l.Diffuse = intensity * glm::dvec3(diffuse[0], diffuse[1], diffuse[2]);
    l.Specular = intensity * glm::dvec3(specular[0], specular[1], specular[2]);
    lights.push_back(l);
  };
  vtkLightCollection* collection = ren->GetLights();
  vtkCollectionSimpleIterator it;
  collection->InitTraversal(it);
  while (vtkLight* light = collection->GetNextLight(it))
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    const double* p = light->GetPosition();
    const double* f = light->GetFocalPoint();
    glm::dvec3 position(p[0], p[1], p[2]), focal(f[0], f[1], f[2]);
    if (light->LightTypeIsHeadlight())
    {
      position = cameraPosition;
      focal = cameraFocal;
    }
    else if (light->LightTypeIsCameraLight())
    {
      const glm::dmat4 m = ToGlm(camera->GetCameraLightTransformMatrix());
      position = glm::dvec3(m * glm::dvec4(position, 1.0));
      focal = glm::dvec3(m * glm::dvec4(focal, 1.0));
    }
    add(position - focal, light);
  }
  if (lights.empty())
  {
    add(cameraPosition - cameraFocal, nullptr);
  }
  return lights;
}

vg::BlendMode ToBlendMode(int vtkBlendMode)
{
  switch (vtkBlendMode)
  {
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return vg::BlendMode::MaximumIntensity;
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      return vg::BlendMode::MinimumIntensity;
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return vg::BlendMode::AverageIntensity;
    case vtkVolumeMapper::ADDITIVE_BLEND:
      return vg::BlendMode::Additive;
    case vtkVolumeMapper::ISOSURFACE_BLEND:
      return vg::BlendMode::Isosurface;
    default:
      return vg::BlendMode::Composite;
  }
}

std::vector<double> IsoValues(vtkVolumeProperty* property)
{
  std::vector<double> iso;
  vtkContourValues* values = property->GetIsoSurfaceValues();
  for (int v = 0; v < values->GetNumberOfContours(); ++v)
  {
    if (std::isfinite(values->GetValue(v)))
    {
      iso.push_back(values->GetValue(v));
    }
  }
  std::sort(iso.begin(), iso.end());
  iso.erase(std::unique(iso.begin(), iso.end()), iso.end());
  return iso;
}

void PrepareImage(
  vtkImageData* out, int width, int height, vtkFloatArray*& rgba, vtkFloatArray*& depth)
{
  vtkNew<vtkFloatArray> pixels;
  pixels->SetName("RGBA");
  pixels->SetNumberOfComponents(4);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  pixels->FillValue(0.0f);
  vtkNew<vtkFloatArray> depths;
  depths->SetName("Depth");
  depths->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  depths->FillValue(1.0f);
  out->Initialize();
  out->SetDimensions(width, height, 1);
  out->GetPointData()->SetScalars(pixels);
  out->GetPointData()->AddArray(depths);
  rgba = pixels;
  depth = depths;
}
} // namespace vgSupport
