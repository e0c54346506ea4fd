#include "occupancy.hpp"

#include <stb_image.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

#include "hexswarm/core/files.hpp"
#include "hexswarm/io/imported_map.hpp"

namespace hexswarm::occupancy {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw ImportError(where + ": error: " + what);
}
std::string at_line(const std::string& path, int line) { return path + ":" + std::to_string(line); }

std::string read_bytes(const std::string& path) {
  try {
    return read_file(path);
  } catch (const FileError& e) {
    throw ImportError(e.what());
  }
}

void check_size(const std::string& path, long long width, long long height) {
  if (width < 1 || height < 1) fail(path, "the image has no pixels");
  if (width > kMaxSide || height > kMaxSide || width * height > kMaxPixels)
    fail(path, "the image is " + std::to_string(width) + " x " + std::to_string(height) + " pixels, more than the " +
                   std::to_string(kMaxSide) + " a side and " + std::to_string(kMaxPixels) +
                   " pixels in all that an import reads; scale it down first");
}

// A grey image: each pixel's value from 0 (black) to maxval (white), and its alpha (maxval where the image
// has none).
struct Grey {
  int width = 0, height = 0;
  int maxval = 255;
  std::vector<std::uint16_t> value;
  std::vector<std::uint16_t> alpha;
};

// Netpbm's grey format, P5 (binary) or P2 (text), as map_saver writes it. Read here rather than by
// stb_image, whose PNM reader (2.27, Debian 12's) neither handles P2 nor notices a raster cut short.
Grey read_pgm(const std::string& path, const std::string& bytes) {
  std::size_t i = 0;
  int line = 1;
  auto skip_space = [&] {
    while (i < bytes.size()) {
      const char c = bytes[i];
      if (c == '#') {
        while (i < bytes.size() && bytes[i] != '\n') ++i;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        line += c == '\n';
        ++i;
      } else {
        break;
      }
    }
  };
  auto number = [&](const char* what, long long lo, long long hi) {
    skip_space();
    const std::size_t from = i;
    while (i < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[i]))) ++i;
    std::string token = bytes.substr(from, i - from);
    if (token.empty() || token.size() > 9) {
      std::size_t end = from;
      while (end < bytes.size() && end < from + 12 && !std::isspace(static_cast<unsigned char>(bytes[end]))) ++end;
      const std::string found = bytes.substr(from, end - from);
      fail(at_line(path, line), std::string("expected the PGM header's ") + what + ", a whole number from " +
                                    std::to_string(lo) + " to " + std::to_string(hi) + ", found " +
                                    (found.empty() ? "the end of the file" : "\"" + found + "\""));
    }
    const long long v = std::stoll(token);
    if (v < lo || v > hi)
      fail(at_line(path, line), std::string("the PGM header's ") + what + " is " + token + ", not from " +
                                    std::to_string(lo) + " to " + std::to_string(hi));
    return v;
  };
  const std::string magic = bytes.substr(0, 2);
  if (magic != "P5" && magic != "P2")
    fail(at_line(path, 1), "not a PGM image: it starts \"" + magic + "\", where a PGM starts P5 (binary) or P2 (text)");
  i = 2;
  Grey g;
  const long long width = number("width", 1, 999999999), height = number("height", 1, 999999999);
  check_size(path, width, height);
  g.width = static_cast<int>(width), g.height = static_cast<int>(height);
  g.maxval = static_cast<int>(number("maximum value", 1, 65535));
  const std::size_t n = static_cast<std::size_t>(width * height);
  g.value.resize(n);
  g.alpha.assign(n, static_cast<std::uint16_t>(g.maxval));
  if (magic == "P2") {
    for (std::size_t k = 0; k < n; ++k) g.value[k] = static_cast<std::uint16_t>(number("pixel value", 0, g.maxval));
    return g;
  }
  ++i;  // the single whitespace character that ends the header
  const std::size_t per = g.maxval < 256 ? 1 : 2;
  if (i > bytes.size() || bytes.size() - i < n * per)
    fail(path, "the PGM image's data ends after " + std::to_string(i > bytes.size() ? 0 : (bytes.size() - i) / per) +
                   " of its " + std::to_string(width) + " x " + std::to_string(height) + " pixels");
  for (std::size_t k = 0; k < n; ++k) {
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + i + k * per);
    g.value[k] = static_cast<std::uint16_t>(per == 1 ? p[0] : (p[0] << 8) | p[1]);
    if (g.value[k] > g.maxval) fail(path, "a pixel of the PGM image exceeds its maximum value");
  }
  return g;
}

