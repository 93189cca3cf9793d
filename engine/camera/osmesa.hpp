#pragma once
// libOSMesa, loaded when the first offscreen view is made, not at program
// start: it brings LLVM (~60 ms of dynamic loading) that commands which never
// render (info, verify, export, ...) should not pay for. Shared by the depth
// cameras of a run and the colour views of a report.
#include <GL/osmesa.h>
#include <GL/gl.h>

#include <string>

namespace terrace {

#define TERRACE_OSMESA_FNS(X)                                                                                            \
  X(OSMesaCreateContextExt) X(OSMesaMakeCurrent) X(OSMesaDestroyContext) X(glClear) X(glClearColor) X(glClearDepth)     \
  X(glColorPointer) X(glDepthFunc) X(glDepthMask) X(glDepthRange) X(glDisable) X(glDisableClientState) X(glDrawArrays) \
  X(glDrawElements) X(glEnable) X(glEnableClientState) X(glFinish) X(glGetError) X(glGetString) X(glLoadMatrixd)        \
  X(glMatrixMode) X(glPixelStorei) X(glReadPixels) X(glShadeModel) X(glVertexPointer) X(glViewport)

struct OsMesaApi {
#define TERRACE_OSMESA_FN(name) decltype(&::name) name = nullptr;
  TERRACE_OSMESA_FNS(TERRACE_OSMESA_FN)
#undef TERRACE_OSMESA_FN
};

// Loads the library on first use; throws std::runtime_error naming the package.
const OsMesaApi& osmesa();

// llvmpipe must rasterise on the calling thread and start no shader-cache
// writer (depth_camera.hpp): sets LP_NUM_THREADS=0 and
// MESA_SHADER_CACHE_DISABLE=true before the first context.
void forceSingleThreadedMesa();

// The state every offscreen frame starts from: the viewport, no culling or
// fixed-function lighting, a depth test (less, written, range 0..1), both
// buffers cleared (colour to `clear`), and the projection and model-view
// matrices (column-major).
void beginFrame(const OsMesaApi& gl, int width, int height, const double* projection, const double* modelview, const float clear[4]);

// "GL_VERSION; GL_RENDERER" of the first context (set by the first depth camera).
std::string& loadedMesa();

}  // namespace terrace
