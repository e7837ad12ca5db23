// A small argument reader for the suitkf subcommands: options are "--name value" or "--flag";
// everything else is positional. Errors are reported by the caller as usage errors (exit 2).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace suitkf::cli {

class Args {
 public:
  Args(int argc, char** argv) : items_(argv, argv + argc) {}

  // Takes "--name VALUE" (or "-n VALUE"); false with *error set if the value is missing.
  bool take_value(const std::string& name, std::optional<std::string>* out, std::string* error);
  bool take_flag(const std::string& name);
  // Parses a taken value as a number; false with *error naming the option on failure.
  static bool to_double(const std::string& name, const std::string& text, double* out,
                        std::string* error);
  // The same within [lo, hi]: a number the float settings hold and the run can use (issue 22:
  // 1e39 overflowed a float, 1e20 of process noise ran and exited 0).
  static bool to_double_in(const std::string& name, const std::string& text, double lo, double hi,
                           double* out, std::string* error);
  // A whole number in [0, max], digits only (no sign, fraction or exponent: 0.5 and 1e300 are
  // refused, not rounded).
  static bool to_whole(const std::string& name, const std::string& text, unsigned long long max,
                       unsigned long long* out, std::string* error);
  // "a,b,,c" -> {a, b, c}: a list option's items, empty ones dropped.
  static std::vector<std::string> split_list(const std::string& text, char separator = ',');
  // What is left once options are taken: positionals, or an unknown option as an error.
  bool positionals(std::vector<std::string>* out, std::string* error) const;

 private:
  std::vector<std::string> items_;
};

}  // namespace suitkf::cli
