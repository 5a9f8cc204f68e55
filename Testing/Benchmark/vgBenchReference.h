/**
 * @file vgBenchReference.h
 * @brief The converged images every configuration of a scene is measured against: rendered
 * once per reconstruction (trilinear or nearest) by vtkVGReferenceMapper, kept as floats and
 * rounded to 8 bits, optionally cached on disk between runs (--reference-cache).
 */
#ifndef vgBenchReference_h
#define vgBenchReference_h

#include "vgBenchScenes.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkVGReferenceMapper.h"

#include <map>
#include <string>

class vtkRenderer;
class vtkVolume;
class vtkVolumeProperty;

namespace vgbench
{
class ReferenceImages
{
public:
  /// The references of `scene` seen by `renderer`'s camera through `volume`, whose property is
  /// `property` between renders. An empty `cacheDir` caches nothing.
  ReferenceImages(const Scene& scene, const std::string& projection, int size,
    vtkRenderer* renderer, vtkVolume* volume, vtkVolumeProperty* property,
    const std::string& cacheDir);

  /// The float reference with trilinear (`linear`) or nearest reconstruction: read from the
  /// cache, or rendered (and then cached) on first use.
  vtkImageData* Float(bool linear);
  /// The same rounded to 8-bit RGB, as a window capture is.
  vtkImageData* Bytes(bool linear);

  /// Puts the reference mapper on the volume (so that the camera can be placed on its bounds).
  void Mount();

private:
  vtkSmartPointer<vtkImageData> Read(const std::string& path, bool linear) const;
  void Render(vtkImageData* image, bool linear);

  const Scene& TheScene;
  std::string Projection;
  int Size;
  vtkRenderer* Renderer;
  vtkVolume* Volume;
  vtkVolumeProperty* Property;
  std::string CacheDir;
  vtkNew<vtkVGReferenceMapper> Mapper;
  std::map<bool, vtkSmartPointer<vtkImageData>> Floats, Rounded;
};
} // namespace vgbench

#endif
