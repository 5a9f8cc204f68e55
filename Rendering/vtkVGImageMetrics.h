/**
 * @class   vtkVGImageMetrics
 * @brief   Error metrics between two rendered images, for tests and benchmarks in C++ and
 *          Python: RMSE, PSNR, maximum error, fractions of pixels off by more than 1/255 and
 *          4/255, SSIM, and for iso-surfaces the hit-mask mismatch and depth error in voxels.
 *
 * Speed is only meaningful next to error, so every technique is compared with a reference
 * (vtkVGReferenceMapper) through the same numbers. Images are vtkImageData with point scalars
 * of 3 or 4 components: float in [0, 1] (the mappers' RenderToImage output) or unsigned char
 * (divided by 255, e.g. a captured window). Metrics run over the first NumberOfChannels
 * channels (3 by default: premultiplied RGB, the colour shown over black). The definitions are
 * those of vg::CompareImages (Module/vgImageMetrics.h).
 *
 * CompareHits() reads the "Depth" arrays the mappers write (window depth of each ray's first
 * hit, 1 for none) and turns them into distances along the rays of the renderer's active
 * camera, in units of VoxelSize.
 */
#ifndef vtkVGImageMetrics_h
#define vtkVGImageMetrics_h

#include "VolumeGraphicsModule.h" // For export macro
#include "vtkObject.h"

class vtkImageData;
class vtkRenderer;

class VOLUMEGRAPHICS_EXPORT vtkVGImageMetrics : public vtkObject
{
public:
  static vtkVGImageMetrics* New();
  vtkTypeMacro(vtkVGImageMetrics, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Channels compared per pixel: 3 (RGB, default) or 4 (RGBA). */
  vtkSetClampMacro(NumberOfChannels, int, 1, 4);
  vtkGetMacro(NumberOfChannels, int);
  ///@}

  /**
   * Compares the point scalars of two images of equal dimensions. Returns false (with an error)
   * when they are missing, differ in size, or have too few components.
   */
  bool Compare(vtkImageData* a, vtkImageData* b);

  ///@{
  /** Results of the last Compare() (full scale = 1). */
  vtkGetMacro(RMSE, double);
  vtkGetMacro(PSNR, double);
  vtkGetMacro(MaxAbsError, double);
  vtkGetMacro(FractionOver1, double);
  vtkGetMacro(FractionOver4, double);
  vtkGetMacro(SSIM, double);
  vtkGetMacro(NumberOfNonFinitePixels, vtkIdType);
  ///@}

  ///@{
  /** Length unit of the depth errors (world units per voxel; default 1). */
  virtual void SetVoxelSize(double value);
  vtkGetMacro(VoxelSize, double);
  ///@}

  /**
   * Compares the "Depth" arrays of two renders made with ren's active camera at the images'
   * size. Returns false (with an error) when an array is missing or sizes differ.
   */
  bool CompareHits(vtkImageData* a, vtkImageData* b, vtkRenderer* ren);

  ///@{
  /** Results of the last CompareHits(): fraction of pixels hit in one image only, and the RMS
   * and largest distance difference (in voxels) where both hit. */
  vtkGetMacro(HitMaskMismatch, double);
  vtkGetMacro(DepthRMS, double);
  vtkGetMacro(DepthMax, double);
  /** Of the pixels where both hit: the fraction more than 0.1 voxel apart (another surface was
   * hit first), and the RMS difference over the others (the hit positions' accuracy). */
  vtkGetMacro(FractionOtherSurface, double);
  vtkGetMacro(SameSurfaceDepthRMS, double);
  ///@}

protected:
  vtkVGImageMetrics() = default;
  ~vtkVGImageMetrics() override = default;

  int NumberOfChannels = 3;
  double VoxelSize = 1;
  double RMSE = 0, PSNR = 0, MaxAbsError = 0, FractionOver1 = 0, FractionOver4 = 0, SSIM = 1;
  vtkIdType NumberOfNonFinitePixels = 0;
  double HitMaskMismatch = 0, DepthRMS = 0, DepthMax = 0, FractionOtherSurface = 0,
         SameSurfaceDepthRMS = 0;

private:
  vtkVGImageMetrics(const vtkVGImageMetrics&) = delete;
  void operator=(const vtkVGImageMetrics&) = delete;
};

#endif
