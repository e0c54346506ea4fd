#pragma once
// An output directory as a verb owns it while it runs (docs/outputs.md, "Output directories"): checked
// before anything runs, held by one process at a time, and left holding exactly what the last run wrote.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace hexswarm::usecases {

class OutputDir {
 public:
  // Claims `dir` for the outputs named in `files` and `dirs` (what the verb may write there), before
  // anything runs. Throws ScenarioError ("--out DIR: error: ...") when DIR is a file or cannot be made,
  // when another process holds it (naming its pid), or when one of `dirs` exists and holds anything
  // hexswarm does not write there, which would otherwise be deleted.
  OutputDir(std::filesystem::path dir, std::vector<std::string> files, std::vector<std::string> dirs);
  ~OutputDir();  // releases the claim; removes the directory again if it made it and nothing went in
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  const std::filesystem::path& path() const { return dir_; }
  // Removes the outputs this verb owns that the run did not write this time (`written`): a rerun without
  // --frames leaves no frames of the run before. Call once the new outputs are in place.
  void remove_stale(const std::set<std::string>& written) const;

 private:
  std::filesystem::path dir_;
  std::vector<std::string> files_, dirs_;
  int lock_ = -1;
  bool made_ = false;  // the claim made the directory
};

}  // namespace hexswarm::usecases
