// suitkf view: a live 3D view of the suit in the browser, from a log (or BVH clip) or from a
// controller. Serves the page and its JSON API on 127.0.0.1 (docs/view.md).
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "suitkf/view/bvh_track.hpp"
#include "suitkf/view/http_server.hpp"
#include "suitkf/view/log_track.hpp"
#include "suitkf/view/view_app.hpp"
#ifdef SUITKF_HAVE_LOGGER
#include "suitkf/logger/transport.hpp"
#include "suitkf/view/live_link.hpp"
#endif

namespace suitkf::cli {
namespace {

constexpr const char* kViewUsage =
    "usage: suitkf view [LOG | CLIP.bvh | --live DEVICE] [options]\n"
    "  serves a 3D view of the suit on http://127.0.0.1:PORT/ (the URL is printed): a log or\n"
    "  clip with play, pause, scrub and speed, or a controller live with its latency\n"
    "  --port N          listen on 127.0.0.1:N (default 0: the system chooses one)\n"
    "  --raw FILE        the raw sensor pose (a suitkf log or a BVH clip), drawn with the\n"
    "                    filtered one, overlaid or side by side, aligned by time from the start\n"
    "  --live DEVICE     tcp:HOST:PORT, serial:PATH, usb[:VID:PID], hid[:VID:PID]\n"
    "  --suit NAME       skeleton when a log or device sends no hello: suit23 or cmu31\n"
    "  --source N        which suit of a multi-suit log (default 0)\n"
    "  --bvh-unit M      metres per length unit of a BVH clip that is not a shipped skeleton\n"
    "                    (default 0.01, centimetres as suitkf export writes)\n"
    "  --no-start        live: do not send start/stop to the device, only listen\n"
    "  --duration S      stop after S seconds (default: at Ctrl-C)\n"
    "  --web DIR         the page's folder (default: the one the build assembled)\n"
    "  --figures DIR     the SVG figures the page links to (default: docs/figures)\n"
    "Joints outside their ranges (topologies/*_joints.hpp) by more than 1 degree are red.\n";

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "suitkf view: %s\n", message.c_str());
  return code;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

struct Options {
  std::optional<std::string> raw, live, suit, port, source, unit, duration, web, figures;
  bool send_start = true;
  std::vector<std::string> positional;
};

bool parse(int argc, char** argv, Options* o, std::string* error) {
  Args args(argc, argv);
  o->send_start = !args.take_flag("--no-start");
  return args.take_value("--raw", &o->raw, error) && args.take_value("--live", &o->live, error) &&
         args.take_value("--suit", &o->suit, error) && args.take_value("--port", &o->port, error) &&
         args.take_value("--source", &o->source, error) &&
         args.take_value("--bvh-unit", &o->unit, error) &&
         args.take_value("--duration", &o->duration, error) &&
         args.take_value("--web", &o->web, error) &&
         args.take_value("--figures", &o->figures, error) &&
         args.positionals(&o->positional, error);
}

// A number option within [lo, hi] (integral if asked); false with *error naming it.
bool number(const char* name, const std::optional<std::string>& text, double lo, double hi,
            bool integral, double* out, std::string* error) {
  if (!text) return true;
  if (!Args::to_double(name, *text, out, error)) return false;
  if (*out < lo || *out > hi || (integral && *out != static_cast<long long>(*out))) {
    *error = std::string("option ") + name + ": '" + *text + "' is out of range";
    return false;
  }
  return true;
}

// A log or a BVH clip, by its name.
bool load_track(const std::string& path, const std::string& label, const Options& o, double source,
                double unit, view::Track* out, std::string* error) {
  out->label = label;
  if (ends_with(path, ".bvh") || ends_with(path, ".BVH")) {
    view::BvhTrackOptions b;
    b.metres_per_unit = unit;
    return view::track_from_bvh(path, b, out, error);
  }
  view::LogTrackOptions l;
  l.source = static_cast<uint8_t>(source);
  l.suit_name = o.suit.value_or("");
  return view::track_from_log(path, l, out, error);
}

}  // namespace

