#include "hexswarm/usecases/output_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "hexswarm/api/scenario.hpp"

namespace hexswarm::usecases {
namespace fs = std::filesystem;
namespace {

// The lock file, kept in the directory: removing it on release would let a process that opened it
// just before lock a file nobody else can find.
const char* const kLock = ".hexswarm.lock";

// Whether everything under `dir` is what hexswarm writes into an output directory of that name:
// frames/ holds frame_NNNNNN.png and frames.csv; traces/ holds one folder per run with its trace.
bool written_by_hexswarm(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  const std::string name = dir.filename().string();
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    if (name == "frames") {
      if (!e.is_regular_file() || !(f == "frames.csv" || (f.rfind("frame_", 0) == 0 && f.ends_with(".png"))))
        return false;
    } else if (name == "traces") {
      if (!(e.is_directory() || f == "trace.jsonl.gz")) return false;
    } else {
      return false;
    }
  }
  return !ec;
}

}  // namespace

OutputDir::OutputDir(fs::path dir, std::vector<std::string> files, std::vector<std::string> dirs)
    : dir_(std::move(dir)), files_(std::move(files)), dirs_(std::move(dirs)) {
  const std::string flag = "--out " + dir_.string() + ": error: ";
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec)) throw ScenarioError(flag + "is a file, not a directory");
  made_ = !fs::exists(dir_, ec);
  fs::create_directories(dir_, ec);
  // Not bad usage: an output that cannot be written (exit 1), as a full disk would be.
  if (ec) throw std::runtime_error("cannot create the output directory " + dir_.string() + ": " + ec.message());
  const fs::path lock = dir_ / kLock;
  lock_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_ < 0) throw ScenarioError(flag + "cannot write in it: " + std::strerror(errno));
  if (::flock(lock_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = ::pread(lock_, pid, sizeof pid - 1, 0);
    ::close(lock_);
    lock_ = -1;
    throw ScenarioError(flag + "in use by another hexswarm (pid " +
                        (n > 0 ? std::string(pid, static_cast<std::size_t>(n)) : "?") +
                        "); wait for it to end, or give another --out");
  }
  // From here a refusal releases the claim (a destructor does not run for a constructor that throws).
  try {
    const std::string me = std::to_string(::getpid());
    if (::ftruncate(lock_, 0) != 0 || ::pwrite(lock_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size()))
      throw ScenarioError(flag + "cannot write in it: " + std::strerror(errno));
    for (const std::string& d : dirs_)
      if (fs::exists(dir_ / d, ec) && !written_by_hexswarm(dir_ / d))
        throw ScenarioError(flag + (dir_ / d).string() +
                            " holds what hexswarm did not write, which this run would replace; move it, or give "
                            "another --out");
  } catch (...) {
    ::close(lock_);
    throw;
  }
}

OutputDir::~OutputDir() {
  // A directory this claim made and nothing was written into (a run stopped or refused) goes again.
  std::error_code ec;
  if (made_ && lock_ >= 0) {
    std::size_t entries = 0;
    for (auto it = fs::directory_iterator(dir_, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) ++entries;
    if (!ec && entries == 1) {
      fs::remove(dir_ / kLock, ec);
      fs::remove(dir_, ec);
    }
  }
  if (lock_ >= 0) ::close(lock_);  // closing releases the flock
}

void OutputDir::remove_stale(const std::set<std::string>& written) const {
  std::error_code ec;
  for (const std::string& f : files_)
    if (!written.count(f) && fs::is_regular_file(dir_ / f, ec)) fs::remove(dir_ / f, ec);
  for (const std::string& d : dirs_)
    if (!written.count(d) && written_by_hexswarm(dir_ / d)) fs::remove_all(dir_ / d, ec);
}

}  // namespace hexswarm::usecases
