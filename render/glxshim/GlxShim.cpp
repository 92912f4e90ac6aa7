// GLX entry points exported from the executable so that VTK's GLEW (built for GLX) can
// initialise while only an OSMesa context is current (docs/headless-rendering.md, fact 3).
//
// Why: glewInit() looks up GL functions with glXGetProcAddressARB and then insists on a
// current GLX display (glXGetCurrentDisplay, glXQueryVersion, glXGetClientString). With an
// OSMesa context there is no GLX at all. Symbols defined in the executable take precedence
// in ELF lookup, so defining them here (and exporting them: ENABLE_EXPORTS / -rdynamic)
// lets us answer for OSMesa. With no OSMesa context current every call is forwarded to the
// real libGLX (RTLD_NEXT), so Qt's or anyone else's GLX use is unaffected.
//
// This file is compiled into each rendering executable as an OBJECT library; it must not
// live in a static library, where the linker could drop it for want of a reference.

#include <GL/glx.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstring>

namespace {

using ProcAddressFn = __GLXextFuncPtr (*)(const GLubyte*);

bool osmesaCurrent() { return OSMesaGetCurrentContext() != nullptr; }

template <typename Fn>
Fn realGlx(const char* name) {
    // Cast through void* is how dlsym results become function pointers (POSIX).
    return reinterpret_cast<Fn>(dlsym(RTLD_NEXT, name));
}

// GLEW only needs a non-null display to proceed; it is never dereferenced by our answers,
// and GLEW passes it back only to the functions below.
char fake_display_storage;
Display* fakeDisplay() { return reinterpret_cast<Display*>(&fake_display_storage); }

}  // namespace

extern "C" {

__attribute__((visibility("default"))) Display* glXGetCurrentDisplay(void) {
    if (osmesaCurrent()) return fakeDisplay();
    static auto real = realGlx<Display* (*)()>("glXGetCurrentDisplay");
    return real ? real() : nullptr;
}

__attribute__((visibility("default"))) Bool glXQueryVersion(Display* dpy, int* major, int* minor) {
    if (osmesaCurrent() || dpy == fakeDisplay()) {
        if (major) *major = 1;
        if (minor) *minor = 4;
        return True;
    }
    static auto real = realGlx<Bool (*)(Display*, int*, int*)>("glXQueryVersion");
    return real ? real(dpy, major, minor) : False;
}

__attribute__((visibility("default"))) const char* glXGetClientString(Display* dpy, int name) {
    // No GLX extensions: GLEW then marks every GLX_* extension unavailable, which is true.
    if (osmesaCurrent() || dpy == fakeDisplay()) return name == GLX_EXTENSIONS ? "" : "Spinscape OSMesa shim";
    static auto real = realGlx<const char* (*)(Display*, int)>("glXGetClientString");
    return real ? real(dpy, name) : nullptr;
}

static __GLXextFuncPtr shimProcAddress(const GLubyte* name, const char* real_name) {
    const char* n = reinterpret_cast<const char*>(name);
    if (osmesaCurrent()) {
        // GLEW fetches the GLX functions it calls through this very entry point.
        if (std::strcmp(n, "glXGetCurrentDisplay") == 0)
            return reinterpret_cast<__GLXextFuncPtr>(&glXGetCurrentDisplay);
        if (std::strcmp(n, "glXQueryVersion") == 0)
            return reinterpret_cast<__GLXextFuncPtr>(&glXQueryVersion);
        if (std::strcmp(n, "glXGetClientString") == 0)
            return reinterpret_cast<__GLXextFuncPtr>(&glXGetClientString);
        if (std::strncmp(n, "glX", 3) == 0) return nullptr;
        return reinterpret_cast<__GLXextFuncPtr>(OSMesaGetProcAddress(n));
    }
    static auto real_arb = realGlx<ProcAddressFn>("glXGetProcAddressARB");
    static auto real_plain = realGlx<ProcAddressFn>("glXGetProcAddress");
    const ProcAddressFn real = std::strcmp(real_name, "glXGetProcAddressARB") == 0 ? real_arb : real_plain;
    return real ? real(name) : nullptr;
}

__attribute__((visibility("default"))) __GLXextFuncPtr glXGetProcAddressARB(const GLubyte* name) {
    return shimProcAddress(name, "glXGetProcAddressARB");
}

__attribute__((visibility("default"))) __GLXextFuncPtr glXGetProcAddress(const GLubyte* name) {
    return shimProcAddress(name, "glXGetProcAddress");
}

}  // extern "C"
