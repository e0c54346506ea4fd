#pragma once
// Drawing the hex map, the robots, their radio links and a text overlay; and the recorder that turns
// the executor's frames into a PNG sequence.
#include <memory>
#include <string>

#include "hexswarm/api/frame.hpp"
#include "hexswarm/render/canvas.hpp"
#include "hexswarm/render/png.hpp"
#include "hexswarm/render/work_queue.hpp"

namespace hexswarm::render {

namespace palette {
inline constexpr Rgb background{20, 22, 28};
inline constexpr Rgb unknown{58, 62, 72};
inline constexpr Rgb exploring{230, 170, 40};
inline constexpr Rgb explored{60, 140, 90};
inline constexpr Rgb blocked{110, 80, 50};
inline constexpr Rgb reexploring{150, 70, 210};  // explored before, explored again by a robot that did not hear of it
inline constexpr Rgb rubble{150, 120, 90};
Rgb task(TaskState s);
Rgb group(int g);  // a robot type's colour, drawn as a ring round the robot when there are several
inline constexpr Rgb link{140, 200, 255};
inline constexpr Rgb text{235, 235, 235};
inline constexpr Rgb heading{150, 155, 170};  // a legend group's name, dimmer than its entries
inline constexpr Rgb failed{20, 20, 20};  // a black square, outlined, where a robot failed
inline constexpr Rgb failed_outline{200, 200, 200};
inline constexpr Rgb health{235, 75, 75};       // a buried civilian's hit points: a bar below its task's ring
inline constexpr Rgb health_lost{70, 30, 30};  // the bar's part its injury took
// A building's fire, a hexagon inside its cell: burning, put out with damage, burnt out.
inline constexpr Rgb burning{255, 90, 20};
inline constexpr Rgb put_out{90, 120, 170};
inline constexpr Rgb burnt_out{35, 30, 30};
Rgb robot(Activity a);
// A dot at the centre of a robot busy with a task, in its sub-task period's colour (none while exploring).
Rgb period(Period p);
}  // namespace palette

// Where cell centres land on a canvas: the camera frames the whole map below the overlay band.
class Layout {
 public:
  Layout(int canvas_width, int canvas_height, int map_width, int map_height);
  Vec2 centre(int col, int row) const;
  // A point given in cell radii from cell (0, 0)'s centre (the motion level's poses).
  Vec2 point(float x, float y) const;
  float cell_radius() const { return scale_; }  // pixels from a cell's centre to its corners

 private:
  float scale_;
  float x0_;
  float y0_;
};

inline constexpr int kOverlayHeight = 62;  // three lines: the status, then two of legend

void draw_frame(Canvas& canvas, const Frame& frame, const std::string& title, bool cell_ids = false);

// Frames are drawn on a thread of their own, which makes its off-screen canvas (a tenth of a second of
// shader compiling) while the run starts, and encoded on another (png.hpp): the run's thread only copies
// each frame's marks (drawing one at 1280 x 720 took it 4.8 ms, docs/benchmarks.md "Frames").
class PngFrameRecorder final : public FrameSink {
 public:
  PngFrameRecorder(const std::string& dir, int width, int height, std::string title, bool cell_ids = false);
  PngFrameRecorder(const PngFrameRecorder&) = delete;
  PngFrameRecorder& operator=(const PngFrameRecorder&) = delete;
  // Queues the frame; rethrows the first failure to draw or encode one (a canvas that cannot be made).
  void frame(const Frame& f) override;
  // Waits for the drawing and the encoder, writes DIR/frames.csv (each frame's number and time), and
  // returns how many frames were written.
  int finish();

 private:
  void draw(Frame& f);  // on the drawing thread

  std::string title_;
  bool cell_ids_;
  std::string dir_;
  std::string times_;  // frames.csv: each frame's time in grid steps (and seconds at the motion level)
  int queued_ = 0;     // frames handed over so far: the next one's number
  std::unique_ptr<Canvas> canvas_;  // made on the drawing thread, and used only there
  PngSequence sequence_;
  WorkQueue<Frame> drawing_;  // last: its thread uses the members above
};

}  // namespace hexswarm::render
