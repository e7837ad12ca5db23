// What `suitkf view` serves (docs/view.md): the page and its scripts from the web folder the
// build assembled, the editor's SVG figures, and the JSON API over the tracks and the live feed.
#pragma once

#include <string>
#include <vector>

#include "suitkf/view/http_message.hpp"
#include "suitkf/view/live_feed.hpp"
#include "suitkf/view/track.hpp"

namespace suitkf::view {

inline constexpr size_t kMaxFramesPerRequest = 2000;

struct ViewContent {
  std::vector<Track> tracks;  // tracks[0] the pose (filtered), tracks[1] the raw one if given
  LiveFeed* live = nullptr;   // the live feed, when viewing a controller
  std::string web_dir;        // index.html, view.js, view.css, three.module.js, ...
  std::string figures_dir;    // *.svg served under /figures/
};

// The files of the page the server hands out (everything else in web_dir stays private).
bool is_page_file(const std::string& name);

// The page's files missing from web_dir, with what the build left to say about three.js
// (web_dir/three.missing, written when npm could not install it). Empty if the page is complete.
std::string missing_page_files(const std::string& web_dir);

// Answers one request; thread-safe (the content is read only, the live feed locks).
HttpResponse handle_view_request(const ViewContent& content, const HttpRequest& request);

}  // namespace suitkf::view
