// The smallest useful VolumeGraphics application: render the Marschner–Lobb signal with
// vtkVGRayCastMapper into an image (no window needed) and save it as PNG.
// usage: vgConsumer out.png
#include "vtkVGMarschnerLobbSource.h"
#include "vtkVGRayCastMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkImageShiftScale.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  vtkNew<vtkVGMarschnerLobbSource> source;
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.2, 0.3, 1.0);
  color->AddRGBPoint(1.0, 1.0, 0.4, 0.2);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.3, 0.0);
  opacity->AddPoint(1.0, 0.4);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.1);
  property->SetInterpolationTypeToLinear();

  vtkNew<vtkVGRayCastMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  source->Update();
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->ResetCameraClippingRange();

  vtkNew<vtkImageData> rgba; // float, premultiplied RGBA
  if (!mapper->RenderToImage(renderer, volume, 256, 256, rgba))
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkImageShiftScale> to8bit;
  to8bit->SetInputData(rgba);
  to8bit->SetScale(255.0);
  to8bit->SetOutputScalarTypeToUnsignedChar();
  to8bit->ClampOverflowOn();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(to8bit->GetOutputPort());
  writer->SetFileName(argc > 1 ? argv[1] : "vgConsumer.png");
  writer->Write();
  std::cout << "rendered " << mapper->GetLastSampleCount() << " samples in "
            << mapper->GetLastRenderTimeInSeconds() << " s\n";
  return writer->GetErrorCode() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
