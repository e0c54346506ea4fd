// Frames per second at 1280 x 720, PNG encoding included: the recorder draws a frame while the worker
// thread encodes the previous one. Maps of the paper's size (400 cells) and of large.yaml's (10,000).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "hexswarm/render/scene.hpp"

namespace hs = hexswarm;

namespace {

hs::Frame frame_of(int width, int height, int robots) {
  hs::Frame f;
  f.width = width;
  f.height = height;
  f.cells.resize(static_cast<std::size_t>(width) * height);
  for (std::size_t c = 0; c < f.cells.size(); ++c) f.cells[c] = static_cast<hs::CellState>(c % 3);
  for (int r = 0; r < robots; ++r) {
    f.robots.push_back({r * 7 % (width * height), hs::Activity::Moving});
    if (r > 0) f.links.emplace_back(r - 1, r);
  }
  return f;
}

void FramesToPng(benchmark::State& state) {
  const hs::Frame f =
      frame_of(static_cast<int>(state.range(0)), static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const auto dir = std::filesystem::temp_directory_path() / "hexswarm_bench_frames";
  std::filesystem::create_directories(dir);
  hs::render::PngFrameRecorder recorder(dir.string(), 1280, 720, "bench");
  for (auto _ : state) recorder.frame(f);
  recorder.finish();  // the last frames' encoding counts too
  state.SetItemsProcessed(state.iterations());
  std::filesystem::remove_all(dir);
}
BENCHMARK(FramesToPng)->Args({20, 10})->Args({100, 100})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);

}  // namespace

BENCHMARK_MAIN();
