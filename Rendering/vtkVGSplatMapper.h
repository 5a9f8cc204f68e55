/**
 * @class   vtkVGSplatMapper
 * @brief   Object-order volume rendering on the CPU: every voxel that matters is a Gaussian
 *          splat, composited front to back — a vtkVolumeMapper beside vtkVGRayCastMapper.
 *
 * Same contract as vtkVGRayCastMapper: the same vtkVolume, vtkVolumeProperty (colour and
 * scalar-opacity functions of component 0, ScalarOpacityUnitDistance, through the shared
 * vtkVGTransferTable) and camera (orthographic or perspective, the image's origin, spacing and
 * direction matrix and the vtkVolume's transform); RenderToImage renders float premultiplied
 * RGBA and a "Depth" array without OpenGL, Render() draws the same image in the window.
 *
 * Each voxel is a truncated 3D Gaussian (SetKernelSigma, SetKernelRadius, in voxels; the
 * defaults σ = 0.7, R = 3 keep the reconstruction of a constant field within 5e-4 and lose
 * 3.7e-4 of the mass at the cut, see vgSplatKernel.h) whose line integral, the footprint, is
 * tabulated by squared distance (SetFootprintResolution entries). Voxels are classified once
 * (pre-classification: each voxel's own colour and opacity) into a list of those whose opacity
 * is above SetOpacityThreshold, rebuilt only when the scalars, the transfer functions or the
 * threshold change (GetNumberOfVoxelListBuilds counts the rebuilds). Per frame every listed
 * voxel is projected with the Jacobian of the camera at its centre (per-voxel ellipses under
 * perspective and for anisotropic spacing), sorted, binned into 32-pixel screen tiles and
 * composited tile by tile over the threads; the image does not depend on the number of threads.
 *
 * Splat modes (vgSplatter.h has the model and its approximations):
 * - EWA (default): per-voxel elliptical footprints sorted front to back, with the screen-space
 *   low-pass of Zwicker et al. 2001 (SetLowPassVariance pixels², 1 as in the paper);
 * - AxisAlignedSheets (Westover): sheets are the slices along the index axis nearest the view
 *   direction, front to back; a sheet's splats are summed in optical depth, then composited;
 * - ImageAlignedSheets (Mueller–Crawfis): sheets parallel to the image plane every
 *   SetSheetSpacing voxels; each kernel is cut into the slabs it overlaps, so nothing pops
 *   when the major axis changes.
 * A pixel whose opacity reaches SetEarlySplatTerminationOpacity takes no more footprints;
 * GetLastSkippedSplatCount says how many splats found only such pixels.
 *
 * Blend modes: COMPOSITE, ADDITIVE (X-ray: the line integral of a·ŝ/u of the reconstructed
 * field, as the ray caster's, opaque grey), MAXIMUM_INTENSITY (the largest scalar among the
 * voxels whose footprint reaches the pixel with at least half its peak, with its colour and unit
 * opacity), AVERAGE_INTENSITY (the X-ray integral over the voxels in AverageIPScalarRange
 * divided by the length of the ray inside the volume's box). MINIMUM_INTENSITY, ISOSURFACE and
 * SLICE are refused with an error and a blank image, as are multi-component scalars, cropping
 * and clipping planes. Shading and gradient opacity are not applied (unshaded splats).
 * Render() does not intermix with opaque geometry's depth.
 *
 * @sa vtkVGRayCastMapper vtkFixedPointVolumeRayCastMapper
 */
#ifndef vtkVGSplatMapper_h
#define vtkVGSplatMapper_h

#include "VolumeGraphicsModule.h" // For export macro
#include "vtkVolumeMapper.h"

#include <memory> // For std::unique_ptr

class vtkImageData;
class vtkRenderer;
class vtkVGImageDisplay;
class vtkVolume;

