/**
 * @class vtkVGImageDisplay
 * @brief Shows a mapper's premultiplied 8-bit RGBA image in the VTK window pixel for pixel.
 *
 * Every mapper of the module computes one image pixel per viewport pixel, at the pixel's centre.
 * vtkRayCastImageDisplayHelper, which VTK's CPU mappers draw with, does not show that image as
 * it is: its quad spans the image while its texture coordinates run from the first to the last
 * texel centre, so an N-pixel image is magnified by N/(N-1) about its centre and linearly
 * filtered (half a pixel of shift at the borders, a blur on every silhouette).
 *
 * This class draws the image with its own textured pass instead: a quad over the renderer's
 * viewport whose fragment shader fetches the texel of its own window pixel (texelFetch, no
 * filtering, no texture coordinates), so window pixel (x0 + i, y0 + j) of the viewport receives
 * exactly image pixel (i, j) of the rectangle drawn. It blends "over" for premultiplied colour
 * (GL_ONE, GL_ONE_MINUS_SRC_ALPHA), writes no depth, and tests the depth buffer at one given
 * depth, as the helper does, so opaque geometry in front of that depth hides the volume.
 *
 * Module-private (not wrapped or installed): the mappers' Render() draws through it.
 */
#ifndef vtkVGImageDisplay_h
#define vtkVGImageDisplay_h

#include "vtkObject.h"

class vtkOpenGLQuadHelper;
class vtkRenderer;
class vtkTextureObject;
class vtkWindow;

class vtkVGImageDisplay : public vtkObject
{
public:
  static vtkVGImageDisplay* New();
  vtkTypeMacro(vtkVGImageDisplay, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Draws `width` x `height` premultiplied RGBA8 pixels (rows packed, bottom row first) over
   * the renderer's current viewport with their lower-left pixel at viewport pixel (x0, y0),
   * at window depth `depth` (in [0, 1]). Returns false, after an error, when the renderer's
   * window is not an OpenGL window or the shader cannot be built.
   */
  bool Draw(vtkRenderer* ren, int x0, int y0, int width, int height, const unsigned char* rgba,
    float depth);

  /// Frees the texture and the shader program of `window`'s context.
  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkVGImageDisplay();
  ~vtkVGImageDisplay() override;

private:
  vtkVGImageDisplay(const vtkVGImageDisplay&) = delete;
  void operator=(const vtkVGImageDisplay&) = delete;

  vtkTextureObject* Texture = nullptr;
  vtkOpenGLQuadHelper* Quad = nullptr;
  vtkWindow* QuadWindow = nullptr; // the window whose context holds Quad's program
};

#endif
