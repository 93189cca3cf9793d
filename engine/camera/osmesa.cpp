#include "engine/camera/osmesa.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>

namespace terrace {

const OsMesaApi& osmesa() {
  static const OsMesaApi api = [] {
    void* lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!lib) lib = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
    if (!lib) throw std::runtime_error(std::string("cannot load libOSMesa (install libosmesa6): ") + dlerror());
    OsMesaApi a;
#define TERRACE_OSMESA_FN(name)                                              \
  a.name = reinterpret_cast<decltype(&::name)>(dlsym(lib, #name));            \
  if (!a.name) throw std::runtime_error("libOSMesa lacks " #name);
    TERRACE_OSMESA_FNS(TERRACE_OSMESA_FN)
#undef TERRACE_OSMESA_FN
    return a;
  }();
  return api;
}

std::string& loadedMesa() {
  static std::string version;
  return version;
}

void beginFrame(const OsMesaApi& gl, int width, int height, const double* projection, const double* modelview, const float clear[4]) {
  gl.glViewport(0, 0, width, height);
  gl.glDisable(GL_CULL_FACE);
  gl.glDisable(GL_LIGHTING);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LESS);
  gl.glDepthMask(GL_TRUE);
  gl.glDepthRange(0.0, 1.0);
  gl.glClearDepth(1.0);
  gl.glClearColor(clear[0], clear[1], clear[2], clear[3]);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadMatrixd(projection);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadMatrixd(modelview);
}

void forceSingleThreadedMesa() {
  // Mesa reads the variables when its screen is created (first context).
  static const bool done = [] {
    setenv("LP_NUM_THREADS", "0", 1);
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
    return true;
  }();
  (void)done;
}

}  // namespace terrace
