#include "hexswarm/core/files.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace hexswarm {
namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw FileError(path.string() + ": error: " + (fs::exists(path, ec) ? "not a file" : "no such file"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path.string() + ": error: cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

namespace {

fs::path temporary_of(const fs::path& path) { return path.parent_path() / ("." + path.filename().string() + ".tmp"); }

// Writes `text` to `tmp`; false (and `tmp` removed) when it could not be written whole.
bool write_whole(const fs::path& tmp, const std::string& text) {
  std::ofstream out(tmp, std::ios::binary);
  out << text;
  out.close();
  if (out) return true;
  std::error_code ec;
  fs::remove(tmp, ec);
  return false;
}

}  // namespace

void write_file_atomically(const fs::path& path, const std::string& text) {
  write_files_atomically(path.parent_path().empty() ? fs::path(".") : path.parent_path(),
                         {{path.filename().string(), text}});
}

void write_files_atomically(const fs::path& dir, const std::map<std::string, std::string>& files) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create the output directory " + dir.string() + ": " + ec.message());
  std::vector<fs::path> written;
  auto discard = [&] {
    for (const fs::path& p : written) fs::remove(p, ec);
  };
  for (const auto& [name, text] : files) {
    const fs::path tmp = temporary_of(dir / name);
    if (!write_whole(tmp, text)) {
      const std::string why = std::strerror(errno);
      discard();
      throw std::runtime_error("cannot write " + (dir / name).string() + ": " + why);
    }
    written.push_back(tmp);
  }
  for (const auto& [name, text] : files) {
    fs::rename(temporary_of(dir / name), dir / name, ec);
    if (ec) {
      discard();
      throw std::runtime_error("cannot write " + (dir / name).string() + ": " + ec.message());
    }
  }
}

StagingDir::StagingDir(fs::path path) : path_(std::move(path)) {
  fs::remove_all(path_);
  fs::create_directories(path_);
}

StagingDir::~StagingDir() {
  std::error_code ec;
  if (!path_.empty()) fs::remove_all(path_, ec);
}

void StagingDir::move_to(const fs::path& final_dir) {
  fs::remove_all(final_dir);
  fs::rename(path_, final_dir);
  path_.clear();
}

}  // namespace hexswarm
