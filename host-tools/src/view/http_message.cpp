#include "suitkf/view/http_message.hpp"

#include "suitkf/view/view_json.hpp"

namespace suitkf::view {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

const char* reason(int status) {
  switch (status) {
    case 200:
      return "OK";
    case 400:
      return "Bad Request";
    case 404:
      return "Not Found";
    case 405:
      return "Method Not Allowed";
    case 431:
      return "Request Header Fields Too Large";
    case 500:
      return "Internal Server Error";
    case 503:
      return "Service Unavailable";
    default:
      return "Unknown";
  }
}

}  // namespace

std::string HttpRequest::param(const std::string& name, const std::string& fallback) const {
  for (const auto& kv : query) {
    if (kv.first == name) return kv.second;
  }
  return fallback;
}

bool url_decode(const std::string& text, bool plus_is_space, std::string* out) {
  out->clear();
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '%') {
      if (i + 2 >= text.size()) return false;
      const int hi = hex_value(text[i + 1]);
      const int lo = hex_value(text[i + 2]);
      if (hi < 0 || lo < 0 || (hi == 0 && lo == 0)) return false;
      *out += static_cast<char>(hi * 16 + lo);
      i += 2;
    } else if (c == '+' && plus_is_space) {
      *out += ' ';
    } else {
      *out += c;
    }
  }
  return true;
}

ParseStatus parse_request(const std::string& head, HttpRequest* out) {
  const size_t end = head.find("\r\n\r\n");
  if (end == std::string::npos) {
    return head.size() > kMaxHeaderBytes ? ParseStatus::kTooLarge : ParseStatus::kIncomplete;
  }
  if (end > kMaxHeaderBytes) return ParseStatus::kTooLarge;
  const size_t line_end = head.find("\r\n");
  const std::string line = head.substr(0, line_end);
  const size_t sp1 = line.find(' ');
  const size_t sp2 = sp1 == std::string::npos ? sp1 : line.find(' ', sp1 + 1);
  if (sp1 == std::string::npos || sp2 == std::string::npos || sp1 == 0) return ParseStatus::kBad;
  const std::string version = line.substr(sp2 + 1);
  if (version != "HTTP/1.1" && version != "HTTP/1.0") return ParseStatus::kBad;
  out->method = line.substr(0, sp1);
  const std::string target = line.substr(sp1 + 1, sp2 - sp1 - 1);
  if (target.empty() || target[0] != '/') return ParseStatus::kBad;
  const size_t q = target.find('?');
  if (!url_decode(target.substr(0, q), false, &out->path)) return ParseStatus::kBad;
  out->query.clear();
  if (q != std::string::npos) {
    const std::string query = target.substr(q + 1);
    size_t start = 0;
    while (start <= query.size()) {
      size_t amp = query.find('&', start);
      if (amp == std::string::npos) amp = query.size();
      const std::string item = query.substr(start, amp - start);
      if (!item.empty()) {
        const size_t eq = item.find('=');
        std::string key, value;
        if (!url_decode(item.substr(0, eq), true, &key)) return ParseStatus::kBad;
        if (eq != std::string::npos && !url_decode(item.substr(eq + 1), true, &value)) {
          return ParseStatus::kBad;
        }
        out->query.emplace_back(key, value);
      }
      start = amp + 1;
    }
  }
  return ParseStatus::kOk;
}

std::string serialize_response(const HttpResponse& r, bool head_only) {
  std::string out = "HTTP/1.1 " + std::to_string(r.status) + " " + reason(r.status) + "\r\n";
  out += "Content-Type: " + r.content_type + "\r\n";
  out += "Content-Length: " + std::to_string(r.body.size()) + "\r\n";
  out += "Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\n";
  if (!head_only) out += r.body;
  return out;
}

HttpResponse json_error(int status, const std::string& message) {
  HttpResponse r;
  r.status = status;
  r.body = "{\"error\":" + json_string(message) + "}";
  return r;
}

}  // namespace suitkf::view
