#pragma once
// Files as every output of hexswarm writes them: whole, or not at all. A file or a set of files goes to
// temporary names beside their places and is renamed into place only once all of it is written, so a
// reader never sees half a file and a failure (a full disk, a signal) leaves the previous outputs as
// they were, with no temporary behind.
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

namespace hexswarm {

// A file that cannot be read; the message is the whole error line ("PATH: error: no such file").
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file's whole text. Throws FileError ("no such file", "not a file", "cannot open the file").
std::string read_file(const std::filesystem::path& path);

// Writes `text` (any bytes) to `path` through a temporary file beside it. Throws std::runtime_error
// naming `path`.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

// Writes every (name, text) into `dir`, creating it: all to temporary names first, then each renamed
// into place. Throws std::runtime_error naming the file that could not be written.
void write_files_atomically(const std::filesystem::path& dir, const std::map<std::string, std::string>& files);

// A directory that outputs are staged in while they are made: removed when it goes out of scope, unless
// it was moved into place.
class StagingDir {
 public:
  // Creates `path` empty (removing what a killed process may have left there).
  explicit StagingDir(std::filesystem::path path);
  ~StagingDir();
  StagingDir(const StagingDir&) = delete;
  StagingDir& operator=(const StagingDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  // Replaces `final_dir` with this directory.
  void move_to(const std::filesystem::path& final_dir);

 private:
  std::filesystem::path path_;
};

}  // namespace hexswarm
