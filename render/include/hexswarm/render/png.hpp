#pragma once
// PNG files (RGB) from RGBA rows. Encoding is the slow part of producing frames (measured on a 2-core VM:
// libpng at level 1 without filtering about 4.5 ms at 1280 x 720, stb 17-43 ms), so a sequence is
// encoded on a worker thread while the next frame is drawn.
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "hexswarm/render/work_queue.hpp"

namespace hexswarm::render {

// The PNG file's bytes.
std::string encode_png(const std::vector<std::uint8_t>& rgba, int width, int height);
// Written whole or not at all (core/files.hpp). Throws std::runtime_error naming the file when it
// cannot be written.
void write_png(const std::string& path, const std::vector<std::uint8_t>& rgba, int width, int height);

class PngSequence {
 public:
  // Writes DIR/frame_NNNNNN.png, NNNNNN counting from 0. At most `queue` frames wait for the encoder.
  explicit PngSequence(std::string dir, std::size_t queue = 4);

  // A buffer for the next frame's pixels: one the encoder is done with, of the last frame's size, when
  // there is one. Frames are megabytes; a fresh allocation each would be paid in page faults.
  std::vector<std::uint8_t> buffer();
  void push(std::vector<std::uint8_t> rgba, int width, int height);
  // Waits for every queued frame; rethrows the first encoding failure.
  void finish() { encoder_.finish(); }
  int written() const { return next_; }

 private:
  struct Job {
    int index = 0;
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
  };
  void write(Job& job);

  std::string dir_;
  int next_ = 0;
  std::mutex spare_lock_;
  std::vector<std::vector<std::uint8_t>> spare_;  // buffers encoded and free again
  WorkQueue<Job> encoder_;                        // last: its thread uses the members above
};

}  // namespace hexswarm::render