class VOLUMEGRAPHICS_EXPORT vtkVGSplatMapper : public vtkVolumeMapper
{
public:
  static vtkVGSplatMapper* New();
  vtkTypeMacro(vtkVGSplatMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SplatModeType
  {
    AXIS_ALIGNED_SHEETS = 0,
    IMAGE_ALIGNED_SHEETS = 1,
    EWA = 2
  };
  ///@{
  /** Traversal and compositing (see the class description); default EWA. */
  vtkSetClampMacro(SplatMode, int, AXIS_ALIGNED_SHEETS, EWA);
  vtkGetMacro(SplatMode, int);
  void SetSplatModeToAxisAlignedSheets()
  {
    this->SetSplatMode(AXIS_ALIGNED_SHEETS);
  }
  void SetSplatModeToImageAlignedSheets()
  {
    this->SetSplatMode(IMAGE_ALIGNED_SHEETS);
  }
  void SetSplatModeToEWA()
  {
    this->SetSplatMode(EWA);
  }
  ///@}

  ///@{
  /** Gaussian standard deviation σ in voxels (default 0.7; below 0.6 the ripple of a constant
   * field exceeds 0.5 %). */
  virtual void SetKernelSigma(double value);
  vtkGetMacro(KernelSigma, double);
  ///@}

  ///@{
  /** Truncation radius R in voxels (default 3 = 4.3 σ: mass lost at the cut 3.7e-4, put back
   * by renormalisation; ripple 5e-4). Larger costs (R · pixels per voxel)² pixels per splat. */
  virtual void SetKernelRadius(double value);
  vtkGetMacro(KernelRadius, double);
  ///@}

  ///@{
  /** Footprint table entries over r²/R² in [0, 1] (default 1024: error 1.2e-5 of the peak). */
  vtkSetClampMacro(FootprintResolution, int, 2, 1 << 20);
  vtkGetMacro(FootprintResolution, int);
  ///@}

  ///@{
  /** Voxels whose classified opacity (per unit distance) is not above this are not splatted
   * (default 0: exactly the voxels that can contribute). */
  virtual void SetOpacityThreshold(double value);
  vtkGetMacro(OpacityThreshold, double);
  ///@}

  ///@{
  /** A pixel whose accumulated opacity reaches this takes no more splats (default 0.999, as
   * the ray caster's termination: what is left out is weighted by at most 1 - threshold, below
   * half an 8-bit level; 1 disables: then only pixels of opacity exactly 1 skip, which changes
   * nothing). Composite only. */
  virtual void SetEarlySplatTerminationOpacity(double value);
  vtkGetMacro(EarlySplatTerminationOpacity, double);
  ///@}

  ///@{
  /** EWA's screen-space low-pass variance in pixels² per axis (default 1, Zwicker et al.). */
  virtual void SetLowPassVariance(double value);
  vtkGetMacro(LowPassVariance, double);
  ///@}

  ///@{
  /** Image-aligned sheets: distance between sheets in units of the smallest world voxel
   * spacing (default 1), raised where more than 2^16 sheets would cross the volume's longest
   * chord. Like every double setting, a non-finite value is refused with an error and the
   * setting kept (docs/input-policy.md). */
  virtual void SetSheetSpacing(double value);
  vtkGetMacro(SheetSpacing, double);
  ///@}

  ///@{
  /** Worker threads (vtkSMPTools, STDThread backend); 0 (default) means all cores. */
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /**
   * Renders what the renderer's active camera sees into `out`: width x height x 1, 4-component
   * float premultiplied RGBA, pixel (0,0) bottom left, plus a point-data array "Depth": the
   * window depth in [0, 1] of the first splat that contributed to the pixel (maximum intensity:
   * the chosen voxel; axis- and image-aligned sheets: the nearest splat of the first sheet), 1
   * where none did. Returns 1 on success; on bad input it reports a vtkErrorMacro, leaves `out`
   * a transparent image of the requested size and returns 0.
   */
  int RenderToImage(vtkRenderer* ren, vtkVolume* vol, int width, int height, vtkImageData* out);

  /** Renders at the renderer's size and draws the image in its viewport. */
  void Render(vtkRenderer* ren, vtkVolume* vol) override;

  void ReleaseGraphicsResources(vtkWindow*) override;

  ///@{
  /**
   * The box the splats can reach, not only the data's: the data's bounds grown by KernelRadius
   * voxels (the boundary voxels' kernels) and, in EWA mode, by the low-pass's screen-space
   * spread converted to world units with the camera of the last frame or of
   * SetBoundsRenderer() and the vtkVolume of the last frame. Compositors that crop each
   * piece's image to its prop bounds (IceT in ParaView's parallel view) would otherwise cut
   * the footprints' outer pixels. Camera resets frame this box too.
   */
  double* GetBounds() VTK_SIZEHINT(6) override;
  void GetBounds(double bounds[6]) override
  {
    this->Superclass::GetBounds(bounds);
  }
  ///@}

  /**
   * The renderer whose active camera GetBounds() uses for the low-pass spread. Render() and
   * RenderToImage() set it; set it yourself when the bounds are asked for before the first
   * frame (the VG Volume representation does). Held weakly.
   */
  void SetBoundsRenderer(vtkRenderer* ren);

  ///@{
  /**
   * Statistics of the last frame: wall time; splats drawn (composited into at least one pixel:
   * the "sample count"); splats skipped because every pixel they reached was already opaque;
   * splats that survived culling (drawn + skipped); footprint evaluations (splat × pixel).
   */
  vtkGetMacro(LastRenderTimeInSeconds, double);
  vtkGetMacro(LastSampleCount, vtkIdType);
  vtkGetMacro(LastSkippedSplatCount, vtkIdType);
  vtkGetMacro(LastVisibleSplatCount, vtkIdType);
  vtkGetMacro(LastFragmentCount, vtkIdType);
  ///@}

  ///@{
  /** The voxel list: how many voxels it holds and how often it was (re)built. */
  vtkGetMacro(VoxelListSize, vtkIdType);
  vtkGetMacro(NumberOfVoxelListBuilds, vtkIdType);
  ///@}

protected:
  vtkVGSplatMapper();
  ~vtkVGSplatMapper() override;

  int SplatMode = EWA;
  double KernelSigma = 0.7;
  double KernelRadius = 3.0;
  int FootprintResolution = 1024;
  double OpacityThreshold = 0.0;
  double EarlySplatTerminationOpacity = 0.999;
  double LowPassVariance = 1.0;
  double SheetSpacing = 1.0;
  int NumberOfThreads = 0;
  double LastRenderTimeInSeconds = 0.0;
  vtkIdType LastSampleCount = 0;
  vtkIdType LastSkippedSplatCount = 0;
  vtkIdType LastVisibleSplatCount = 0;
  vtkIdType LastFragmentCount = 0;
  vtkIdType VoxelListSize = 0;
  vtkIdType NumberOfVoxelListBuilds = 0;

  vtkVGImageDisplay* DisplayPass = nullptr; // draws the window image pixel for pixel

private:
  vtkVGSplatMapper(const vtkVGSplatMapper&) = delete;
  void operator=(const vtkVGSplatMapper&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;

  // Splats width x height pixels with the given aspect into rgba (4 floats per pixel, zeroed)
  // and depth (optional). Returns false after reporting an error.
  bool SplatImage(vtkRenderer* ren, vtkVolume* vol, int width, int height, double aspect,
    float* rgba, float* depth);

  // SplatImage's steps, in the order it runs them; those returning bool report an error and
  // return false when the frame cannot be drawn.
  struct Frame;
  bool CheckInput(vtkRenderer* ren, vtkVolume* vol, Frame& f); // vgmapper::OpenFrame, own rules
  bool UpdateTables(Frame& f);                                 // value range, transfer table
  bool UpdateVoxels(Frame& f);                                 // kernel table, voxel list
  void Splat(vtkRenderer* ren, int width, int height, double aspect, float* rgba, float* depth,
    Frame& f); // settings, sheet bound, the splatter's phases
};

#endif