// Any other image stb_image reads (PNG above all), its colours averaged to a grey.
Grey read_stb(const std::string& path, const std::string& bytes) {
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()), &w, &h,
                             &channels))
    fail(path, std::string("not an image this import reads (PGM, PNG, BMP, JPEG): ") + stbi_failure_reason());
  check_size(path, w, h);
  const std::unique_ptr<stbi_uc, void (*)(void*)> data(
      stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()), &w, &h,
                            &channels, 0),
      stbi_image_free);
  if (!data) fail(path, std::string("the image cannot be decoded: ") + stbi_failure_reason());
  Grey g;
  g.width = w, g.height = h;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  g.value.resize(n);
  g.alpha.assign(n, 255);
  const int colours = channels >= 3 ? 3 : 1;
  for (std::size_t k = 0; k < n; ++k) {
    const stbi_uc* p = data.get() + k * channels;
    int sum = 0;
    for (int c = 0; c < colours; ++c) sum += p[c];
    g.value[k] = static_cast<std::uint16_t>((sum + colours / 2) / colours);
    if (channels == 2 || channels == 4) g.alpha[k] = p[channels - 1];
  }
  return g;
}

Grey read_grey(const std::string& path) {
  const std::string bytes = read_bytes(path);
  if (bytes.rfind("P5", 0) == 0 || bytes.rfind("P2", 0) == 0) return read_pgm(path, bytes);
  if (bytes.size() >= 2 && bytes[0] == 'P' && std::isdigit(static_cast<unsigned char>(bytes[1])))
    return read_pgm(path, bytes);  // another Netpbm format: read_pgm says which and why not
  return read_stb(path, bytes);
}

// What a MovingAI map's character holds; none for a character it does not use.
std::optional<Pixel> movingai_pixel(char c) {
  switch (c) {
    case '.':
    case 'G': return Pixel::Free;
    case '@':
    case 'O': return Pixel::Occupied;
    case 'T': return Pixel::Trees;
    case 'S': return Pixel::Swamp;
    case 'W': return Pixel::Water;
    default: return std::nullopt;
  }
}

// The raster takes the image's size, a pixel for each of its pixels.
void size_to(Raster& r, const Grey& g) {
  r.width = g.width, r.height = g.height;
  r.pixels.resize(g.value.size());
}

}  // namespace

Raster read_image(const std::string& path, double resolution) {
  const Grey g = read_grey(path);
  Raster r;
  r.resolution = resolution;
  size_to(r, g);
  // Dark is occupied: a pixel darker than mid-grey.
  for (std::size_t k = 0; k < g.value.size(); ++k)
    r.pixels[k] = 2 * g.value[k] < g.maxval ? Pixel::Occupied : Pixel::Free;
  r.files.push_back(path);
  return r;
}

Raster read_ros(const std::string& yaml_path) {
  const std::string text = read_bytes(yaml_path);
  // A YAML error (bad syntax, a key of the wrong shape) is named with its line wherever it is found.
  try {
    const YAML::Node doc = YAML::Load(text);
    if (!doc.IsMap()) fail(yaml_path, "not a ROS map file: expected keys image, resolution, origin, ...");
    auto where = [&](const YAML::Node& n) {
      return n.Mark().line >= 0 ? at_line(yaml_path, n.Mark().line + 1) : yaml_path;
    };
    auto need = [&](const char* key) {
      const YAML::Node n = doc[key];
      if (!n) fail(yaml_path, std::string("the ROS map file has no '") + key + "' key");
      return n;
    };
    auto real = [&](const YAML::Node& n, const char* key) {
      try {
        const double v = n.as<double>();
        if (std::isfinite(v)) return v;
      } catch (const YAML::Exception&) {
      }
      fail(where(n), std::string("'") + key + "' must be a number");
    };
    Raster r;
    const YAML::Node image = need("image");
    const YAML::Node resolution = need("resolution");
    r.resolution = real(resolution, "resolution");
    if (!(r.resolution > 0)) fail(where(resolution), "'resolution' must be a positive number of metres a pixel");
    if (const YAML::Node origin = doc["origin"]) {
      if (!origin.IsSequence() || origin.size() != 3) fail(where(origin), "'origin' must be [x, y, yaw]");
      r.origin_x = real(origin[0], "origin"), r.origin_y = real(origin[1], "origin");
      if (real(origin[2], "origin") != 0.0)
        r.notes.push_back("the origin's yaw is ignored, as map_server ignores it: the map is taken unrotated");
    } else {
      r.notes.push_back("no origin: the map's lower-left corner is taken as (0, 0) m");
    }
    const bool negate = doc["negate"] ? real(doc["negate"], "negate") != 0.0 : false;
    const double occupied = doc["occupied_thresh"] ? real(doc["occupied_thresh"], "occupied_thresh") : 0.65;
    const double free = doc["free_thresh"] ? real(doc["free_thresh"], "free_thresh") : 0.196;
    if (!(0 <= free && free < occupied && occupied <= 1))
      fail(where(doc["free_thresh"] ? doc["free_thresh"] : doc["occupied_thresh"]),
           "the thresholds must satisfy 0 <= free_thresh < occupied_thresh <= 1");
    std::string mode = "trinary";
    if (const YAML::Node m = doc["mode"]) {
      mode = m.as<std::string>();
      if (mode != "trinary" && mode != "scale" && mode != "raw")
        fail(where(m), "'mode' must be trinary, scale or raw, not '" + mode + "'");
    }
    for (const auto& kv : doc) {
      const std::string key = kv.first.as<std::string>();
      static const std::vector<std::string> known = {"image",           "resolution",  "origin", "negate",
                                                     "occupied_thresh", "free_thresh", "mode"};
      if (std::find(known.begin(), known.end(), key) == known.end())
        r.notes.push_back("key '" + key + "' of " + std::filesystem::path(yaml_path).filename().string() + " ignored");
    }
    const std::filesystem::path image_path =
        std::filesystem::path(yaml_path).parent_path() / std::filesystem::path(image.as<std::string>());
    if (!std::filesystem::exists(image_path))
      fail(where(image), "the map's image " + image_path.string() + " does not exist");
    const Grey g = read_grey(image_path.string());
    size_to(r, g);
    for (std::size_t k = 0; k < g.value.size(); ++k) {
      const std::uint16_t v = g.value[k];
      if (mode == "raw") {
        // The value is the occupancy itself, 0-100; anything above (255, ROS's -1) is unknown.
        r.pixels[k] = v > 100              ? Pixel::Unknown
                      : v > occupied * 100 ? Pixel::Occupied
                      : v < free * 100     ? Pixel::Free
                                           : Pixel::Unknown;
        continue;
      }
      // map_server's rule: the occupancy probability is how dark the pixel is (how light, negated).
      const double p = negate ? static_cast<double>(v) / g.maxval : static_cast<double>(g.maxval - v) / g.maxval;
      if (mode == "scale" && g.alpha[k] == 0)
        r.pixels[k] = Pixel::Unknown;
      else
        r.pixels[k] = p > occupied ? Pixel::Occupied : p < free ? Pixel::Free : Pixel::Unknown;
    }
    r.files = {yaml_path, image_path.string()};
    return r;
  } catch (const YAML::Exception& e) {
    fail(at_line(yaml_path, e.mark.line + 1), e.msg);
  }
}

