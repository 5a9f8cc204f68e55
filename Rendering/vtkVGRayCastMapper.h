/**
 * @class   vtkVGRayCastMapper
 * @brief   Image-order volume ray caster on the CPU, a drop-in beside
 *          vtkFixedPointVolumeRayCastMapper.
 *
 * One ray per pixel centre is cast from the renderer's active camera (orthographic or
 * perspective) through vtkImageData scalars; the same vtkVolume, vtkVolumeProperty and camera
 * that drive VTK's own mappers drive this one. Rays are set up in double precision in the
 * volume's index space, honouring the image's origin, spacing and direction matrix and the
 * vtkVolume's transform. Each ray's interval is cut into steps of Δs (the sample distance in
 * world units) from its entry point: the integrating modes (composite, additive, average) sample
 * each step at its midpoint t_entry + (k + ½)Δs, the extremum and iso-surface searches at its
 * start t_entry + kΔs; the last, partial step of a ray is composited with its fractional length.
 *
 * Classification is post-interpolative by default: the scalar is reconstructed (nearest or
 * trilinear, from the property's interpolation type) and then looked up in a table sampled from
 * the property's colour (RGB or gray) and scalar-opacity functions of component 0; with
 * SetClassifyBeforeInterpolation the voxels are classified first and their colours
 * interpolated. The table is vtkVGTransferTable's, shared with vtkVGClassifier: exact per value
 * for integer scalars whose range has at most 65536 values, otherwise sized until its measured
 * error against the VTK functions is at most 1e-4.
 *
 * Opacity: the transfer function's alpha a means "per ScalarOpacityUnitDistance u of ray", as
 * in VTK. The exact model gives a step of Δs the opacity 1 - (1 - a)^(Δs/u) = 1 - exp(-μΔs);
 * the Taylor model uses its first-order term μΔs (error ≈ (μΔs)²/2, clamped to 1).
 *
 * A vtkVolumeProperty whose colour or scalar-opacity function of component 0 was never set is
 * refused with an error (VTK's getters would hand out placeholder ramps over [0, 1024], which
 * VTK's own mappers render as a grey block); so are empty functions.
 *
 * Blend modes are VTK's, with VTK's meaning: COMPOSITE; MAXIMUM_ and MINIMUM_INTENSITY (the
 * extreme reconstructed scalar, classified with the transfer function's own opacity);
 * AVERAGE_INTENSITY (the mean of a(s)·ŝ over the samples inside the mapper's
 * AverageIPScalarRange, ŝ the scalar normalised to the data range, as an opaque grey);
 * ADDITIVE (X-ray: the line integral Σ a(s)·(ℓ/u)·ŝ as an opaque grey, clamped only at the end;
 * both sums compensated); ISOSURFACE (the property's iso values: crossings refined below the
 * sample spacing, thin features between samples searched, composited front to back with the
 * transfer function's colour and opacity at the iso value).
 *
 * Shading (the property's Shade, ambient, diffuse, specular and specular power; the renderer's
 * lights as directional lights; two-sided Blinn–Phong with a white ambient term, as VTK's GPU
 * mapper) and gradient-magnitude opacity apply to COMPOSITE and ISOSURFACE. Gradients are
 * central differences of the reconstruction in world units, one-sided at the faces; a gradient
 * below a millionth of a full-range jump per voxel is not normalised (ambient only).
 *
 * Dependent RGBA input (4 components, unsigned char or float, the property's
 * IndependentComponents off — what vtkVGClassifier writes) renders in COMPOSITE mode: colour from
 * components 0–2 (unsigned char / 255), opacity from the scalar-opacity function applied to
 * component 3, step-corrected; unshaded and without space leaping.
 *
 * Non-finite samples (NaN or ±Inf voxels, or samples interpolated from them) are empty: they
 * add nothing to the ray. Everything not supported (other multi-component layouts, SLICE blend)
 * is refused with an error and a blank image, and so is a flat volume (one point along an axis:
 * its box has no thickness, every ray would cross it in zero length).
 *
 * Cropping (vtkVolumeMapper's regions: the sub-volume exactly per ray, any other region
 * combination per sample) and clipping planes (the half-space normal·(x - origin) >= 0 is kept,
 * each plane narrowing every ray's interval exactly) are honoured.
 *
 * RenderToImage() renders into a vtkImageData without OpenGL; Render() runs the same code at
 * the renderer's size, stops rays at the depth of opaque geometry already in the window's
 * depth buffer (intermixing), and shows the result pixel for pixel (vtkVGImageDisplay): every
 * window pixel is the pixel RenderToImage computes for it, rounded to 8 bits and composited over
 * the window. The image does not depend on the number of threads.
 *
 * @sa vtkFixedPointVolumeRayCastMapper vtkGPUVolumeRayCastMapper
 */
