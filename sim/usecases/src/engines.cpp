#include "hexswarm/usecases/engines.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

namespace hexswarm::usecases {
namespace fs = std::filesystem;
namespace {

// The running program, so that engines on other hosts call the same binary (on a shared filesystem).
std::string this_program() { return fs::canonical("/proc/self/exe").string(); }

std::string absolute_dir(const sweep::Plan& plan) { return fs::absolute(plan.dir).lexically_normal().string(); }

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string command_line(const std::vector<std::string>& argv) {
  std::string out;
  for (const auto& a : argv) out += (out.empty() ? "" : " ") + quoted(a);
  return out;
}

// Runs argv (no shell) and waits for it; when `stop` is set meanwhile, the child is sent SIGTERM, waited
// for, and RunStopped thrown. Returns the child's exit status.
int run_child(const std::vector<std::string>& argv, const std::atomic<bool>& stop) {
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start " + argv.front());
  if (pid == 0) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args.front(), args.data());
    _exit(127);
  }
  bool told = false;
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) throw std::runtime_error("lost " + argv.front());
    if (stop.load() && !told) {
      kill(pid, SIGTERM);
      told = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (told) throw RunStopped();
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string seconds_text(double s) {
  std::ostringstream os;
  os << static_cast<long long>(std::llround(s)) << " s";
  return os.str();
}

// Job ids, one a line, into `path`.
void write_ids(const fs::path& path, const std::vector<sweep::Job>& jobs, std::size_t begin, std::size_t end) {
  std::ofstream out(path);
  for (std::size_t i = begin; i < end; ++i) out << jobs[i].id << "\n";
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  return false;
}

void run_local(const sweep::Plan& plan, const std::vector<sweep::Job>& jobs, unsigned threads, const Registry& registry,
               const sweep::JobRunner& run, const std::atomic<bool>& stop) {
  sweep::remove_stale_temporaries(plan);
  const auto start = std::chrono::steady_clock::now();
  std::mutex lock;
  std::size_t next = 0, done = 0, failed = 0;
  double last_shown = -1e9;
  bool stopped = false;
  std::exception_ptr error;
  auto progress = [&](bool last) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!last && s - last_shown < 2.0) return;
    last_shown = s;
    std::cerr << "sweep: " << done << "/" << jobs.size() << " runs, " << failed << " failed, " << seconds_text(s);
    if (done > 0 && done < jobs.size())
      std::cerr << ", ETA " << seconds_text(s / static_cast<double>(done) * static_cast<double>(jobs.size() - done));
    std::cerr << "\n";
  };
  auto worker = [&] {
    for (;;) {
      std::size_t k;
      {
        std::lock_guard<std::mutex> g(lock);
        if (next >= jobs.size() || stopped || error) return;
        k = next++;
      }
      try {
        const bool ok = sweep::run_job(plan, jobs[k], registry, run);
        std::lock_guard<std::mutex> g(lock);
        ++done;
        failed += ok ? 0 : 1;
        if (!ok)
          std::cerr << "sweep: job " << jobs[k].id << " failed: see " << sweep::job_dir(plan, jobs[k])
                    << "/error.json\n";
        progress(false);
      } catch (const RunStopped&) {
        std::lock_guard<std::mutex> g(lock);
        stopped = true;
      } catch (...) {  // a result that could not be written: the sweep cannot go on
        std::lock_guard<std::mutex> g(lock);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  const unsigned n = std::max(1U, std::min<unsigned>(threads, static_cast<unsigned>(jobs.size())));
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (stopped || stop.load()) throw RunStopped();
  if (!jobs.empty()) progress(true);
}

void run_parallel(const sweep::Plan& plan, const std::vector<sweep::Job>& jobs, const ParallelOptions& options,
                  const std::atomic<bool>& stop) {
  if (!options.dry_run && !on_path("parallel"))
    throw ScenarioError("--engine parallel: error: GNU parallel is not installed (apt-get install parallel)");
  const std::string dir = absolute_dir(plan);
  const fs::path ids = fs::path(dir) / "parallel-jobs.txt";
  write_ids(ids, jobs, 0, jobs.size());
  // A few jobs per call spread the program's start-up; parallel keeps every job slot busy regardless.
  std::vector<std::string> argv = {"parallel", "--will-cite", "--halt", "never", "--max-args", "16"};
  if (options.jobs > 0) argv.insert(argv.end(), {"--jobs", std::to_string(options.jobs)});
  for (const auto& s : options.sshlogins) argv.insert(argv.end(), {"--sshlogin", s});
  if (!options.slf.empty()) argv.insert(argv.end(), {"--sshloginfile", options.slf});
  if (isatty(STDERR_FILENO)) argv.push_back("--bar");
  argv.insert(argv.end(), {"--arg-file", ids.string(), this_program(), "job", dir});
  if (options.dry_run) {
    std::cout << command_line(argv) << "\n";
    return;
  }
  std::cerr << "sweep: " << command_line(argv) << "\n";
  int status = 0;
  try {
    status = run_child(argv, stop);
  } catch (...) {
    fs::remove(ids);
    throw;
  }
  fs::remove(ids);
  // parallel exits with the number of failed calls: the jobs' own error.json say why; gather counts them.
  if (status > 101) throw std::runtime_error("GNU parallel failed (exit " + std::to_string(status) + ")");
}

bool run_slurm(const sweep::Plan& plan, const std::vector<sweep::Job>& jobs, const SlurmOptions& options,
               std::uint64_t peak_bytes, const std::atomic<bool>& stop) {
  if (jobs.empty()) return true;
  if (!options.dry_run && !on_path("sbatch"))
    throw ScenarioError(
        "--engine slurm: error: sbatch is not on PATH; run on the cluster's login node, or "
        "write the script with --dry-run");
  const std::string dir = absolute_dir(plan);
  const fs::path slurm = fs::path(dir) / "slurm";
  fs::remove_all(slurm);
  fs::create_directories(slurm);
  const std::size_t chunk = options.chunk > 0 ? static_cast<std::size_t>(options.chunk)
                                              : std::max<std::size_t>(1, (jobs.size() + 999) / 1000);
  const std::size_t tasks = (jobs.size() + chunk - 1) / chunk;
  for (std::size_t t = 0; t < tasks; ++t)
    write_ids(slurm / ("chunk_" + std::to_string(t) + ".txt"), jobs, t * chunk, std::min(jobs.size(), (t + 1) * chunk));
  constexpr std::uint64_t kMiB = 1024 * 1024;
  const std::string mem =
      options.mem.empty() ? std::to_string(std::max<std::uint64_t>(256, 2 * peak_bytes / kMiB + 1)) + "M" : options.mem;
  const fs::path script = slurm / "sweep.sbatch";
  {
    std::ofstream out(script);
    out << "#!/bin/bash\n"
        << "# hexswarm: " << jobs.size() << " jobs of the sweep in " << dir << ", " << chunk
        << " per array task. The hexswarm binary and the sweep directory must be on a filesystem every\n"
        << "# node sees. Each task runs its chunk's jobs; a finished job is never run twice.\n"
        << "#SBATCH --job-name=hexswarm-" << fs::path(dir).filename().string() << "\n"
        << "#SBATCH --array=0-" << tasks - 1 << "%" << options.max_running << "\n"
        << "#SBATCH --output=" << (slurm / "task_%a.log").string() << "\n"
        << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
        << "#SBATCH --time=" << options.time << "\n"
        << "#SBATCH --mem=" << mem << "\n";
    if (!options.partition.empty()) out << "#SBATCH --partition=" << options.partition << "\n";
    out << "exec " << quoted(this_program()) << " job " << quoted(dir) << " $(cat " << quoted(slurm.string())
        << "/chunk_\"$SLURM_ARRAY_TASK_ID\".txt)\n";
    if (!out) throw std::runtime_error("cannot write " + script.string());
  }
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  if (options.wait) argv.push_back("--wait");
  argv.push_back(script.string());
  if (options.dry_run) {
    std::cout << "wrote " << script.string() << " (" << tasks << " array tasks); submit it with: " << command_line(argv)
              << "\n";
    return false;
  }
  std::cerr << "sweep: " << command_line(argv) << "\n";
  const int status = run_child(argv, stop);
  // sbatch --wait exits with the highest exit code of the array's tasks: a failed job's, or sbatch's own.
  if (!options.wait && status != 0) throw std::runtime_error("sbatch failed (exit " + std::to_string(status) + ")");
  return options.wait;
}

}  // namespace hexswarm::usecases
