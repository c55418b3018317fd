#include "platform/osmesa_context.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <new>

#include <dlfcn.h>
#include <sys/mman.h>
#include <sys/resource.h>

// osmesa.h brings Mesa's <GL/gl.h> for its types; no GL function is called here (render loads them).
#include <GL/osmesa.h>

#include "image/render_size.h"
#include "render/gl_loader.h"

namespace qv {
namespace {

// What a picture needs beyond what the process holds: the colour buffer here, llvmpipe's colour and
// depth-stencil buffers and the image read back, 4 bytes a pixel each (VmPeak of a render grew by 15.1
// bytes a pixel from 64x64 to 8192x8192), and room for the frame's other allocations.
constexpr std::uint64_t kPictureBytesPerPixel = 16;
constexpr std::uint64_t kPictureHeadroomBytes = 64ull << 20;

// ", under the address-space limit of 1000 MiB (ulimit -v)" when there is one.
std::string address_limit_text() {
  struct rlimit limit {};
  if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return "";
  return " under the address-space limit of " + std::to_string(limit.rlim_cur >> 20) + " MiB (ulimit -v)";
}

// The picture's memory asked for before the driver is: a reservation of that much address space, given
// back at once. Mesa does not check its own allocations (at ulimit -v 1 GB an 8192x8192 picture crashed
// inside it); this refuses instead.
Expected<void> reserve_for_picture(int width, int height) {
  const std::uint64_t need =
      std::uint64_t(width) * std::uint64_t(height) * kPictureBytesPerPixel + kPictureHeadroomBytes;
  void* reserved = ::mmap(nullptr, std::size_t(need), PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (reserved != MAP_FAILED) {
    ::munmap(reserved, std::size_t(need));
    return {};
  }
  return fail(ErrorKind::bad_input, "out of memory: a " + std::to_string(width) + "x" + std::to_string(height) +
                                        " picture needs about " + std::to_string(need >> 20) + " MiB more" +
                                        address_limit_text() + " (" + std::strerror(errno) + ")");
}

// The OSMesa entry points, resolved once from the shared library.
struct OsmesaLibrary {
  using CreateContextAttribs = OSMesaContext (*)(const int*, OSMesaContext);
  using MakeCurrent = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
  using DestroyContext = void (*)(OSMesaContext);
  using GetProcAddress = OSMESAproc (*)(const char*);

  void* handle = nullptr;
  CreateContextAttribs create_context_attribs = nullptr;
  MakeCurrent make_current = nullptr;
  DestroyContext destroy_context = nullptr;
  GetProcAddress get_proc_address = nullptr;
  std::string error;         // no OSMesa here
  std::string memory_error;  // OSMesa is here but could not be mapped
};

const OsmesaLibrary& library() {
  static const OsmesaLibrary lib = [] {
    OsmesaLibrary l;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
      l.handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (l.handle) break;
    }
    if (!l.handle) {
      const std::string why = dlerror();
      // Only a library that is not there is a missing library; one that cannot be mapped (ulimit -v) is not.
      if (why.find("No such file") != std::string::npos)
        l.error = "headless rendering needs Mesa's OSMesa (libOSMesa.so.8, Debian package libosmesa6): " + why;
      else
        l.memory_error = "out of memory: libOSMesa could not be loaded" + address_limit_text() + " (" + why + ")";
      return l;
    }
    l.create_context_attribs =
        reinterpret_cast<OsmesaLibrary::CreateContextAttribs>(dlsym(l.handle, "OSMesaCreateContextAttribs"));
    l.make_current = reinterpret_cast<OsmesaLibrary::MakeCurrent>(dlsym(l.handle, "OSMesaMakeCurrent"));
    l.destroy_context = reinterpret_cast<OsmesaLibrary::DestroyContext>(dlsym(l.handle, "OSMesaDestroyContext"));
    l.get_proc_address = reinterpret_cast<OsmesaLibrary::GetProcAddress>(dlsym(l.handle, "OSMesaGetProcAddress"));
    if (!l.create_context_attribs || !l.make_current || !l.destroy_context || !l.get_proc_address)
      l.error = "libOSMesa lacks OSMesaCreateContextAttribs (Mesa 11.2 or newer is needed)";
    return l;
  }();
  return lib;
}

GlProc osmesa_proc(const char* name) { return library().get_proc_address(name); }

}  // namespace

Expected<std::unique_ptr<OsmesaContext>> OsmesaContext::create(int width, int height) {
  const OsmesaLibrary& lib = library();
  if (!lib.memory_error.empty()) return fail(ErrorKind::bad_input, lib.memory_error);
  if (!lib.error.empty()) return fail(ErrorKind::no_display, lib.error);
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  OSMesaContext context = lib.create_context_attribs(attributes, nullptr);
  if (!context) return fail(ErrorKind::no_display, "OSMesa could not create an OpenGL 3.3 core context");
  std::unique_ptr<OsmesaContext> result(new OsmesaContext());
  result->context_ = context;
  if (Expected<void> sized = result->resize(width, height); !sized) return fail(sized.error());
  if (Expected<void> loaded = load_gl_functions(osmesa_proc); !loaded) return fail(loaded.error());
  return result;
}

Expected<void> OsmesaContext::resize(int width, int height) {
  if (width <= 0 || height <= 0 || width > kMaxRenderSide || height > kMaxRenderSide) {
    const std::string side = std::to_string(kMaxRenderSide);
    return fail(ErrorKind::bad_input, "image size must be between 1x1 and " + side + "x" + side + ", got " +
                                          std::to_string(width) + "x" + std::to_string(height));
  }
  if (Expected<void> reserved = reserve_for_picture(width, height); !reserved) return reserved;
  // The context keeps drawing into the old buffer until MakeCurrent succeeds, so swap only then.
  std::unique_ptr<std::uint8_t[]> buffer(
      new (std::nothrow) std::uint8_t[static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4]);
  if (!buffer)
    return fail(ErrorKind::bad_input, "out of memory: no colour buffer for the picture" + address_limit_text());
  if (!library().make_current(static_cast<OSMesaContext>(context_), buffer.get(), GL_UNSIGNED_BYTE, width, height)) {
    return fail(ErrorKind::no_display,
                "OSMesaMakeCurrent failed for " + std::to_string(width) + "x" + std::to_string(height));
  }
  buffer_ = std::move(buffer);
  width_ = width;
  height_ = height;
  return {};
}

OsmesaContext::~OsmesaContext() {
  if (context_) library().destroy_context(static_cast<OSMesaContext>(context_));
}

}  // namespace qv
