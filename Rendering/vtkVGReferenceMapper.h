/**
 * @class   vtkVGReferenceMapper
 * @brief   A converged reference image of any scene: the volume-rendering integral of the
 *          reconstructed field, against which the fast techniques' errors are measured.
 *
 * Speed-against-error figures need a ground truth that does not share the shortcuts of the
 * techniques it judges. This mapper is a deliberately simple, separate code path
 * (vgReferenceIntegrator.h): double precision throughout, the exact exponential, no early ray
 * termination, no space leaping, no classification tables, and a step of at most
 * InitialStepVoxels (1/16 voxel) halved per ray until halving again changes no channel of the
 * pixel by more than Tolerance (1e-6), or MaxRefinements halvings were made (those pixels are
 * counted in GetLastUnconvergedPixelCount()). Maximum/minimum intensity and iso-surfaces are
 * solved exactly per trilinear cell and need no refinement.
 *
 * What it shares with the technique under test is the model: the same vtkVolume,
 * vtkVolumeProperty and camera, the same reconstruction (the property's nearest or trilinear
 * interpolation), post-classification, VTK's per-unit-distance opacity (extinction
 * μ = -ln(1 - a) / u), the same blend-mode definitions as vtkVGRayCastMapper, its shading model
 * (two-sided Blinn–Phong, white ambient, the renderer's lights as directional lights, central-
 * difference gradients) and gradient opacity, and clipping planes. Cropping, RGBA input and
 * pre-classification are not modelled (refused with an error, or ignored for
 * ClassifyBeforeInterpolation-style technique knobs it does not have). A flat volume (one point
 * along an axis) is refused, as by the ray caster.
 *
 * RenderToImage() writes the same outputs as vtkVGRayCastMapper: 4-component float
 * premultiplied RGBA and a "Depth" array (window depth of the first contribution, 1 for none).
 * Render() computes the same image at the renderer's size and shows it pixel for pixel, as the
 * other mappers do (so a window capture can be compared like theirs); it does not intermix
 * with opaque geometry. It is as slow as RenderToImage: it is meant for comparisons.
 *
 * @sa vtkVGRayCastMapper vtkVGImageMetrics
 */
#ifndef vtkVGReferenceMapper_h
#define vtkVGReferenceMapper_h

#include "VolumeGraphicsModule.h" // For export macro
#include "vtkVolumeMapper.h"

#include <vector> // For the window path's images

class vtkImageData;
class vtkRenderer;
class vtkVGImageDisplay;
class vtkVolume;
class vtkWindow;

class VOLUMEGRAPHICS_EXPORT vtkVGReferenceMapper : public vtkVolumeMapper
{
public:
  static vtkVGReferenceMapper* New();
  vtkTypeMacro(vtkVGReferenceMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The first step along every ray, in voxels of the smallest spacing (default 1/16). No pass
   * of a ray takes more than 2^20 samples along the volume's longest chord: a first step below
   * that is raised (with a warning), and a halving below it is not made (the pixel counts as
   * unconverged). Non-finite values of this and Tolerance are refused (docs/input-policy.md). */
  virtual void SetInitialStepVoxels(double value);
  vtkGetMacro(InitialStepVoxels, double);
  ///@}

  ///@{
  /** A pixel has converged when halving the step changes no channel by more than this. */
  virtual void SetTolerance(double value);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /** Most halvings of the step per ray (default 6: down to 1/1024 voxel). */
  vtkSetClampMacro(MaxRefinements, int, 0, 20);
  vtkGetMacro(MaxRefinements, int);
  ///@}

  ///@{
  /** Worker threads (vtkSMPTools, STDThread backend); 0 (default) means all cores. */
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /**
   * Renders what the renderer's active camera sees into `out` (see the class description).
   * Returns 1 on success; on bad input reports a vtkErrorMacro, leaves a transparent image of
   * the requested size and returns 0.
   */
  int RenderToImage(vtkRenderer* ren, vtkVolume* vol, int width, int height, vtkImageData* out);

  /** Renders at the renderer's size and shows the image in its viewport, pixel for pixel. */
  void Render(vtkRenderer* ren, vtkVolume* vol) override;

  /** Frees the display's texture and shader. */
  void ReleaseGraphicsResources(vtkWindow* window) override;

  ///@{
  /** Statistics of the last RenderToImage or Render. */
  vtkGetMacro(LastRenderTimeInSeconds, double);
  vtkGetMacro(LastSampleCount, vtkIdType);
  /** Pixels that had not converged after MaxRefinements halvings. */
  vtkGetMacro(LastUnconvergedPixelCount, vtkIdType);
  /** The most halvings any pixel needed. */
  vtkGetMacro(LastMaxRefinementsUsed, int);
  ///@}

protected:
  vtkVGReferenceMapper();
  ~vtkVGReferenceMapper() override;

  double InitialStepVoxels = 1.0 / 16.0;
  double Tolerance = 1e-6;
  int MaxRefinements = 6;
  int NumberOfThreads = 0;
  double LastRenderTimeInSeconds = 0;
  vtkIdType LastSampleCount = 0;
  vtkIdType LastUnconvergedPixelCount = 0;
  int LastMaxRefinementsUsed = 0;

  vtkVGImageDisplay* DisplayPass = nullptr; // draws the window image pixel for pixel
  std::vector<float> Image;                 // the window path's float image
  std::vector<unsigned char> Display;       // ... and its 8-bit display bytes

private:
  vtkVGReferenceMapper(const vtkVGReferenceMapper&) = delete;
  void operator=(const vtkVGReferenceMapper&) = delete;

  bool Cast(vtkRenderer* ren, vtkVolume* vol, int width, int height, float* rgba, float* depth);

  // Cast's steps, in the order it runs them; those returning bool report an error and return
  // false when the frame cannot be cast.
  struct Frame;
  bool CheckInput(vtkRenderer* ren, vtkVolume* vol, Frame& f); // vgmapper::OpenFrame, own rules
  void Tabulate(Frame& f);                                     // box, value range, transfer tables
  void ChooseSteps(Frame& f);                                  // settings, first step (bounded)
  bool SetUpShading(vtkRenderer* ren, Frame& f);               // shading, gradient opacity
  bool Integrate(vtkRenderer* ren, int width, int height, float* rgba, float* depth,
    Frame& f); // rays, the rows
};

#endif