Raster read_movingai(const std::string& path, double resolution) {
  const std::string text = read_bytes(path);
  std::istringstream in(text);
  std::string line;
  int number = 0;
  long long width = -1, height = -1;
  auto next = [&]() -> bool {
    if (!std::getline(in, line)) return false;
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  // The header: "type octile", "height H", "width W" in any order, then "map".
  for (;;) {
    if (!next()) fail(path, "the MovingAI map ends before its 'map' line");
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "map") break;
    if (key == "type") {
      std::string type;
      words >> type;
      if (type != "octile") fail(at_line(path, number), "type '" + type + "': only 'type octile' maps are read");
    } else if (key == "height" || key == "width") {
      long long v = -1;
      if (!(words >> v) || v < 1) fail(at_line(path, number), "'" + key + "' must be a positive whole number");
      (key == "height" ? height : width) = v;
    } else {
      fail(at_line(path, number), "expected 'type octile', 'height H', 'width W' or 'map', found \"" + line + "\"");
    }
  }
  if (width < 0 || height < 0)
    fail(at_line(path, number), "the header gives no " + std::string(width < 0 ? "width" : "height"));
  check_size(path, width, height);
  Raster r;
  r.width = static_cast<int>(width), r.height = static_cast<int>(height);
  r.resolution = resolution;
  r.pixels.reserve(static_cast<std::size_t>(width * height));
  for (int row = 0; row < height; ++row) {
    if (!next())
      fail(at_line(path, number), "the map has " + std::to_string(row) + " rows, its header " + std::to_string(height));
    if (static_cast<long long>(line.size()) != width)
      fail(at_line(path, number), "a row of " + std::to_string(line.size()) +
                                      " characters, where the header gives a width of " + std::to_string(width));
    for (std::size_t col = 0; col < line.size(); ++col) {
      const std::optional<Pixel> p = movingai_pixel(line[col]);
      if (!p)
        fail(at_line(path, number), "column " + std::to_string(col + 1) + ": '" + std::string(1, line[col]) +
                                        "' is not a MovingAI terrain character (. G @ O T S W)");
      r.pixels.push_back(*p);
    }
  }
  r.files.push_back(path);
  return r;
}

ScenStart read_scen_first_start(const std::string& path) {
  std::istringstream in(read_bytes(path));
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.rfind("version", 0) == 0) continue;
    // bucket, map, map width, map height, start x, start y, goal x, goal y, optimal length
    std::istringstream fields(line);
    long long bucket = 0, w = 0, h = 0, x = -1, y = -1;
    ScenStart s;
    if (!(fields >> bucket >> s.map >> w >> h >> x >> y) || x < 0 || y < 0 || x >= w || y >= h)
      fail(at_line(path, number),
           "expected 'bucket map width height start-x start-y goal-x goal-y length', found \"" + line + "\"");
    s.col = static_cast<int>(x), s.row = static_cast<int>(y);
    return s;
  }
  fail(path, "the scenario file holds no start");
}

}  // namespace hexswarm::occupancy