#ifndef vtkVGRayCastMapper_h
#define vtkVGRayCastMapper_h

#include "VolumeGraphicsModule.h" // For export macro
#include "vtkVolumeMapper.h"

#include <memory> // For std::unique_ptr

class vtkDataArray;
class vtkImageData;
class vtkRenderer;
class vtkVGImageDisplay;
class vtkVolume;
class vtkVolumeProperty;

class VOLUMEGRAPHICS_EXPORT vtkVGRayCastMapper : public vtkVolumeMapper
{
public:
  static vtkVGRayCastMapper* New();
  vtkTypeMacro(vtkVGRayCastMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Distance between samples along a ray, in world units. 0 (the default) means half the
   * smallest world-space voxel spacing of the input. A frame never takes more than 2^16
   * samples along the volume's longest chord (vg::MaxSamplesPerRay): a smaller distance is
   * raised to that bound, with one warning. Like every double setting, a non-finite value is
   * refused with an error and the setting kept (docs/input-policy.md).
   */
  virtual void SetSampleDistance(double value);
  vtkGetMacro(SampleDistance, double);
  ///@}

  ///@{
  /**
   * Front-to-back compositing stops a ray once its accumulated opacity reaches this value
   * (1 disables it, so the image is the full integral). What is left out is weighted by at
   * most 1 - threshold, so a threshold τ changes no channel by more than 1 - τ. The default,
   * 0.999, bounds that by 0.26/255, below half an 8-bit level: a displayed pixel moves by at
   * most one level, and only where the full integral lies within 0.26 of a rounding boundary.
   * VTK's CPU mappers stop at 0.99 (up to 2.55/255, which a user sees on thin or faint
   * material). docs/defaults.md has what each default costs, measured. Ignored when
   * compositing back to front.
   */
  virtual void SetEarlyRayTerminationOpacity(double value);
  vtkGetMacro(EarlyRayTerminationOpacity, double);
  ///@}

  enum CompositeOrderType
  {
    FRONT_TO_BACK = 0,
    BACK_TO_FRONT = 1
  };
  ///@{
  /** Order in which samples are composited; both give the same image up to rounding. */
  vtkSetClampMacro(CompositeOrder, int, FRONT_TO_BACK, BACK_TO_FRONT);
  vtkGetMacro(CompositeOrder, int);
  void SetCompositeOrderToFrontToBack()
  {
    this->SetCompositeOrder(FRONT_TO_BACK);
  }
  void SetCompositeOrderToBackToFront()
  {
    this->SetCompositeOrder(BACK_TO_FRONT);
  }
  ///@}

  enum OpacityModelType
  {
    EXACT = 0,
    TAYLOR = 1
  };
  ///@{
  /** Per-step opacity: exact 1 - exp(-μΔs) (default) or the first-order μΔs. */
  vtkSetClampMacro(OpacityModel, int, EXACT, TAYLOR);
  vtkGetMacro(OpacityModel, int);
  void SetOpacityModelToExact()
  {
    this->SetOpacityModel(EXACT);
  }
  void SetOpacityModelToTaylor()
  {
    this->SetOpacityModel(TAYLOR);
  }
  ///@}

  ///@{
  /**
   * Empty-space skipping (default on): a min/max block structure, rebuilt when the scalars
   * change and re-classified when the transfer function changes, lets rays jump over blocks
   * that cannot contribute. Lossless: the image is bit-identical with it off.
   */
  vtkSetMacro(SpaceLeaping, bool);
  vtkGetMacro(SpaceLeaping, bool);
  vtkBooleanMacro(SpaceLeaping, bool);
  ///@}

  ///@{
  /**
   * Exact maximum / minimum intensity (default on). With it on, MAXIMUM_INTENSITY and
   * MINIMUM_INTENSITY with linear interpolation find the extreme of the trilinear
   * reconstruction along the whole ray, cell by cell (the field is a cubic along the ray in each
   * cell), instead of the extreme of samples SampleDistance apart: no thin feature between two
   * samples is missed, the result never exceeds the true extreme (up to rounding), and
   * SampleDistance has no effect. The cost follows the cells a ray crosses (LastSampleCount
   * counts the cells examined); cells and blocks that cannot beat the running extreme are
   * skipped. Nearest interpolation and cropping regions other than a sub-volume keep the
   * sampled search. Each ray of the exact search, and of the sampled one with SpaceLeaping
   * on, is seeded with the extremes its neighbouring pixels found (the image does not depend
   * on the seeds or the threads). It is the default because it trades nothing: it is exact,
   * and measured faster than the sampled search at the default step (half a voxel); only at
   * coarse sample distances is the sampled search (off, with a larger SampleDistance) faster,
   * at the cost of missed peaks (docs/defaults.md).
   */
  vtkSetMacro(ExactExtremum, bool);
  vtkGetMacro(ExactExtremum, bool);
  vtkBooleanMacro(ExactExtremum, bool);
  ///@}

  ///@{
  /**
   * Refinement of the sampled maximum / minimum intensity (default 0: off). After the search
   * finds the extreme sample of a ray, each of these levels evaluates the reconstruction
   * half as far on either side of the best point so far (SampleDistance / 2, then / 4, ...)
   * and keeps whichever is more extreme: 2 samples per level per ray. A peak that lies between
   * two samples is then found to within SampleDistance / 2^(levels + 1) instead of half a step,
   * so a coarse step with refinement reaches the RMSE of a much finer one (ch2 at 512²: see
   * docs/bench). Every value taken is the reconstruction's at a point of the ray, so the result
   * never exceeds the true extreme; a thin feature that no sample comes near is missed as
   * before (ExactExtremum misses none). No effect with ExactExtremum on (it is exact already)
   * or in the other blend modes.
   */
  vtkSetClampMacro(ExtremumRefinement, int, 0, 16);
  vtkGetMacro(ExtremumRefinement, int);
  ///@}

  ///@{
  /**
   * Pre-classification (off by default: post-classification). With trilinear interpolation,
   * the 8 voxels around a sample are classified one by one (the same table the classification
   * filters use) and their premultiplied colours are interpolated, instead of classifying the
   * interpolated scalar. Post-classification resolves transfer-function features finer than a
   * voxel; pre-classification never blends the colours of values the field does not hold (and
   * a NaN voxel only darkens its own cell). With nearest interpolation both are the same.
   */
  vtkSetMacro(ClassifyBeforeInterpolation, bool);
  vtkGetMacro(ClassifyBeforeInterpolation, bool);
  vtkBooleanMacro(ClassifyBeforeInterpolation, bool);
  ///@}

  ///@{
  /** Worker threads (vtkSMPTools, STDThread backend); 0 (default) means all cores. */
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /**
   * Renders what the renderer's active camera sees (its clipping range as it stands) into
   * `out`: width x height x 1, 4-component float, premultiplied RGBA, pixel (0,0) bottom left,
   * plus a point-data array "Depth": the window depth in [0, 1] (OpenGL convention) of the
   * first contributing sample of each ray (composite: first non-zero opacity; iso-surface:
   * first hit; maximum / minimum intensity: the extreme sample), 1 where nothing contributed.
   * Needs no OpenGL context. Returns 1 on success; on bad input it reports a vtkErrorMacro,
   * leaves `out` a transparent (all-zero) image of the requested size and returns 0.
   */
  int RenderToImage(vtkRenderer* ren, vtkVolume* vol, int width, int height, vtkImageData* out);

  /** Renders at the renderer's size and draws the image in its viewport. */
  void Render(vtkRenderer* ren, vtkVolume* vol) override;

  void ReleaseGraphicsResources(vtkWindow*) override;

  ///@{
  /**
   * Statistics of the last frame: wall time of the ray casting, samples taken, and the
   * world-space sample distance used (SampleDistance, or its default of half the smallest
   * voxel edge in world units, raised where the bound on samples per ray requires).
   */
  vtkGetMacro(LastRenderTimeInSeconds, double);
  vtkGetMacro(LastSampleCount, vtkIdType);
  vtkGetMacro(LastSampleDistance, double);
  ///@}

  /**
   * The viewport pixels (x0, y0, x1, y1) that the last Render() drew: the projection of the
   * volume's (cropped) box, outside which no ray can meet the volume, so every pixel there is
   * transparent and is neither cast nor uploaded. Empty (x0 > x1) when nothing was drawn, the
   * whole viewport when the box has no bound projection (a box corner behind the eye). VTK's
   * display helper resamples what it draws by (n - 1)/n about this rectangle's centre, as it
   * does vtkFixedPointVolumeRayCastMapper's image, which also covers the volume's projection.
   */
  vtkGetVector4Macro(LastDisplayRectangle, int);

protected:
  vtkVGRayCastMapper();
  ~vtkVGRayCastMapper() override;

  double SampleDistance = 0.0;
  double EarlyRayTerminationOpacity = 0.999;
  int CompositeOrder = FRONT_TO_BACK;
  int OpacityModel = EXACT;
  int NumberOfThreads = 0;
  bool SpaceLeaping = true;
  bool ExactExtremum = true;
  int ExtremumRefinement = 0;
  bool ClassifyBeforeInterpolation = false;
  double LastRenderTimeInSeconds = 0.0;
  vtkIdType LastSampleCount = 0;
  double LastSampleDistance = 0.0;
  int LastDisplayRectangle[4] = { 0, 0, -1, -1 };

  vtkVGImageDisplay* DisplayPass = nullptr; // draws the window image pixel for pixel

private:
  vtkVGRayCastMapper(const vtkVGRayCastMapper&) = delete;
  void operator=(const vtkVGRayCastMapper&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;

  // The opacity table of RGBA input (component 3), rebuilt when the property changes.
  bool UpdateAlphaTable(vtkVolumeProperty* property, vtkDataArray* scalars, const double range[2]);

  // Casts width x height rays with the given aspect into a premultiplied float RGBA buffer
  // (4 floats per pixel, already sized), or with rgba null into 8-bit display bytes (the window
  // path: no float image is kept). Returns false after reporting an error. depth (optional)
  // receives each ray's first-contribution window depth; depthLimit (optional) is the window
  // depth of opaque geometry per pixel, where rays stop. drawn (optional) receives the pixels
  // (x0, y0, x1, y1) outside which every pixel is transparent (BoxRowSpans' rows and columns).
  bool CastRays(vtkRenderer* ren, vtkVolume* vol, int width, int height, double aspect, float* rgba,
    float* depth, const float* depthLimit, unsigned char* display = nullptr, int* drawn = nullptr);

  // CastRays' steps, in the order it runs them; those returning bool report an error and return
  // false when the frame cannot be cast.
  struct Frame;
  bool CheckInput(vtkRenderer* ren, vtkVolume* vol, Frame& f); // vgmapper::OpenFrame, RGBA rules
  bool UpdateTables(Frame& f);                   // value range, transfer or RGBA opacity table
  void PlaceVolume(Frame& f);                    // world -> index, cropped box, clipping planes
  void ChooseSampling(Frame& f);                 // sample distance (bounded), settings, step
  bool UpdateBlocks(Frame& f);                   // space-leaping blocks and their empty flags
  bool SetUpShading(vtkRenderer* ren, Frame& f); // iso values, shading, gradient opacity
  void SetUpRays(vtkRenderer* ren, int width, int height, double aspect, const float* depthLimit,
    int* drawn, Frame& f); // camera -> rays, tile entries, row spans
  bool Dispatch(Frame& f, float* rgba, float* depth, unsigned char* display); // the tiles
};

#endif
