// The OpenGL 3.3 core entry points the renderer uses, as function pointers loaded through
// whatever context is current (OSMesa, EGL or a GLFW window): call them as gl::Clear(...).
// A hand list instead of a generated loader, because Debian 12 ships none (no glad) and we
// use about sixty functions. Types and enums come from Khronos' glcorearb.h.
#pragma once
#include <string>

#include <GL/glcorearb.h>

namespace sievelab {

using GlProc = void (*)();
using GlGetProcAddress = GlProc (*)(const char* name);

// X(UPPER, Name): the pointer gl::Name of type PFNGL<UPPER>PROC, loaded as "gl<Name>".
#define SIEVELAB_GL_FUNCTIONS(X)                                                      \
  X(ACTIVETEXTURE, ActiveTexture)                                                     \
  X(ATTACHSHADER, AttachShader)                                                       \
  X(BINDBUFFER, BindBuffer)                                                           \
  X(BINDFRAMEBUFFER, BindFramebuffer)                                                 \
  X(BINDRENDERBUFFER, BindRenderbuffer)                                               \
  X(BINDTEXTURE, BindTexture)                                                         \
  X(BINDVERTEXARRAY, BindVertexArray)                                                 \
  X(BLENDFUNC, BlendFunc)                                                             \
  X(BLENDFUNCSEPARATE, BlendFuncSeparate)                                             \
  X(BLITFRAMEBUFFER, BlitFramebuffer)                                                 \
  X(BUFFERDATA, BufferData)                                                           \
  X(BUFFERSUBDATA, BufferSubData)                                                     \
  X(CHECKFRAMEBUFFERSTATUS, CheckFramebufferStatus)                                   \
  X(CLEAR, Clear)                                                                     \
  X(CLEARCOLOR, ClearColor)                                                           \
  X(COMPILESHADER, CompileShader)                                                     \
  X(CREATEPROGRAM, CreateProgram)                                                     \
  X(CREATESHADER, CreateShader)                                                       \
  X(CULLFACE, CullFace)                                                               \
  X(DELETEBUFFERS, DeleteBuffers)                                                     \
  X(DELETEFRAMEBUFFERS, DeleteFramebuffers)                                           \
  X(DELETEPROGRAM, DeleteProgram)                                                     \
  X(DELETERENDERBUFFERS, DeleteRenderbuffers)                                         \
  X(DELETESHADER, DeleteShader)                                                       \
  X(DELETETEXTURES, DeleteTextures)                                                   \
  X(DELETEVERTEXARRAYS, DeleteVertexArrays)                                           \
  X(DEPTHFUNC, DepthFunc)                                                             \
  X(DEPTHMASK, DepthMask)                                                             \
  X(DISABLE, Disable)                                                                 \
  X(DRAWARRAYS, DrawArrays)                                                           \
  X(DRAWARRAYSINSTANCED, DrawArraysInstanced)                                         \
  X(DRAWELEMENTS, DrawElements)                                                       \
  X(ENABLE, Enable)                                                                   \
  X(ENABLEVERTEXATTRIBARRAY, EnableVertexAttribArray)                                 \
  X(FINISH, Finish)                                                                   \
  X(FRAMEBUFFERRENDERBUFFER, FramebufferRenderbuffer)                                 \
  X(GENBUFFERS, GenBuffers)                                                           \
  X(GENFRAMEBUFFERS, GenFramebuffers)                                                 \
  X(GENRENDERBUFFERS, GenRenderbuffers)                                               \
  X(GENTEXTURES, GenTextures)                                                         \
  X(GENVERTEXARRAYS, GenVertexArrays)                                                 \
  X(GETERROR, GetError)                                                               \
  X(GETINTEGERV, GetIntegerv)                                                         \
  X(GETPROGRAMINFOLOG, GetProgramInfoLog)                                             \
  X(GETPROGRAMIV, GetProgramiv)                                                       \
  X(GETSHADERINFOLOG, GetShaderInfoLog)                                               \
  X(GETSHADERIV, GetShaderiv)                                                         \
  X(GETSTRING, GetString)                                                             \
  X(GETUNIFORMLOCATION, GetUniformLocation)                                           \
  X(LINKPROGRAM, LinkProgram)                                                         \
  X(PIXELSTOREI, PixelStorei)                                                         \
  X(READBUFFER, ReadBuffer)                                                           \
  X(READPIXELS, ReadPixels)                                                           \
  X(RENDERBUFFERSTORAGEMULTISAMPLE, RenderbufferStorageMultisample)                   \
  X(SCISSOR, Scissor)                                                                 \
  X(SHADERSOURCE, ShaderSource)                                                       \
  X(TEXIMAGE2D, TexImage2D)                                                           \
  X(TEXPARAMETERI, TexParameteri)                                                     \
  X(UNIFORM1F, Uniform1f)                                                             \
  X(UNIFORM1I, Uniform1i)                                                             \
  X(UNIFORM2F, Uniform2f)                                                             \
  X(UNIFORM3F, Uniform3f)                                                             \
  X(UNIFORM4F, Uniform4f)                                                             \
  X(UNIFORMMATRIX4FV, UniformMatrix4fv)                                               \
  X(USEPROGRAM, UseProgram)                                                           \
  X(VERTEXATTRIBDIVISOR, VertexAttribDivisor)                                         \
  X(VERTEXATTRIBPOINTER, VertexAttribPointer)                                         \
  X(VIEWPORT, Viewport)

namespace gl {
#define SIEVELAB_GL_DECLARE(upper, name) extern PFNGL##upper##PROC name;
SIEVELAB_GL_FUNCTIONS(SIEVELAB_GL_DECLARE)
#undef SIEVELAB_GL_DECLARE
}  // namespace gl

// Loads every pointer above through get_proc (call with a context current). Returns false
// and names the first missing function in *missing when one cannot be found.
bool load_gl_functions(GlGetProcAddress get_proc, std::string* missing = nullptr);

// True once load_gl_functions has succeeded.
bool gl_functions_loaded();

}  // namespace sievelab
