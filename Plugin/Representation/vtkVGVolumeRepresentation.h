/**
 * @class   vtkVGVolumeRepresentation
 * @brief   ParaView's image volume representation rendered by the VolumeGraphics mappers
 *          ("VG Volume" in the representation menu).
 *
 * Everything ParaView does for a volume (data delivery, outline on ranks without data, the
 * colour map and opacity function from the representation's LookupTable and
 * ScalarOpacityFunction, i.e. ParaView's own transfer-function editors, scalar opacity unit
 * distance, shading, interpolation, isosurface values, cropping) is vtkImageVolumeRepresentation's;
 * this class only changes which mapper renders and how it is configured.
 *
 * The mapper is chosen in one place, ActiveMapper(), from Technique: RAY_CAST
 * (vtkVGRayCastMapper) or SPLAT (vtkVGSplatMapper). The settings below are kept
 * here, not in a mapper, and given to the active mapper before every render, so switching the
 * technique loses none of them.
 *
 * VGBlendMode is VTK's vtkVolumeMapper::BlendModes (composite, maximum / minimum / average
 * intensity, additive, isosurface). It replaces the inherited SetBlendMode(), whose ParaView
 * property only offers composite, isosurface and slice and writes straight into the mapper of
 * the moment.
 *
 * Limits: image data only (no vtkPartitionedDataSet, no vtkRectilinearGrid: the mappers refuse
 * them with an error); the mappers' own limits apply (one-component scalars, or 4-component
 * dependent RGBA with MapScalars off).
 */
#ifndef vtkVGVolumeRepresentation_h
#define vtkVGVolumeRepresentation_h

#include "VolumeGraphicsRepresentationModule.h" // For export macro
#include "vtkImageVolumeRepresentation.h"
#include "vtkNew.h"             // For vtkNew
#include "vtkVGRayCastMapper.h" // For vtkNew
#include "vtkVGSplatMapper.h"   // For vtkNew

class vtkVolumeMapper;

class VOLUMEGRAPHICSREPRESENTATION_EXPORT vtkVGVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkVGVolumeRepresentation* New();
  vtkTypeMacro(vtkVGVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum TechniqueType
  {
    RAY_CAST = 0,
    SPLAT = 1
  };
  ///@{
  /** Which of the VolumeGraphics mappers renders (default RAY_CAST). */
  vtkSetClampMacro(Technique, int, RAY_CAST, SPLAT);
  vtkGetMacro(Technique, int);
  ///@}

  ///@{
  /** vtkVolumeMapper::BlendModes value for the active mapper (default COMPOSITE_BLEND). */
  vtkSetClampMacro(VGBlendMode, int, 0, 5);
  vtkGetMacro(VGBlendMode, int);
  ///@}

  ///@{
  /** Ray caster: sample distance in world units; 0 (default) is half the smallest spacing. */
  vtkSetClampMacro(SampleDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SampleDistance, double);
  ///@}

  ///@{
  /** Ray caster: front-to-back early termination threshold (default 0.999; 1 disables). */
  vtkSetClampMacro(EarlyRayTerminationOpacity, double, 0.0, 1.0);
  vtkGetMacro(EarlyRayTerminationOpacity, double);
  ///@}

  ///@{
  /** Ray caster: 0 exact (1 - exp(-mu ds), default), 1 Taylor (mu ds). */
  vtkSetClampMacro(OpacityModel, int, 0, 1);
  vtkGetMacro(OpacityModel, int);
  ///@}

  ///@{
  /** Ray caster: 0 front to back (default), 1 back to front. */
  vtkSetClampMacro(CompositeOrder, int, 0, 1);
  vtkGetMacro(CompositeOrder, int);
  ///@}

  ///@{
  /** Ray caster, maximum / minimum intensity: the exact extreme of the reconstruction along
   * each ray instead of the extreme of samples (vtkVGRayCastMapper::SetExactExtremum; on by
   * default, as in the mapper). */
  vtkSetMacro(ExactExtremum, bool);
  vtkGetMacro(ExactExtremum, bool);
  ///@}

  ///@{
  /** Ray caster, sampled maximum / minimum intensity: halvings of the step about each ray's
   * extreme sample (vtkVGRayCastMapper::SetExtremumRefinement; 0, off, by default). */
  vtkSetClampMacro(ExtremumRefinement, int, 0, 16);
  vtkGetMacro(ExtremumRefinement, int);
  ///@}

  ///@{
  /** Splatter: 0 axis-aligned sheets, 1 image-aligned sheets, 2 EWA (default). */
  vtkSetClampMacro(SplatMode, int, 0, 2);
  vtkGetMacro(SplatMode, int);
  ///@}

  ///@{
  /** Splatter: reconstruction kernel radius in voxels (default 3). */
  vtkSetClampMacro(KernelRadius, double, 0.5, 16.0);
  vtkGetMacro(KernelRadius, double);
  ///@}

  /** The mapper the next render uses (the one place where Technique picks it). */
  vtkVolumeMapper* ActiveMapper();

protected:
  vtkVGVolumeRepresentation();
  ~vtkVGVolumeRepresentation() override;

  /** Swaps in the active mapper, then lets the superclass set array, scalar mode and property,
   * then applies this class's settings. */
  void UpdateMapperParameters() override;

  int Technique = RAY_CAST;
  int VGBlendMode = 0;
  double SampleDistance = 0.0;
  double EarlyRayTerminationOpacity = 0.999;
  int OpacityModel = 0;
  int CompositeOrder = 0;
  bool ExactExtremum = true;
  int ExtremumRefinement = 0;
  int SplatMode = 2;         // EWA, the splatter's default
  double KernelRadius = 3.0; // the splatter's default (ripple < 0.1 %)

private:
  vtkVGVolumeRepresentation(const vtkVGVolumeRepresentation&) = delete;
  void operator=(const vtkVGVolumeRepresentation&) = delete;

  vtkNew<vtkVGRayCastMapper> RayCaster;
  vtkNew<vtkVGSplatMapper> Splatter;
};

#endif
