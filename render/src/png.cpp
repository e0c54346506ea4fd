#include "hexswarm/render/png.hpp"

#include <png.h>

#include <cstdio>
#include <stdexcept>

#include "hexswarm/core/files.hpp"

namespace hexswarm::render {

namespace {

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}

}  // namespace

std::string encode_png(const std::vector<std::uint8_t>& rgba, int width, int height) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("cannot encode a PNG image");
  }
  png_set_write_fn(png, &out, append_bytes, nullptr);
  // Fast settings: frames are many and big; their size matters less than the time to write them.
  png_set_compression_level(png, 1);
  png_set_filter(png, 0, PNG_FILTER_NONE);
  // Written as RGB: every canvas is opaque, and a quarter less to compress is a fifth less time.
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER);  // the rows given hold a fourth byte a pixel, dropped
  for (int y = 0; y < height; ++y)
    png_write_row(png, const_cast<png_bytep>(rgba.data() + static_cast<std::size_t>(y) * width * 4));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

void write_png(const std::string& path, const std::vector<std::uint8_t>& rgba, int width, int height) {
  write_file_atomically(path, encode_png(rgba, width, height));
}

PngSequence::PngSequence(std::string dir, std::size_t queue)
    : dir_(std::move(dir)), encoder_(queue, [this](Job& job) { write(job); }) {}

std::vector<std::uint8_t> PngSequence::buffer() {
  std::lock_guard<std::mutex> g(spare_lock_);
  if (spare_.empty()) return {};
  std::vector<std::uint8_t> b = std::move(spare_.back());
  spare_.pop_back();
  return b;
}

void PngSequence::push(std::vector<std::uint8_t> rgba, int width, int height) {
  encoder_.push({next_++, width, height, std::move(rgba)});
}

void PngSequence::write(Job& job) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%06d.png", job.index);
  write_png(dir_ + name, job.rgba, job.width, job.height);
  std::lock_guard<std::mutex> g(spare_lock_);
  spare_.push_back(std::move(job.rgba));
}

}  // namespace hexswarm::render
