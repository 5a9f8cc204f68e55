/**
 * @file vgRenderVolume.h
 * @brief How vg render reads a volume without ever crashing or printing VTK's dumps: VTK's
 * messages captured as one line each, and ReadVolume, which refuses every file it cannot
 * render with one sentence (vgRender.cxx reports it).
 */
#ifndef vgRenderVolume_h
#define vgRenderVolume_h

#include "vgRenderOptions.h" // OneLine

#include "vtkImageData.h"
#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"

#include <cstddef>
#include <string>
#include <vector>

namespace vgrender
{
/**
 * @class vgCapturedOutputWindow
 * @brief Collects VTK's error and warning messages instead of printing them, so that the
 * program can report the first error as one line of its own.
 */
class vgCapturedOutputWindow : public vtkOutputWindow
{
public:
  static vgCapturedOutputWindow* New();
  vtkTypeMacro(vgCapturedOutputWindow, vtkOutputWindow);

  void DisplayErrorText(const char* text) override
  {
    this->Record(text, this->Errors);
  }
  void DisplayWarningText(const char* text) override
  {
    this->Record(text, this->Warnings);
  }
  void DisplayGenericWarningText(const char* text) override
  {
    this->Record(text, this->Warnings);
  }
  void DisplayText(const char*) override {}
  void DisplayDebugText(const char*) override {}

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

protected:
  vgCapturedOutputWindow() = default;

private:
  vgCapturedOutputWindow(const vgCapturedOutputWindow&) = delete;
  void operator=(const vgCapturedOutputWindow&) = delete;

  // VTK's text is "ERROR: In FILE, line N\nvtkClass (0x...): message\n\n": keep
  // "vtkClass: message" on one line.
  static void Record(const char* text, std::vector<std::string>& into)
  {
    std::string message = text ? text : "";
    if (message.compare(0, 3, "In ") == 0 || message.find(": In ") != std::string::npos)
    {
      const auto newline = message.find('\n');
      message = newline == std::string::npos ? message : message.substr(newline + 1);
    }
    const auto open = message.find(" (0x");
    const auto close = message.find("): ");
    if (open != std::string::npos && close != std::string::npos && open < close)
    {
      message = message.substr(0, open) + message.substr(close + 1);
    }
    into.push_back(vgrender::OneLine(message));
  }
};

/// The output window main() installs (vtkOutputWindow::SetInstance).
vgCapturedOutputWindow* Captured();

/// The first VTK error since `since` errors were recorded, or `fallback` if there is none.
std::string FirstErrorSince(std::size_t since, const std::string& fallback);

std::string Lowercase(std::string s);
bool EndsWith(const std::string& s, const std::string& suffix);

/**
 * Reads `fileName` with the reader its extension names, after that reader's CanReadFile
 * accepts it and the size its header claims fits the file and the machine, and checks that the
 * result is a volume of single-component scalars. False with `error` set otherwise.
 */
bool ReadVolume(
  const std::string& fileName, vtkSmartPointer<vtkImageData>& volume, std::string& error);
} // namespace vgrender

#endif
