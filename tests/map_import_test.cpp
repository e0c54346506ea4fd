// Importing maps as robotics keeps them: ROS occupancy grids, MovingAI maps and images. Hand-made maps
// check the rules (a gap a robot's body passes or not, origin, resolution and negate honoured, MovingAI's
// terrain classes), the shipped real maps load and run, and every bad input is named with its file and
// line, exits 2 and writes nothing.
#include <gtest/gtest.h>
#include <stb_image_write.h>

#include <cmath>
#include <functional>

#include "helpers.hpp"
#include "hexswarm/io/map_import.hpp"

namespace fs = std::filesystem;

namespace hexswarm {
namespace {

using testing::hexswarm_cli;
using testing::scratch;
using testing::scratch_file;
using testing::slurp;

const std::string kMaps = std::string(HEXSWARM_SOURCE_DIR) + "/scenarios/maps/";

// A binary PGM of w x h pixels, value(col, row) each, row 0 the top.
fs::path write_pgm(const std::string& name, int w, int h, const std::function<int(int, int)>& value) {
  std::string bytes = "P5\n# made by the test\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col) bytes += static_cast<char>(value(col, row));
  return scratch_file(name, bytes);
}

// A ROS map file beside `image`, a scratch file written before.
fs::path write_ros(const std::string& name, const fs::path& image, double resolution, double ox, double oy,
                   int negate = 0) {
  std::ostringstream os;
  os << "image: " << image.filename().string() << "\nresolution: " << resolution << "\norigin: [" << ox << ", " << oy
     << ", 0.0]\nnegate: " << negate << "\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return scratch_file(name, os.str());
}

constexpr int kFree = 254, kOccupied = 0;

std::string import_error(const std::string& path, MapOptions o = {}) {
  try {
    import_map(path, o);
  } catch (const ImportError& e) {
    return e.what();
  }
  return "no error";
}

bool has_note(const MapImport& m, const std::string& part) {
  for (const std::string& n : m.notes)
    if (n.find(part) != std::string::npos) return true;
  return false;
}

// Options for a hand-made map of a few cells: a team of one.
MapOptions one_robot() {
  MapOptions o;
  o.robots = 1;
  return o;
}

char at(const MapImport& m, int col, int row) { return m.rows[static_cast<std::size_t>(row)][static_cast<std::size_t>(col)]; }

// Two rooms, 2 m and 2.95 m wide and 3 m deep (5 cm pixels), a one-pixel wall between them at x = 2.00-2.05 m
// with a gap centred on y = 2.5 m, the height of row 0's centres; at 1 m cells, row 0's cells 1 and 2 stand
// at x = 1.5 and 2.5 m, their lane through the gap. The bodies at 1 m cells are 0.115 m plus a 0.029 m margin
// (a fifth and a twentieth of the 0.577 m cell radius): the lane needs 0.144 m clear either side. A gap of
// six pixels leaves 0.15 m and joins the rooms; four leave 0.10 m and part them, the smaller room dropped.
TEST(MapImport, AGapJoinsTwoRoomsExactlyWhenABodyFitsThroughIt) {
  for (const int gap : {6, 4}) {
    const std::string name = "gap" + std::to_string(gap);
    const fs::path pgm = write_pgm(name + ".pgm", 100, 60, [gap](int col, int row) {
      const bool in_gap = row >= 10 - gap / 2 && row <= 9 + gap / 2;
      return col == 40 && !in_gap ? kOccupied : kFree;
    });
    const fs::path yaml = write_ros(name + ".yaml", pgm, 0.05, 0, 0);
    MapOptions o = one_robot();
    o.cell = 1.0;
    const MapImport m = import_map(yaml.string(), o);
    ASSERT_EQ(m.width, 5);
    ASSERT_EQ(m.height, 3);
    if (gap == 6) {
      EXPECT_EQ(at(m, 1, 0), '.') << name;
      EXPECT_EQ(at(m, 2, 0), '.') << name;
      EXPECT_EQ(m.dropped_cells, 0) << name;
    } else {
      EXPECT_TRUE(has_note(m, "dropped 1 part cut off from the largest")) << name;
      EXPECT_GT(m.dropped_cells, 0) << name;
      EXPECT_TRUE(at(m, 1, 0) == '#' || at(m, 2, 0) == '#') << name;
    }
  }
}

// A free 4 x 4 m map whose origin (its lower-left corner) is at (-1, -3) m: the map's origin, (0, 0), lies
// 1 m east and 1 m south of cell (0, 0)'s centre (half a cell in from the north-west corner at (-1, 1)),
// nearest to cell (0, 1)'s centre, which a row shifts half a cell east and 0.87 m south. With the origin
// at (-2, -3) the same point is a cell further east. At 0.1 m a pixel the same image is 8 m wide.
TEST(MapImport, TheMapsOriginAndResolutionAreHonoured) {
  const fs::path open = write_pgm("open.pgm", 80, 80, [](int, int) { return kFree; });
  const fs::path wide = write_pgm("open_wide.pgm", 100, 80, [](int, int) { return kFree; });
  MapOptions o;
  o.start = MapStart::Origin;
  o.robots = 1;
  const MapImport a = import_map(write_ros("origin_a.yaml", open, 0.05, -1, -3).string(), o);
  EXPECT_EQ(a.width, 4);
  ASSERT_EQ(a.groups.size(), 1U);
  ASSERT_EQ(a.groups[0].start.size(), 1U);
  EXPECT_EQ(a.groups[0].start[0], (Offset{0, 1}));
  const MapImport b = import_map(write_ros("origin_b.yaml", wide, 0.05, -2, -3).string(), o);
  EXPECT_EQ(b.groups[0].start[0], (Offset{1, 1}));
  o.start = MapStart::Corner;
  const MapImport coarse = import_map(write_ros("coarse.yaml", open, 0.1, 0, 0).string(), o);
  EXPECT_EQ(coarse.width, 8);
  EXPECT_EQ(coarse.height, 9);  // rows 0.87 m apart from 0.5 m in: the last centre at 7.43 m of 8
}

// The east half of a 4 x 4 m image is black. As map_server reads it, black is occupied; negated, white is.
TEST(MapImport, NegateSwapsWhatIsOccupied) {
  const fs::path half = write_pgm("half.pgm", 80, 80, [](int col, int) { return col >= 40 ? kOccupied : kFree; });
  for (const int negate : {0, 1}) {
    const MapImport m = import_map(write_ros("half" + std::to_string(negate) + ".yaml", half, 0.05, 0, 0, negate).string(), one_robot());
    int west = 0, east = 0;
    for (int row = 0; row < m.height; ++row)
      for (int col = 0; col < m.width; ++col)
        if (at(m, col, row) == '.') ++(col + (row & 1) * 0.5 < 1.5 ? west : east);
    if (negate == 0) {
      EXPECT_GT(west, 0);
      EXPECT_EQ(east, 0);
    } else {
      EXPECT_EQ(west, 0);
      EXPECT_GT(east, 0);
    }
  }
}

// An image is read the same whatever it is stored as: the half-black image as a PNG gives the PGM's cells.
TEST(MapImport, APngIsReadAsThePgmOfTheSamePixels) {
  std::vector<unsigned char> pixels(80 * 80);
  for (int row = 0; row < 80; ++row)
    for (int col = 0; col < 80; ++col) pixels[static_cast<std::size_t>(row * 80 + col)] = col >= 40 ? kOccupied : kFree;
  const fs::path png = scratch("half.png");
  ASSERT_NE(stbi_write_png(png.c_str(), 80, 80, 1, pixels.data(), 80), 0);
  const fs::path pgm = write_pgm("half_too.pgm", 80, 80, [](int col, int) { return col >= 40 ? kOccupied : kFree; });
  MapOptions o = one_robot();
  o.resolution = 0.05;
  const MapImport a = import_map(png.string(), o), b = import_map(pgm.string(), o);
  EXPECT_EQ(a.rows, b.rows);
  EXPECT_GT(a.free_cells, 0);
  EXPECT_GT(a.blocked_cells, 0);
}

// ROS's unknown pixels (205) block by default; taken as rubble they are free ground, and a cell mostly
// unknown gets a rubble piece at the motion level.
TEST(MapImport, UnknownGroundIsBlockedOrRubbleAsAsked) {
  const fs::path pgm = write_pgm("unknown.pgm", 80, 80, [](int col, int) { return col >= 40 ? 205 : kFree; });
  const fs::path yaml = write_ros("unknown.yaml", pgm, 0.05, 0, 0);
  const MapImport blocked = import_map(yaml.string(), one_robot());
  EXPECT_TRUE(blocked.rubble.empty());
  MapOptions o = one_robot();
  o.unknown = UnknownAs::Rubble;
  const MapImport rubble = import_map(yaml.string(), o);
  EXPECT_GT(rubble.free_cells, blocked.free_cells);
  ASSERT_FALSE(rubble.rubble.empty());
  for (const Offset& c : rubble.rubble) EXPECT_GE(c.col + (c.row & 1) * 0.5, 1.5) << c.col << "," << c.row;  // east half
}

// A MovingAI scenario file's first start places the team about that pixel: of 3 m cells on a 1 m-a-character
// map, cell (1, 1) holds pixel (5, 4).
TEST(MapImport, AMovingAiScenarioFilesFirstStartPlacesTheTeam) {
  std::string text = "type octile\nheight 12\nwidth 12\nmap\n";
  for (int row = 0; row < 12; ++row) text += std::string(12, '.') + "\n";
  const fs::path map = scratch_file("open12.map", text);
  const fs::path scen = scratch_file("open12.map.scen", "version 1\n0\topen12.map\t12\t12\t5\t4\t9\t9\t6.4\n"
                                                 "0\topen12.map\t12\t12\t0\t0\t1\t1\t1.41\n");
  MapOptions o;
  o.cell = 3.0;
  o.robots = 1;
  o.start = MapStart::Scen;
  o.scen = scen.string();
  const MapImport m = import_map(map.string(), o);
  ASSERT_EQ(m.groups.size(), 1U);
  ASSERT_EQ(m.groups[0].start.size(), 1U);
  // Pixel (5, 4)'s centre is (5.5, 7.5) m; cell (1, 1)'s is 1.5 m in from the north-west corner, a cell and
  // a half east (an odd row) and a row (2.6 m) south: (6.0, 7.9) m, 0.64 m away; (0, 1)'s, 3 m west, is 2.5.
  EXPECT_EQ(m.groups[0].start[0], (Offset{1, 1}));
  EXPECT_EQ(import_error(map.string(), [&] {
              MapOptions bad = o;
              bad.scen = scratch_file("bad.scen", "version 1\n0 open12.map 12 12 40 4 9 9 7\n").string();
              return bad;
            }()),
            scratch("bad.scen").string() + ":2: error: expected 'bucket map width height start-x start-y goal-x goal-y "
                                           "length', found \"0 open12.map 12 12 40 4 9 9 7\"");
}

// MovingAI's swamp is passable in its benchmarks and trees are not; --slow-terrain slow makes both slow
// cells (explore times slow_factor times the free cells'), blocked blocks both.
TEST(MapImport, MovingAiTerrainClassesAreSlowOrBlockedAsAsked) {
  auto map_of = [](char lower) {
    std::string text = "type octile\nheight 8\nwidth 12\nmap\n";
    for (int row = 0; row < 8; ++row) text += std::string(12, row < 4 ? '.' : lower) + "\n";
    return text;
  };
  const std::string swamp = scratch_file("swamp.map", map_of('S')).string(), trees = scratch_file("trees.map", map_of('T')).string();
  auto symbols = [](const MapImport& m) {
    std::string seen;
    for (const std::string& row : m.rows)
      for (char c : row)
        if (seen.find(c) == std::string::npos) seen += c;
    std::sort(seen.begin(), seen.end());
    return seen;
  };
  MapOptions o;
  o.cell = 2.0;
  o.robots = 1;
  const MapImport s = import_map(swamp, o);
  EXPECT_EQ(symbols(s), "#.s");
  const auto slow = std::find_if(s.legend.begin(), s.legend.end(), [](const TerrainClass& t) { return t.symbol == 's'; });
  ASSERT_NE(slow, s.legend.end());
  EXPECT_EQ(slow->min, 2);
  EXPECT_EQ(slow->max, 60);
  EXPECT_EQ(symbols(import_map(trees, o)), "#.");
  o.slow = SlowTerrain::Slow;
  EXPECT_EQ(symbols(import_map(trees, o)), "#.t");
  o.slow = SlowTerrain::Blocked;
  const MapImport blocked = import_map(swamp, o);
  EXPECT_EQ(symbols(blocked), "#.");
  EXPECT_LT(blocked.free_cells, s.free_cells);
}

// The shipped maps are what the importer makes of them (scenarios/maps/convert.sh), and their cells
// cover about the free ground: the TurtleBot3 world's 7,939 free pixels are 19.8 m^2, its arena less the
// ground within a body of a wall, a pillar or the unknown.
TEST(MapImport, TheShippedRealMapsCoverTheirFreeGround) {
  MapOptions o;
  o.cell = 0.4;
  o.clip = MapWindow{-3, -2.7, 2.75, 2.65};
  o.start = MapStart::Origin;
  const MapImport tb = import_map(kMaps + "turtlebot3_world/map.yaml", o);
  EXPECT_EQ(tb.name, "turtlebot3_world");
  const double hexagon = 0.4 * 0.4 * std::sqrt(3.0) / 2;
  EXPECT_GT(tb.free_cells * hexagon, 0.6 * 19.8);
  EXPECT_LT(tb.free_cells * hexagon, 19.8);
  EXPECT_EQ(tb.dropped_cells, 0);
  EXPECT_FALSE(tb.obstacles.empty());  // the pillars' and walls' pixels inside passable cells
  MapOptions f;
  f.cell = 1.5;
  const MapImport floor = import_map(kMaps + "csc2f/CSC2F.map", f);
  const double floor_hexagon = 1.5 * 1.5 * std::sqrt(3.0) / 2;
  EXPECT_GT(floor.free_cells * floor_hexagon, 0.5 * 6392);  // its 6,392 free characters of 1 m^2
  EXPECT_LT(floor.free_cells * floor_hexagon, 6392);
}

TEST(MapImport, ShippedMapsCompleteWithEveryStrategyAtBothLevels) {
  for (const char* name : {"maps/turtlebot3_world.yaml", "maps/csc2f.yaml"}) {
    for (const auto& strategy : testing::components().strategy_names()) {
      const Scenario s = testing::shipped(name);
      const RunResult r = testing::run(s, strategy);
      EXPECT_TRUE(r.completed) << name << " " << strategy << ": " << r.status;
      EXPECT_EQ(r.cells_explored, r.cells_total) << name << " " << strategy;
    }
  }
  // The motion level on the TurtleBot3 world: the arena's pillars and walls inside cells as boxes, no contact.
  const Scenario s = testing::shipped("maps/turtlebot3_world.yaml");
  const RunResult r = testing::run_motion(s, s.strategy);
  ASSERT_TRUE(r.motion.has_value());
  EXPECT_TRUE(r.completed) << r.status;
  EXPECT_EQ(r.motion->fault_count, 0u) << (r.motion->faults.empty() ? "" : r.motion->faults.front());
  EXPECT_GT(r.motion->min_clearance, 0.0);
}

TEST(MapImport, BadInputsAreNamedWithTheirFileAndLine) {
  const std::string no_res = scratch_file("nores.yaml", "image: open.pgm\norigin: [0, 0, 0]\n").string();
  EXPECT_EQ(import_error(no_res), no_res + ": error: the ROS map file has no 'resolution' key");
  const std::string missing = scratch_file("missing.yaml", "resolution: 0.05\nimage: missing.pgm\n").string();
  EXPECT_EQ(import_error(missing).rfind(missing + ":2: error: the map's image ", 0), 0U) << import_error(missing);
  const std::string header = scratch_file("header.pgm", "P5\n80 x\n255\n").string();
  MapOptions image;
  image.resolution = 0.05;
  EXPECT_EQ(import_error(header, image),
            header + ":2: error: expected the PGM header's height, a whole number from 1 to 999999999, found \"x\"");
  const std::string wrong = scratch_file("wrong.pgm", "P6\n80 80\n255\n").string();
  EXPECT_EQ(import_error(wrong, image).rfind(wrong + ":1: error: not a PGM image", 0), 0U) << import_error(wrong, image);
  const std::string cut = scratch_file("cut.pgm", "P5\n80 80\n255\n" + std::string(100, '\xfe')).string();
  EXPECT_EQ(import_error(cut, image), cut + ": error: the PGM image's data ends after 100 of its 80 x 80 pixels");
  const std::string huge = scratch_file("huge.pgm", "P5\n20000 20000\n255\n").string();
  EXPECT_EQ(import_error(huge, image).rfind(huge + ": error: the image is 20000 x 20000 pixels, more than", 0), 0U)
      << import_error(huge, image);
  const std::string black = write_pgm("black.pgm", 40, 40, [](int, int) { return kOccupied; }).string();
  EXPECT_EQ(import_error(black, image).rfind(black + ": error: no cell is passable", 0), 0U) << import_error(black, image);
  EXPECT_EQ(import_error(black), black + ": error: an image needs --resolution, the metres a pixel stands for");
  MapOptions crowd;
  crowd.robots = 5000;
  EXPECT_EQ(import_error(kMaps + "csc2f/CSC2F.map", crowd),
            kMaps + "csc2f/CSC2F.map: error: 5000 robots need as many cells, and the map has 458 passable at --cell "
                    "1.000; use fewer robots or a smaller --cell");
  const std::string chars = scratch_file("chars.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n").string();
  EXPECT_EQ(import_error(chars), chars + ":6: error: column 2: 'x' is not a MovingAI terrain character (. G @ O T S W)");
  const std::string rows = scratch_file("rows.map", "type octile\nheight 3\nwidth 3\nmap\n...\n...\n").string();
  EXPECT_EQ(import_error(rows), rows + ":6: error: the map has 2 rows, its header 3");
}

// The binary: a scenario written whole that loads and runs, carrying its sources' hashes; a bad input
// exits 2 with nothing written.
TEST(MapImport, CommandLineWritesTheScenarioOrNothing) {
  const fs::path out = scratch("csc2f.yaml");
  const auto ok = hexswarm_cli("import map " + kMaps + "csc2f/CSC2F.map --cell 2 --robots 5 --start 40,14 --out " +
                               out.string());
  ASSERT_EQ(ok.code, 0) << ok.err;
  const std::string text = slurp(out);
  EXPECT_NE(text.find("CSC2F.map: 7689 bytes, sha256 "), std::string::npos) << text.substr(0, 600);
  const auto run = hexswarm_cli("run " + out.string() + " --out " + scratch("csc2f-run").string());
  EXPECT_EQ(run.code, 0) << run.err;

  const fs::path bad_out = scratch("bad_map.yaml");
  const fs::path bad = scratch_file("bad.map", "type octile\nheight 2\nwidth 3\nmap\n...\n");
  const auto refused = hexswarm_cli("import map " + bad.string() + " --out " + bad_out.string());
  EXPECT_EQ(refused.code, 2);
  EXPECT_EQ(refused.err.rfind(bad.string() + ":5: error:", 0), 0U) << refused.err;
  EXPECT_FALSE(fs::exists(bad_out));
  EXPECT_FALSE(fs::exists(bad_out.string() + ".tmp"));
  const auto start = hexswarm_cli("import map " + kMaps + "csc2f/CSC2F.map --start 0,0 --out " + bad_out.string());
  EXPECT_EQ(start.code, 2);
  EXPECT_NE(start.err.find("pixel 0,0"), std::string::npos) << start.err;
  EXPECT_FALSE(fs::exists(bad_out));
}

}  // namespace
}  // namespace hexswarm
