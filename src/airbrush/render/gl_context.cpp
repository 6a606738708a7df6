#include "airbrush/render/gl_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <vector>

#include "airbrush/core/error.h"

namespace airbrush {
namespace {

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// The calling thread's last EGL error, as "0x3002".
std::string egl_error_name() {
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%04x", static_cast<unsigned>(eglGetError()));
  return hex;
}

// EGL initialises a display once however often eglInitialize is called, and one eglTerminate ends every
// context on it; the contexts of a process share their display (EGL hands out one per device). So the
// contexts on each display are counted, and the last one to go terminates it. The mutex also makes contexts
// one at a time, whichever threads make them.
std::mutex display_mutex;
std::map<EGLDisplay, int> display_users;

// A core context on the initialised `dpy`, current on this thread; nullptr on failure.
EGLContext core_context(EGLDisplay dpy) {
  if (!eglBindAPI(EGL_OPENGL_API)) return nullptr;
  const char* ext = eglQueryString(dpy, EGL_EXTENSIONS);
  EGLConfig config = nullptr;
  if (!has_extension(ext, "EGL_KHR_no_config_context")) {
    const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                              EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(dpy, attribs, &config, 1, &count) || count == 0) return nullptr;
  }
  for (const EGLint version : {45, 33}) {
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                              version / 10,
                              EGL_CONTEXT_MINOR_VERSION,
                              version % 10,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, attribs);
    if (ctx == EGL_NO_CONTEXT) continue;
    if (eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) return ctx;
    eglDestroyContext(dpy, ctx);
  }
  return nullptr;
}

// Initialises `dpy` and makes a core context current on it, counted as a user of the display; nullptr on
// failure (the display terminated again if nothing else uses it). With display_mutex held.
EGLContext try_context(EGLDisplay dpy) {
  EGLint major = 0, minor = 0;
  if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor)) return nullptr;
  EGLContext ctx = core_context(dpy);
  if (ctx)
    ++display_users[dpy];
  else if (display_users[dpy] == 0)
    eglTerminate(dpy);
  return ctx;
}

// Whether the current context is Mesa's llvmpipe or softpipe.
bool software_renderer_is_current() {
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::string renderer = name ? name : "";
  return renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos;
}

}  // namespace

std::unique_ptr<HeadlessGl> HeadlessGl::create() {
  const std::lock_guard lock(display_mutex);
  std::unique_ptr<HeadlessGl> gl(new HeadlessGl);
  const char* forced = std::getenv("AIRBRUSH_EGL");
  const std::string want = forced ? forced : "";
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);

  if ((want.empty() || want == "device") && has_extension(client_ext, "EGL_EXT_platform_device")) {
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto query_device_string =
        reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
    EGLint count = 0;
    if (query_devices && query_devices(0, nullptr, &count) && count > 0) {
      std::vector<EGLDeviceEXT> devices(count);
      query_devices(count, devices.data(), &count);
      // Hardware devices first; Mesa's software device last.
      std::stable_partition(devices.begin(), devices.end(), [&](EGLDeviceEXT d) {
        const char* ext = query_device_string ? query_device_string(d, EGL_EXTENSIONS) : nullptr;
        return !has_extension(ext, "EGL_MESA_device_software");
      });
      for (EGLDeviceEXT d : devices) {
        EGLDisplay dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, d, nullptr);
        if (EGLContext ctx = try_context(dpy)) {
          gl->display_ = dpy, gl->context_ = ctx, gl->platform_ = "EGL device";
          gl->software_ = software_renderer_is_current();
          return gl;
        }
      }
    }
  }
  if ((want.empty() || want == "surfaceless") && has_extension(client_ext, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (EGLContext ctx = try_context(dpy)) {
      gl->display_ = dpy, gl->context_ = ctx, gl->platform_ = "EGL surfaceless";
      gl->software_ = software_renderer_is_current();
      return gl;
    }
  }
  throw Error("OpenGL",
              "no headless OpenGL 3.3+ core context could be created through EGL (device or surfaceless "
              "platform); is Mesa (libegl-mesa0, libgl1-mesa-dri) installed?",
              Error::Kind::internal);
}

HeadlessGl::~HeadlessGl() {
  const std::lock_guard lock(display_mutex);
  auto dpy = static_cast<EGLDisplay>(display_);
  eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(dpy, static_cast<EGLContext>(context_));
  if (--display_users[dpy] == 0) eglTerminate(dpy);
}

void HeadlessGl::make_current() const {
  if (eglGetCurrentContext() == static_cast<EGLContext>(context_)) return;
  if (!eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                      static_cast<EGLContext>(context_)))
    throw Error("OpenGL",
                "the renderer's context cannot be made current on this thread (EGL error " +
                    egl_error_name() + "; is another thread drawing with it?)",
                Error::Kind::internal);
}

void HeadlessGl::release_current() const {
  if (eglGetCurrentContext() == static_cast<EGLContext>(context_))
    eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

std::mutex& software_gl_turns() {
  static std::mutex turns;
  return turns;
}

ContextOnThisThread::ContextOnThisThread(const HeadlessGl& gl) : gl_(gl) {
  if (gl_.software()) turn_ = std::unique_lock(software_gl_turns());
  gl_.make_current();
}

ContextOnThisThread::~ContextOnThisThread() {
  gl_.release_current();
}

std::string HeadlessGl::description() const {
  auto str = [](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(glGetString(e));
    return std::string(s ? s : "?");
  };
  return str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION) + " (" + platform_ + ")";
}

}  // namespace airbrush
