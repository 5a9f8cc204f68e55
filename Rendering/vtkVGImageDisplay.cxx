#include "vtkVGImageDisplay.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>

vtkStandardNewMacro(vtkVGImageDisplay);

namespace
{
// The quad covers the viewport and its texture coordinates run from 0 to 1 across it, so at a
// fragment they are (pixel + 0.5) / viewport size: the floor of their product with the size is
// the viewport pixel, exactly (the interpolation's rounding is far below half a pixel). The
// fragment then fetches that pixel's texel: no texture coordinate of the image and no filter
// enters its value.
const char* const FragmentShader = R"(//VTK::System::Dec
in vec2 texCoord;
uniform sampler2D source;
uniform vec2 viewportSize;
uniform int imageX0;
uniform int imageY0;
uniform int imageWidth;
uniform int imageHeight;
uniform float depth;
//VTK::Output::Dec
void main()
{
  ivec2 pixel = ivec2(floor(texCoord * viewportSize));
  ivec2 texel = pixel - ivec2(imageX0, imageY0);
  if (texel.x < 0 || texel.y < 0 || texel.x >= imageWidth || texel.y >= imageHeight)
  {
    discard;
  }
  gl_FragData[0] = texelFetch(source, texel, 0);
  gl_FragDepth = depth;
}
)";
} // namespace

//------------------------------------------------------------------------------
vtkVGImageDisplay::vtkVGImageDisplay()
  : Texture(vtkTextureObject::New())
{
}

//------------------------------------------------------------------------------
vtkVGImageDisplay::~vtkVGImageDisplay()
{
  delete this->Quad;
  this->Texture->Delete();
}

//------------------------------------------------------------------------------
bool vtkVGImageDisplay::Draw(
  vtkRenderer* ren, int x0, int y0, int width, int height, const unsigned char* rgba, float depth)
{
  if (width < 1 || height < 1)
  {
    return true; // nothing to draw
  }
  auto* window = ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
  if (!window)
  {
    vtkErrorMacro("The renderer's window is not an OpenGL render window: nothing is drawn.");
    return false;
  }
  if (this->Quad && this->QuadWindow != window)
  {
    this->ReleaseGraphicsResources(this->QuadWindow);
  }
  if (!this->Quad)
  {
    this->Quad = new vtkOpenGLQuadHelper(window, nullptr, FragmentShader, "");
    this->QuadWindow = window;
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  if (!this->Quad->Program || !this->Quad->Program->GetCompiled())
  {
    vtkErrorMacro("The display shader could not be built: nothing is drawn.");
    return false;
  }

  // The image as a texture of its own size; texelFetch ignores the filters, which are set to
  // nearest all the same so that no sampler state can blend texels.
  this->Texture->SetContext(window);
  this->Texture->SetMinificationFilter(vtkTextureObject::Nearest);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  if (!this->Texture->Create2DFromRaw(static_cast<unsigned int>(width),
        static_cast<unsigned int>(height), 4, VTK_UNSIGNED_CHAR, const_cast<unsigned char*>(rgba)))
  {
    vtkErrorMacro("Could not upload the " << width << " x " << height << " display image.");
    return false;
  }

  vtkOpenGLState* state = window->GetState();
  int viewport[4] = { 0, 0, 0, 0 };
  state->vtkglGetIntegerv(GL_VIEWPORT, viewport);
  // Premultiplied colour composites "over" the window as C + (1 - α) C_window; the depth
  // buffer is tested (opaque geometry in front of `depth` hides the volume) but not written.
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  this->Texture->Activate();
  vtkShaderProgram* program = this->Quad->Program;
  program->SetUniformi("source", this->Texture->GetTextureUnit());
  const float viewportSize[2] = { static_cast<float>(std::max(viewport[2], 1)),
    static_cast<float>(std::max(viewport[3], 1)) };
  program->SetUniform2f("viewportSize", viewportSize);
  program->SetUniformi("imageX0", x0);
  program->SetUniformi("imageY0", y0);
  program->SetUniformi("imageWidth", width);
  program->SetUniformi("imageHeight", height);
  program->SetUniformf("depth", std::min(std::max(depth, 0.0f), 1.0f));
  this->Quad->Render();
  this->Texture->Deactivate();
  return true;
}

//------------------------------------------------------------------------------
void vtkVGImageDisplay::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Texture->ReleaseGraphicsResources(window);
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(window);
    delete this->Quad;
    this->Quad = nullptr;
  }
  this->QuadWindow = nullptr;
}

//------------------------------------------------------------------------------
void vtkVGImageDisplay::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Drawing: texelFetch per window pixel, premultiplied over\n";
}
