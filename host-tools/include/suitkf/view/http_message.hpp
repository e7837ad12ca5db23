// The HTTP/1.1 the view's server speaks: a request line and headers in, one response with a
// Content-Length out, then the connection closes. GET (and HEAD) only; no bodies accepted.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace suitkf::view {

struct HttpRequest {
  std::string method;  // "GET"
  std::string path;    // decoded, without the query: "/api/frames"
  std::vector<std::pair<std::string, std::string>> query;  // decoded, in order

  // The first value of a query parameter, or `fallback`.
  std::string param(const std::string& name, const std::string& fallback = "") const;
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
};

enum class ParseStatus {
  kOk,
  kIncomplete,  // no blank line yet: read more
  kBad,         // not an HTTP/1.x request line, or a bad %-escape: answer 400
  kTooLarge,    // headers longer than kMaxHeaderBytes: answer 431
};

inline constexpr size_t kMaxHeaderBytes = 16384;

// Parses the head of a request (request line and headers, up to the blank line).
ParseStatus parse_request(const std::string& head, HttpRequest* out);

// %XX and '+' (in queries) decoding; false on a malformed escape or a decoded NUL.
bool url_decode(const std::string& text, bool plus_is_space, std::string* out);

// The whole response as sent: status line, Content-Type, Content-Length, Cache-Control: no-store,
// Connection: close, the body (omitted for HEAD).
std::string serialize_response(const HttpResponse& response, bool head_only);

// {"error": message} with the given status.
HttpResponse json_error(int status, const std::string& message);

}  // namespace suitkf::view