int run_view(int argc, char** argv) {
  Args help(argc, argv);
  if (help.take_flag("--help")) {
    std::fputs(kViewUsage, stdout);
    return 0;
  }
  Options o;
  std::string error;
  if (!parse(argc, argv, &o, &error)) return fail(error, 2);
  double port = 0, source = 0, unit = 0.01, duration = 0;
  if (!number("--port", o.port, 0, 65535, true, &port, &error) ||
      !number("--source", o.source, 0, 255, true, &source, &error) ||
      !number("--bvh-unit", o.unit, 1e-6, 1e3, false, &unit, &error) ||
      !number("--duration", o.duration, 0.001, 1e9, false, &duration, &error)) {
    return fail(error, 2);
  }
  if (o.live && !o.positional.empty()) return fail("give a LOG or --live DEVICE, not both", 2);
  if (!o.live && o.positional.size() != 1) return fail("need one LOG (or --live DEVICE)", 2);
  if (o.live && o.raw) return fail("--raw goes with a LOG, not with --live", 2);

  view::ViewContent content;
  content.web_dir = o.web.value_or(SUITKF_VIEW_WEB_DIR);
  content.figures_dir = o.figures.value_or(SUITKF_VIEW_FIGURES_DIR);
  const std::string incomplete = view::missing_page_files(content.web_dir);
  if (!incomplete.empty()) return fail(incomplete, 1);

  if (!o.live) {
    content.tracks.emplace_back();
    if (!load_track(o.positional[0], "filtered", o, source, unit, &content.tracks.back(), &error)) {
      return fail(error, 2);
    }
    if (o.raw) {
      content.tracks.emplace_back();
      if (!load_track(*o.raw, "raw", o, source, unit, &content.tracks.back(), &error)) {
        return fail(error, 2);
      }
    }
  }

  view::LiveFeed feed;
#ifdef SUITKF_HAVE_LOGGER
  std::unique_ptr<logger::Transport> transport;
  if (o.live) {
    transport = logger::make_transport(*o.live, &error);
    if (!transport) return fail(error, 2);
    content.live = &feed;
  }
#else
  if (o.live) return fail("this suitkf was built without the Linux transports: no --live", 2);
#endif

  view::HttpServer server;
  if (!server.listen(static_cast<uint16_t>(port), &error)) return fail(error, 1);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::printf("suitkf view: serving http://127.0.0.1:%u/\n", static_cast<unsigned>(server.port()));
  for (const view::Track& t : content.tracks) {
    std::printf("  %s: %s (%s; %s)\n", t.label.c_str(), t.source.c_str(), t.skeleton.name.c_str(),
                t.summary.c_str());
  }
  if (o.live) std::printf("  live: %s\n", o.live->c_str());
  std::fflush(stdout);

  std::thread timer([&] {
    const auto start = std::chrono::steady_clock::now();
    while (!g_stop) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (duration > 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
              duration) {
        g_stop = true;
      }
    }
  });
  std::string live_error;
#ifdef SUITKF_HAVE_LOGGER
  std::thread link;
  if (transport) {
    view::LiveLinkOptions live_options;
    live_options.suit_name = o.suit.value_or("");
    live_options.send_start = o.send_start;
    link = std::thread([&] {
      live_error = view::run_live_link(*transport, live_options, feed, g_stop);
      if (!live_error.empty()) g_stop = true;
    });
  }
#endif
  server.serve([&](const view::HttpRequest& r) { return view::handle_view_request(content, r); },
               g_stop);
#ifdef SUITKF_HAVE_LOGGER
  if (link.joinable()) link.join();
#endif
  timer.join();
  if (!live_error.empty()) return fail(live_error, 2);
  return 0;
}

}  // namespace suitkf::cli
