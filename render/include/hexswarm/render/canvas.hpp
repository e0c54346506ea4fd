#pragma once
// An off-screen drawing surface: flat-coloured triangles, lines and text in pixel coordinates (origin at
// the top left), read back as RGBA rows top to bottom. The GL context behind it is OSMesa today; the
// interface is kept this small so that EGL surfaceless can replace it (OSMesa left upstream Mesa in 25.1).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hexswarm::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

struct Vec2 {
  float x = 0, y = 0;
};

class Canvas {
 public:
  virtual ~Canvas() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual void clear(Rgb colour) = 0;
  // Triangles as vertex triples, each vertex with its own colour.
  virtual void triangles(const std::vector<Vec2>& vertices, const std::vector<Rgb>& colours) = 0;
  // Line segments as vertex pairs.
  virtual void lines(const std::vector<Vec2>& vertices, const std::vector<Rgb>& colours, float width) = 0;
  // Text with its top-left corner at (x, y); `scale` 1 gives letters about 7 pixels high.
  virtual void text(float x, float y, const std::string& s, float scale, Rgb colour) = 0;
  // Everything drawn so far, width x height RGBA, the top row first.
  virtual void read(std::vector<std::uint8_t>& rgba) = 0;
};

// Throws std::runtime_error when no off-screen GL context can be made.
std::unique_ptr<Canvas> make_offscreen_canvas(int width, int height);

}  // namespace hexswarm::render
