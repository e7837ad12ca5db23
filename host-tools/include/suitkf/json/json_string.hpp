// A string as a JSON string literal, for the host tools' hand-written JSON: quotes and
// backslashes escaped, every control character as \u00XX (RFC 8259 section 7).
#pragma once

#include <cstdio>
#include <string>

namespace suitkf::json {

inline std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace suitkf::json
