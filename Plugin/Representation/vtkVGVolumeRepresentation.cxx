#include "vtkVGVolumeRepresentation.h"

#include "vtkAlgorithmOutput.h"
#include "vtkObjectFactory.h"
#include "vtkPVRenderView.h"
#include "vtkVGRayCastMapper.h"
#include "vtkVolumeMapper.h"

#include "vtkVGSplatMapper.h"

vtkStandardNewMacro(vtkVGVolumeRepresentation);

//------------------------------------------------------------------------------
vtkVGVolumeRepresentation::vtkVGVolumeRepresentation()
{
  // The superclass made its own mapper; ours renders from the first frame on.
  this->VolumeMapper = this->RayCaster.Get();
}

//------------------------------------------------------------------------------
vtkVGVolumeRepresentation::~vtkVGVolumeRepresentation() = default;

//------------------------------------------------------------------------------
vtkVolumeMapper* vtkVGVolumeRepresentation::ActiveMapper()
{
  if (this->Technique != SPLAT)
  {
    return this->RayCaster;
  }
  return this->Splatter;
}

//------------------------------------------------------------------------------
void vtkVGVolumeRepresentation::UpdateMapperParameters()
{
  vtkVolumeMapper* mapper = this->ActiveMapper();
  if (mapper != this->VolumeMapper.Get())
  {
    // The view gave its data to the previous mapper just before this call; the cropping flag is
    // the one superclass setting kept in the mapper rather than in the property.
    mapper->SetInputConnection(this->VolumeMapper->GetInputConnection(0, 0));
    mapper->SetCropping(this->VolumeMapper->GetCropping());
    this->VolumeMapper->RemoveAllInputConnections(0);
    this->VolumeMapper = mapper;
  }
  this->Superclass::UpdateMapperParameters();

  mapper->SetBlendMode(this->VGBlendMode);
  if (auto* rayCaster = vtkVGRayCastMapper::SafeDownCast(mapper))
  {
    rayCaster->SetSampleDistance(this->SampleDistance);
    rayCaster->SetEarlyRayTerminationOpacity(this->EarlyRayTerminationOpacity);
    rayCaster->SetOpacityModel(this->OpacityModel);
    rayCaster->SetCompositeOrder(this->CompositeOrder);
    rayCaster->SetExactExtremum(this->ExactExtremum);
    rayCaster->SetExtremumRefinement(this->ExtremumRefinement);
  }
  else if (auto* splatter = vtkVGSplatMapper::SafeDownCast(mapper))
  {
    splatter->SetKernelRadius(this->KernelRadius);
    splatter->SetSplatMode(this->SplatMode);
    // IceT crops each rank's image to the props' bounds before this frame's render: the
    // splatter's bounds need this view's camera from the first frame on.
    if (auto* view = vtkPVRenderView::SafeDownCast(this->GetView()))
    {
      splatter->SetBoundsRenderer(view->GetRenderer());
    }
  }
}

//------------------------------------------------------------------------------
void vtkVGVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Technique: " << (this->Technique == SPLAT ? "Splat" : "Ray Cast") << "\n";
  os << indent << "VGBlendMode: " << this->VGBlendMode << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance
     << (this->SampleDistance == 0.0 ? " (half the smallest spacing)" : "") << "\n";
  os << indent << "EarlyRayTerminationOpacity: " << this->EarlyRayTerminationOpacity << "\n";
  os << indent << "OpacityModel: " << (this->OpacityModel ? "Taylor" : "Exact") << "\n";
  os << indent << "CompositeOrder: " << (this->CompositeOrder ? "BackToFront" : "FrontToBack")
     << "\n";
  os << indent << "ExactExtremum: " << (this->ExactExtremum ? "On" : "Off") << "\n";
  os << indent << "ExtremumRefinement: " << this->ExtremumRefinement << "\n";
  os << indent << "SplatMode: " << this->SplatMode << "\n";
  os << indent << "KernelRadius: " << this->KernelRadius << "\n";
}
