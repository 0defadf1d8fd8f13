#pragma once
// The GL entry points dayflux uses, loaded through the current back-end's GetProcAddress.
// Calling through this table instead of linking gl* symbols is what lets OSMesa (which exports
// its own gl*) and EGL (whose gl* live in glvnd's libOpenGL) share one binary: no link order
// decides which implementation a call reaches.
#include <GL/glcorearb.h>

#include <functional>
#include <string>

namespace dayflux::gl {

#define DAYFLUX_GL_FUNCTIONS(X) \
  X(PFNGLGETSTRINGPROC, GetString) \
  X(PFNGLGETINTEGERVPROC, GetIntegerv) \
  X(PFNGLGETERRORPROC, GetError) \
  X(PFNGLENABLEPROC, Enable) \
  X(PFNGLDISABLEPROC, Disable) \
  X(PFNGLVIEWPORTPROC, Viewport) \
  X(PFNGLSCISSORPROC, Scissor) \
  X(PFNGLCLEARPROC, Clear) \
  X(PFNGLCLEARCOLORPROC, ClearColor) \
  X(PFNGLCLEARDEPTHFPROC, ClearDepthf) \
  X(PFNGLCLEARBUFFERUIVPROC, ClearBufferuiv) \
  X(PFNGLCLEARBUFFERFVPROC, ClearBufferfv) \
  X(PFNGLDEPTHFUNCPROC, DepthFunc) \
  X(PFNGLDEPTHMASKPROC, DepthMask) \
  X(PFNGLCLIPCONTROLPROC, ClipControl) \
  X(PFNGLCULLFACEPROC, CullFace) \
  X(PFNGLFRONTFACEPROC, FrontFace) \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset) \
  X(PFNGLBLENDFUNCPROC, BlendFunc) \
  X(PFNGLLINEWIDTHPROC, LineWidth) \
  X(PFNGLPIXELSTOREIPROC, PixelStorei) \
  X(PFNGLREADPIXELSPROC, ReadPixels) \
  X(PFNGLREADBUFFERPROC, ReadBuffer) \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers) \
  X(PFNGLFINISHPROC, Finish) \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers) \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers) \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer) \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer) \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D) \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus) \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers) \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers) \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer) \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage) \
  X(PFNGLGENTEXTURESPROC, GenTextures) \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures) \
  X(PFNGLBINDTEXTUREPROC, BindTexture) \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D) \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri) \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture) \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays) \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays) \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray) \
  X(PFNGLGENBUFFERSPROC, GenBuffers) \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers) \
  X(PFNGLBINDBUFFERPROC, BindBuffer) \
  X(PFNGLBUFFERDATAPROC, BufferData) \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData) \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer) \
  X(PFNGLVERTEXATTRIBIPOINTERPROC, VertexAttribIPointer) \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) \
  X(PFNGLDRAWARRAYSPROC, DrawArrays) \
  X(PFNGLDRAWELEMENTSPROC, DrawElements) \
  X(PFNGLMULTIDRAWARRAYSPROC, MultiDrawArrays) \
  X(PFNGLCREATESHADERPROC, CreateShader) \
  X(PFNGLDELETESHADERPROC, DeleteShader) \
  X(PFNGLSHADERSOURCEPROC, ShaderSource) \
  X(PFNGLCOMPILESHADERPROC, CompileShader) \
  X(PFNGLGETSHADERIVPROC, GetShaderiv) \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog) \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram) \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram) \
  X(PFNGLATTACHSHADERPROC, AttachShader) \
  X(PFNGLLINKPROGRAMPROC, LinkProgram) \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv) \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog) \
  X(PFNGLUSEPROGRAMPROC, UseProgram) \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation) \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv) \
  X(PFNGLUNIFORM1IPROC, Uniform1i) \
  X(PFNGLUNIFORM1FPROC, Uniform1f) \
  X(PFNGLUNIFORM2FPROC, Uniform2f) \
  X(PFNGLUNIFORM3FPROC, Uniform3f) \
  X(PFNGLUNIFORM4FPROC, Uniform4f) \
  X(PFNGLUNIFORM1UIPROC, Uniform1ui) \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv) \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv) \
  X(PFNGLBLENDEQUATIONPROC, BlendEquation) \
  X(PFNGLCLEARBUFFERFIPROC, ClearBufferfi) \
  X(PFNGLTEXBUFFERPROC, TexBuffer)

struct Api {
#define DAYFLUX_GL_DECLARE(type, name) type name = nullptr;
  DAYFLUX_GL_FUNCTIONS(DAYFLUX_GL_DECLARE)
#undef DAYFLUX_GL_DECLARE

  // Fills every entry from `lookup` ("glGenBuffers" -> address). Returns the name of the first
  // function that could not be found, or an empty string.
  std::string load(const std::function<void*(const char*)>& lookup);
};

}  // namespace dayflux::gl
