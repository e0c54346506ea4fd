// Canvas on OSMesa with the compatibility profile: client-side vertex arrays, no shaders to compile.
//
// libOSMesa is loaded with dlopen when the first canvas is made, not linked: it pulls in LLVM, whose
// loading and static initialisation cost 62 ms at every start of the program (an empty program linked
// with -lOSMesa starts in 66 ms, without it in 4 ms), and most starts draw nothing (a sweep's jobs,
// `hexswarm keys`). The functions below are the only ones used.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <stb/stb_easy_font.h>

#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

#include "hexswarm/render/canvas.hpp"

namespace hexswarm::render {
namespace {

struct OsMesa {
  decltype(&::OSMesaCreateContextAttribs) CreateContextAttribs;
  decltype(&::OSMesaMakeCurrent) MakeCurrent;
  decltype(&::OSMesaDestroyContext) DestroyContext;
  decltype(&::glViewport) Viewport;
  decltype(&::glMatrixMode) MatrixMode;
  decltype(&::glLoadIdentity) LoadIdentity;
  decltype(&::glOrtho) Ortho;
  decltype(&::glDisable) Disable;
  decltype(&::glEnableClientState) EnableClientState;
  decltype(&::glDisableClientState) DisableClientState;
  decltype(&::glClearColor) ClearColor;
  decltype(&::glClear) Clear;
  decltype(&::glLineWidth) LineWidth;
  decltype(&::glFinish) Finish;
  decltype(&::glVertexPointer) VertexPointer;
  decltype(&::glColorPointer) ColorPointer;
  decltype(&::glDrawArrays) DrawArrays;
};

// The library, loaded once for the process (it stays loaded: canvases come and go).
const OsMesa& osmesa() {
  static OsMesa gl;
  static std::once_flag once;
  static std::string error;
  std::call_once(once, [] {
    void* lib = dlopen(HEXSWARM_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
      error = std::string("cannot load ") + HEXSWARM_OSMESA_LIBRARY + " (apt-get install libosmesa6): " + dlerror();
      return;
    }
    auto get = [&](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(lib, name));
      if (!fn && error.empty()) error = std::string(HEXSWARM_OSMESA_LIBRARY) + " has no " + name;
    };
    get(gl.CreateContextAttribs, "OSMesaCreateContextAttribs");
    get(gl.MakeCurrent, "OSMesaMakeCurrent");
    get(gl.DestroyContext, "OSMesaDestroyContext");
    get(gl.Viewport, "glViewport");
    get(gl.MatrixMode, "glMatrixMode");
    get(gl.LoadIdentity, "glLoadIdentity");
    get(gl.Ortho, "glOrtho");
    get(gl.Disable, "glDisable");
    get(gl.EnableClientState, "glEnableClientState");
    get(gl.DisableClientState, "glDisableClientState");
    get(gl.ClearColor, "glClearColor");
    get(gl.Clear, "glClear");
    get(gl.LineWidth, "glLineWidth");
    get(gl.Finish, "glFinish");
    get(gl.VertexPointer, "glVertexPointer");
    get(gl.ColorPointer, "glColorPointer");
    get(gl.DrawArrays, "glDrawArrays");
  });
  if (!error.empty()) throw std::runtime_error(error);
  return gl;
}

class OsMesaCanvas final : public Canvas {
 public:
  OsMesaCanvas(int width, int height)
      : gl_(osmesa()), width_(width), height_(height), buffer_(static_cast<std::size_t>(width) * height * 4) {
    const int attributes[] = {
        OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    context_ = gl_.CreateContextAttribs(attributes, nullptr);
    if (!context_) throw std::runtime_error("cannot create an OSMesa context");
    if (!gl_.MakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      gl_.DestroyContext(context_);
      throw std::runtime_error("cannot make the OSMesa context current");
    }
    gl_.Viewport(0, 0, width, height);
    gl_.MatrixMode(GL_PROJECTION);
    gl_.LoadIdentity();
    gl_.Ortho(0, width, height, 0, -1, 1);  // pixel coordinates, y down
    gl_.MatrixMode(GL_MODELVIEW);
    gl_.LoadIdentity();
    gl_.Disable(GL_DEPTH_TEST);
    gl_.EnableClientState(GL_VERTEX_ARRAY);
  }
  ~OsMesaCanvas() override { gl_.DestroyContext(context_); }
  OsMesaCanvas(const OsMesaCanvas&) = delete;
  OsMesaCanvas& operator=(const OsMesaCanvas&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }

  void clear(Rgb c) override {
    gl_.ClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f);
    gl_.Clear(GL_COLOR_BUFFER_BIT);
  }

  void triangles(const std::vector<Vec2>& v, const std::vector<Rgb>& c) override { draw(GL_TRIANGLES, v, c); }

  void lines(const std::vector<Vec2>& v, const std::vector<Rgb>& c, float width) override {
    gl_.LineWidth(width);
    draw(GL_LINES, v, c);
  }

  void text(float x, float y, const std::string& s, float scale, Rgb colour) override {
    // stb_easy_font emits quads of 4 vertices of 16 bytes (x, y, z, colour); about 270 bytes a letter.
    std::vector<char> quads(s.size() * 300 + 300);
    const int n =
        stb_easy_font_print(0, 0, const_cast<char*>(s.c_str()), nullptr, quads.data(), static_cast<int>(quads.size()));
    std::vector<Vec2> v;
    std::vector<Rgb> cs;
    for (int q = 0; q < n; ++q) {
      Vec2 corner[4];
      for (int k = 0; k < 4; ++k) {
        float xy[2];
        std::memcpy(xy, quads.data() + (q * 4 + k) * 16, sizeof xy);
        corner[k] = {x + xy[0] * scale, y + xy[1] * scale};
      }
      for (int k : {0, 1, 2, 0, 2, 3}) {
        v.push_back(corner[k]);
        cs.push_back(colour);
      }
    }
    triangles(v, cs);
  }

  void read(std::vector<std::uint8_t>& rgba) override {
    gl_.Finish();
    rgba.resize(buffer_.size());
    // GL rows run bottom-up; ours top-down.
    const std::size_t row = static_cast<std::size_t>(width_) * 4;
    for (int y = 0; y < height_; ++y) std::memcpy(rgba.data() + row * y, buffer_.data() + row * (height_ - 1 - y), row);
  }

 private:
  void draw(GLenum mode, const std::vector<Vec2>& v, const std::vector<Rgb>& c) {
    if (v.empty()) return;
    gl_.EnableClientState(GL_COLOR_ARRAY);
    gl_.VertexPointer(2, GL_FLOAT, sizeof(Vec2), v.data());
    gl_.ColorPointer(3, GL_UNSIGNED_BYTE, sizeof(Rgb), c.data());
    gl_.DrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
    gl_.DisableClientState(GL_COLOR_ARRAY);
  }

  const OsMesa& gl_;
  int width_;
  int height_;
  std::vector<std::uint8_t> buffer_;
  OSMesaContext context_ = nullptr;
};

}  // namespace

std::unique_ptr<Canvas> make_offscreen_canvas(int width, int height) {
  return std::make_unique<OsMesaCanvas>(width, height);
}

}  // namespace hexswarm::render
