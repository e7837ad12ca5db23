#include "args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace suitkf::cli {

bool Args::take_value(const std::string& name, std::optional<std::string>* out,
                      std::string* error) {
  for (size_t i = 0; i < items_.size(); ++i) {
    if (items_[i] != name) continue;
    if (i + 1 >= items_.size()) {
      *error = "option " + name + " needs a value";
      return false;
    }
    *out = items_[i + 1];
    items_.erase(items_.begin() + long(i), items_.begin() + long(i) + 2);
    return true;
  }
  return true;
}

bool Args::take_flag(const std::string& name) {
  for (size_t i = 0; i < items_.size(); ++i) {
    if (items_[i] == name) {
      items_.erase(items_.begin() + long(i));
      return true;
    }
  }
  return false;
}

bool Args::to_double(const std::string& name, const std::string& text, double* out,
                     std::string* error) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == nullptr || *end != '\0' || errno != 0 || !std::isfinite(v)) {
    *error = "option " + name + ": '" + text + "' is not a number";
    return false;
  }
  *out = v;
  return true;
}

bool Args::to_double_in(const std::string& name, const std::string& text, double lo, double hi,
                        double* out, std::string* error) {
  double v = 0;
  if (!to_double(name, text, &v, error)) return false;
  if (v < lo || v > hi) {
    char range[96];
    std::snprintf(range, sizeof range, "%g to %g", lo, hi);
    *error = "option " + name + ": '" + text + "' is outside " + range;
    return false;
  }
  *out = v;
  return true;
}

bool Args::to_whole(const std::string& name, const std::string& text, unsigned long long max,
                    unsigned long long* out, std::string* error) {
  const bool digits = !text.empty() && text.size() <= 20 &&
                      text.find_first_not_of("0123456789") == std::string::npos;
  errno = 0;
  const unsigned long long v = digits ? std::strtoull(text.c_str(), nullptr, 10) : 0;
  if (!digits || errno != 0 || v > max) {
    *error = "option " + name + ": '" + text + "' is not a whole number from 0 to " +
             std::to_string(max);
    return false;
  }
  *out = v;
  return true;
}

std::vector<std::string> Args::split_list(const std::string& text, char separator) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = text.find(separator, start);
    const std::string item = text.substr(start, end == std::string::npos ? end : end - start);
    if (!item.empty()) out.push_back(item);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

bool Args::positionals(std::vector<std::string>* out, std::string* error) const {
  out->clear();
  for (const std::string& s : items_) {
    if (s.size() > 1 && s[0] == '-') {
      *error = "unknown option " + s;
      return false;
    }
    out->push_back(s);
  }
  return true;
}

}  // namespace suitkf::cli
