/**
 * @file vgExampleUtilities.h
 * @brief What the example programs share: grabbing the render window and timing frames.
 */
#ifndef vgExampleUtilities_h
#define vgExampleUtilities_h

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <vector>

namespace vgexample
{

/// The window's back buffer as RGB, deep-copied (the grab filter is reused by VTK otherwise).
inline vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

/// Wall times of `frames` renders after one warm-up render (tables, blocks, textures), sorted.
inline std::vector<double> TimeFrames(vtkRenderWindow* window, int frames)
{
  window->Render();
  std::vector<double> times;
  for (int f = 0; f < frames; ++f)
  {
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    window->Render();
    timer->StopTimer();
    times.push_back(timer->GetElapsedTime());
  }
  std::sort(times.begin(), times.end());
  return times;
}

} // namespace vgexample

#endif
