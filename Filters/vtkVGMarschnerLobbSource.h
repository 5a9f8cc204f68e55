/**
 * @class   vtkVGMarschnerLobbSource
 * @brief   The Marschner–Lobb test signal sampled on [-1,1]³.
 *
 * ρ(x,y,z) = (1 − sin(πz/2) + α(1 + cos(2π f_M cos(πr/2)))) / (2(1 + α)), r = √(x²+y²),
 * from Marschner & Lobb (1994). Most of its energy sits near the Nyquist rate of a 41³
 * sampling, so it exposes reconstruction and classification errors that smooth test
 * volumes hide; its iso-surface ρ = 0.5 has a known position. Values are evaluated in double
 * precision and stored as float (relative rounding ≤ 2⁻²⁴). Point (i,j,k) lies at
 * -1 + 2 (i,j,k) / (dims - 1); every dimension must be at least 2.
 */
#ifndef vtkVGMarschnerLobbSource_h
#define vtkVGMarschnerLobbSource_h

#include "VolumeGraphicsModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class VOLUMEGRAPHICS_EXPORT vtkVGMarschnerLobbSource : public vtkImageAlgorithm
{
public:
  static vtkVGMarschnerLobbSource* New();
  vtkTypeMacro(vtkVGMarschnerLobbSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Number of samples along x, y and z (default 41³, the classic test size). */
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /** α, the weight of the radial ripple (default 0.25). */
  virtual void SetAlpha(double value);
  vtkGetMacro(Alpha, double);
  ///@}

  ///@{
  /** f_M, the ripple frequency (default 6). */
  virtual void SetFrequency(double value);
  vtkGetMacro(Frequency, double);
  ///@}

  /** The signal at a point, in double precision: the reference the output is tested against. */
  static double Evaluate(double x, double y, double z, double alpha, double frequency);

protected:
  vtkVGMarschnerLobbSource();
  ~vtkVGMarschnerLobbSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Dimensions[3] = { 41, 41, 41 };
  double Alpha = 0.25;
  double Frequency = 6.0;

private:
  vtkVGMarschnerLobbSource(const vtkVGMarschnerLobbSource&) = delete;
  void operator=(const vtkVGMarschnerLobbSource&) = delete;
};

#endif
