#include "hexswarm/usecases/view.hpp"

#include <httplib.h>

#include <algorithm>
#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "hexswarm/api/scenario.hpp"
#include "hexswarm/core/files.hpp"
#include "hexswarm/render/viewer.hpp"

namespace hexswarm::usecases {
namespace {

namespace fs = std::filesystem;
const std::string kTraceName = "trace.jsonl.gz";

// Every trace under `root`, as paths relative to it, in order; symbolic links are not followed out.
std::vector<std::string> traces_under(const fs::path& root) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied))
    if (e.is_regular_file() && e.path().filename() == kTraceName)
      out.push_back(fs::relative(e.path(), root).generic_string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string json_string_list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += i ? ", \"" : "\"";
    for (char c : items[i]) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    out += "\"";
  }
  return out + "]";
}

// The file under `root` that `rel` (a request path after /data/, already URL-decoded) names: 404 for a
// path that climbs (`..`), is absolute or names nothing; 403 for one that leads out of root through a
// symbolic link.
int resolve(const fs::path& root, const std::string& rel, fs::path& file) {
  if (rel.empty() || rel.front() == '/' || rel.find('\\') != std::string::npos || rel.find('\0') != std::string::npos)
    return 404;
  for (const auto& part : fs::path(rel))
    if (part == "..") return 404;
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(root / rel, ec);
  if (ec) return 404;
  const auto [end, _] = std::mismatch(root.begin(), root.end(), real.begin(), real.end());
  if (end != root.end()) return 403;
  if (!fs::is_regular_file(real, ec)) return 404;
  file = real;
  return 200;
}

std::string content_type(const std::string& name) {
  if (name.ends_with(".html")) return "text/html; charset=utf-8";
  if (name.ends_with(".js")) return "text/javascript; charset=utf-8";
  if (name.ends_with(".css")) return "text/css; charset=utf-8";
  if (name.ends_with(".json")) return "application/json";
  if (name.ends_with(".csv")) return "text/csv";
  if (name.ends_with(".png")) return "image/png";
  return "application/octet-stream";  // the gzip trace: the viewer decompresses it itself
}

std::string asset(const std::string& name) {
  const render::ViewerAsset* a = render::viewer_asset(name);
  if (!a) throw std::logic_error("the viewer has no " + name);
  return std::string(a->bytes);
}

std::string base64(const std::string& bytes) {
  using namespace boost::archive::iterators;
  using Encoder = base64_from_binary<transform_width<std::string::const_iterator, 6, 8>>;
  std::string out(Encoder(bytes.begin()), Encoder(bytes.end()));
  out.append((3 - bytes.size() % 3) % 3, '=');
  return out;
}

void replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("index.html has no " + from);
  text.replace(at, from.size(), to);
}

// One HTML file: the viewer's files inlined and the trace as base64, to open from disk.
std::string self_contained(const std::string& trace) {
  std::string html = asset("index.html");
  replace(html, "<link rel=\"stylesheet\" href=\"viewer.css\">", "<style>\n" + asset("viewer.css") + "</style>");
  replace(html, "<script src=\"palette.js\"></script>", "<script>\n" + render::palette_script() + "</script>");
  replace(html, "<script src=\"viewer.js\"></script>",
          "<script id=\"trace-data\" type=\"application/octet-stream\">\n" + base64(trace) + "\n</script>\n<script>\n" +
              asset("viewer.js") + "</script>");
  return html;
}

// A file sent in pieces as the client reads it: a trace of a large run is hundreds of megabytes.
void stream_file(httplib::Response& res, const fs::path& file) {
  auto in = std::make_shared<std::ifstream>(file, std::ios::binary);
  res.set_content_provider(fs::file_size(file), content_type(file.filename().string()),
                           [in](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                             std::vector<char> piece(std::min<std::size_t>(length, 1 << 16));
                             in->seekg(static_cast<std::streamoff>(offset));
                             in->read(piece.data(), static_cast<std::streamsize>(piece.size()));
                             return in->gcount() > 0 &&
                                    sink.write(piece.data(), static_cast<std::size_t>(in->gcount()));
                           });
}

}  // namespace

namespace {

fs::path view_root(const std::string& dir) {
  std::error_code ec;
  const fs::path root = fs::canonical(dir, ec);
  if (ec || !fs::is_directory(root)) throw ScenarioError(dir + ": error: not a directory");
  return root;
}

}  // namespace

std::size_t write_view_html(const std::string& dir, const std::string& path) {
  const fs::path root = view_root(dir);
  const std::vector<std::string> traces = traces_under(root);
  if (traces.size() != 1)
    throw ScenarioError(
        root.string() + ": error: " +
        (traces.empty() ? "no " + kTraceName + " in it: run with --trace"
                        : std::to_string(traces.size()) + " traces in it; --html takes one run's: " + "hexswarm view " +
                              (root / fs::path(traces.front()).parent_path()).string() + " --html FILE"));
  const std::string html = self_contained(read_file(root / traces.front()));
  write_file_atomically(path, html);
  return html.size();
}

void serve_view(const std::string& dir, int port_asked, const std::atomic<bool>& stop,
                const std::function<void(int port, const std::string& root)>& serving) {
  const fs::path root = view_root(dir);
  if (traces_under(root).empty()) throw ScenarioError(dir + ": error: no " + kTraceName + " in it: run with --trace");

  httplib::Server server;
  auto send = [](httplib::Response& res, const std::string& body, const std::string& type) {
    res.set_content(body, type.c_str());
  };
  server.Get("/",
             [&](const httplib::Request&, httplib::Response& res) { send(res, asset("index.html"), "text/html"); });
  for (const char* name : {"index.html", "viewer.js", "viewer.css"})
    server.Get(std::string("/") + name, [name, &send](const httplib::Request&, httplib::Response& res) {
      send(res, asset(name), content_type(name));
    });
  server.Get("/palette.js", [&](const httplib::Request&, httplib::Response& res) {
    send(res, render::palette_script(), content_type(".js"));
  });
  server.Get("/runs.json", [&](const httplib::Request&, httplib::Response& res) {
    send(res, json_string_list(traces_under(root)), content_type(".json"));
  });
  server.Get(R"(/data/(.*))", [&](const httplib::Request& req, httplib::Response& res) {
    fs::path file;
    res.status = resolve(root, req.matches[1].str(), file);
    if (res.status == 200) stream_file(res, file);
  });

  const int port = port_asked == 0 ? server.bind_to_any_port("127.0.0.1") : port_asked;
  if (port < 0 || (port_asked != 0 && !server.bind_to_port("127.0.0.1", port_asked)))
    throw std::runtime_error("cannot listen on 127.0.0.1:" + std::to_string(port_asked) + " (in use?)");
  serving(port, root.string());
  std::thread watcher([&] {
    while (!stop.load()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    server.stop();
  });
  server.listen_after_bind();
  watcher.join();
}

}  // namespace hexswarm::usecases
