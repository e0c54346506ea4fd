// Canvas on OSMesa with the compatibility profile: client-side vertex arrays, no shaders to compile.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stb/stb_easy_font.h>

#include <cstring>
#include <stdexcept>

#include "hexswarm/render/canvas.hpp"

namespace hexswarm::render {
namespace {

class OsMesaCanvas final : public Canvas {
 public:
  OsMesaCanvas(int width, int height)
      : width_(width), height_(height), buffer_(static_cast<std::size_t>(width) * height * 4) {
    const int attributes[] = {
        OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_) throw std::runtime_error("cannot create an OSMesa context");
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      OSMesaDestroyContext(context_);
      throw std::runtime_error("cannot make the OSMesa context current");
    }
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, width, height, 0, -1, 1);  // pixel coordinates, y down
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glEnableClientState(GL_VERTEX_ARRAY);
  }
  ~OsMesaCanvas() override { OSMesaDestroyContext(context_); }
  OsMesaCanvas(const OsMesaCanvas&) = delete;
  OsMesaCanvas& operator=(const OsMesaCanvas&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }

  void clear(Rgb c) override {
    glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }

  void triangles(const std::vector<Vec2>& v, const std::vector<Rgb>& c) override { draw(GL_TRIANGLES, v, c); }

  void lines(const std::vector<Vec2>& v, const std::vector<Rgb>& c, float width) override {
    glLineWidth(width);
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
    glFinish();
    rgba.resize(buffer_.size());
    // GL rows run bottom-up; ours top-down.
    const std::size_t row = static_cast<std::size_t>(width_) * 4;
    for (int y = 0; y < height_; ++y) std::memcpy(rgba.data() + row * y, buffer_.data() + row * (height_ - 1 - y), row);
  }

 private:
  void draw(GLenum mode, const std::vector<Vec2>& v, const std::vector<Rgb>& c) {
    if (v.empty()) return;
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, sizeof(Vec2), v.data());
    glColorPointer(3, GL_UNSIGNED_BYTE, sizeof(Rgb), c.data());
    glDrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
    glDisableClientState(GL_COLOR_ARRAY);
  }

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
