#include "suitkf/view/view_app.hpp"

#include <dirent.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "suitkf/view/view_json.hpp"

namespace suitkf::view {
namespace {

struct PageFile {
  const char* name;
  const char* content_type;
  bool required;  // three.core.js exists only in the three.js releases that split the module
};

constexpr PageFile kPageFiles[] = {
    {"index.html", "text/html; charset=utf-8", true},
    {"view.css", "text/css; charset=utf-8", true},
    {"view.js", "text/javascript; charset=utf-8", true},
    {"kinematics.js", "text/javascript; charset=utf-8", true},
    {"three.module.js", "text/javascript; charset=utf-8", true},
    {"three.core.js", "text/javascript; charset=utf-8", false},
    {"OrbitControls.js", "text/javascript; charset=utf-8", true},
};

bool read_whole(const std::string& path, std::string* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  *out = s.str();
  return true;
}

// A figure name is letters, digits, '_' and '-', ending in ".svg": no path can be built from it.
bool is_figure_name(const std::string& name) {
  if (name.size() <= 4 || name.compare(name.size() - 4, 4, ".svg") != 0) return false;
  return std::all_of(name.begin(), name.end() - 4, [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

std::vector<std::string> figure_names(const std::string& dir) {
  std::vector<std::string> names;
  DIR* d = dir.empty() ? nullptr : ::opendir(dir.c_str());
  if (d == nullptr) return names;
  while (const dirent* e = ::readdir(d)) {
    if (is_figure_name(e->d_name)) names.emplace_back(e->d_name);
  }
  ::closedir(d);
  std::sort(names.begin(), names.end());
  return names;
}

// A non-negative integer parameter; false if present and not one.
bool unsigned_param(const HttpRequest& r, const char* name, unsigned long long fallback,
                    unsigned long long* out) {
  const std::string text = r.param(name);
  if (text.empty()) {
    *out = fallback;
    return true;
  }
  if (!std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
      text.size() > 18) {
    return false;
  }
  *out = std::strtoull(text.c_str(), nullptr, 10);
  return true;
}

HttpResponse json_ok(std::string body) {
  HttpResponse r;
  r.body = std::move(body);
  return r;
}

HttpResponse info(const ViewContent& c) {
  std::string body = "{\"mode\":";
  body += c.live != nullptr ? "\"live\"" : "\"log\"";
  body += ",\"tracks\":[";
  for (size_t i = 0; i < c.tracks.size(); ++i) {
    if (i > 0) body += ',';
    body += "{\"id\":" + std::to_string(i) + ",\"label\":" + json_string(c.tracks[i].label) +
            ",\"source\":" + json_string(c.tracks[i].source) + "}";
  }
  body += "],\"figures\":[";
  const std::vector<std::string> figures = figure_names(c.figures_dir);
  for (size_t i = 0; i < figures.size(); ++i) {
    if (i > 0) body += ',';
    body += json_string(figures[i]);
  }
  return json_ok(body + "]}");
}

// The track named by ?track=N, or nullptr with *error set.
const Track* find_track(const ViewContent& c, const HttpRequest& r, HttpResponse* error) {
  unsigned long long index = 0;
  if (!unsigned_param(r, "track", 0, &index)) {
    *error = json_error(400, "track must be a track number");
    return nullptr;
  }
  if (index >= c.tracks.size()) {
    *error = json_error(404, "no track " + std::to_string(index));
    return nullptr;
  }
  return &c.tracks[static_cast<size_t>(index)];
}

HttpResponse skeleton(const ViewContent& c, const HttpRequest& r) {
  if (r.param("track") == "live") {
    if (c.live == nullptr) return json_error(404, "not viewing a live controller");
    std::string body;
    if (!c.live->skeleton_json(&body)) {
      return json_error(503, "the suit is not known yet: waiting for the device hello");
    }
    return json_ok(body);
  }
  HttpResponse error;
  const Track* t = find_track(c, r, &error);
  return t == nullptr ? error : json_ok(skeleton_json(*t));
}

HttpResponse frames(const ViewContent& c, const HttpRequest& r) {
  HttpResponse error;
  const Track* t = find_track(c, r, &error);
  if (t == nullptr) return error;
  unsigned long long from = 0, count = 0;
  if (!unsigned_param(r, "from", 0, &from) ||
      !unsigned_param(r, "count", kMaxFramesPerRequest, &count)) {
    return json_error(400, "from and count must be non-negative integers");
  }
  count = std::min<unsigned long long>(count, kMaxFramesPerRequest);
  return json_ok(frames_json(*t, static_cast<size_t>(from), static_cast<size_t>(count)));
}

HttpResponse live(const ViewContent& c, const HttpRequest& r) {
  if (c.live == nullptr) return json_error(404, "not viewing a live controller");
  unsigned long long after = 0, max = 0;
  if (!unsigned_param(r, "after", 0, &after) || !unsigned_param(r, "max", 64, &max)) {
    return json_error(400, "after and max must be non-negative integers");
  }
  max = std::min<unsigned long long>(std::max<unsigned long long>(max, 1), kLiveCapacity);
  return json_ok(c.live->frames_json(after, static_cast<size_t>(max)));
}

HttpResponse file(const std::string& path, const char* content_type) {
  HttpResponse r;
  if (!read_whole(path, &r.body)) return json_error(404, "cannot read " + path);
  r.content_type = content_type;
  return r;
}

}  // namespace

bool is_page_file(const std::string& name) {
  return std::any_of(std::begin(kPageFiles), std::end(kPageFiles),
                     [&](const PageFile& f) { return name == f.name; });
}

std::string missing_page_files(const std::string& web_dir) {
  std::string missing;
  for (const PageFile& f : kPageFiles) {
    if (!f.required || std::ifstream(web_dir + "/" + f.name).good()) continue;
    missing += missing.empty() ? f.name : std::string(", ") + f.name;
  }
  if (missing.empty()) return "";
  std::string why;
  if (read_whole(web_dir + "/three.missing", &why)) {
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    return "the page is incomplete in " + web_dir + " (missing " + missing + "): " + why;
  }
  return "the page is incomplete in " + web_dir + " (missing " + missing +
         "): build the suitkf_view_web target";
}

HttpResponse handle_view_request(const ViewContent& c, const HttpRequest& r) {
  if (r.path == "/api/info") return info(c);
  if (r.path == "/api/skeleton") return skeleton(c, r);
  if (r.path == "/api/frames") return frames(c, r);
  if (r.path == "/api/live") return live(c, r);
  const std::string name = r.path == "/" ? "index.html" : r.path.substr(1);
  for (const PageFile& f : kPageFiles) {
    if (name == f.name) return file(c.web_dir + "/" + f.name, f.content_type);
  }
  const std::string figures = "figures/";
  if (name.compare(0, figures.size(), figures) == 0) {
    const std::string figure = name.substr(figures.size());
    if (is_figure_name(figure) && !c.figures_dir.empty()) {
      return file(c.figures_dir + "/" + figure, "image/svg+xml");
    }
  }
  return json_error(404, "no such page: " + r.path);
}

}  // namespace suitkf::view
