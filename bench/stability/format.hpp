// bench/stability/format.hpp: text for the stability study's doc: printf
// into strings, numbers for prose, markdown table heads, lists, and claims
// made only when they hold.
#pragma once

#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "../measure.hpp"

namespace stability {

/// printf into a string, for text with several numbers (one: bench::format).
__attribute__((format(printf, 1, 2))) inline std::string strf(const char* format, ...) {
  va_list args;
  va_start(args, format);
  char buffer[1024];
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

/// A number for prose: enough digits to tell neighbours apart, no more.
inline std::string num(double x) { return std::isnan(x) ? "NaN" : bench::format("%.9g", x); }

/// A share as a percentage of a whole, "0%" for an empty whole.
inline std::string percent(std::size_t part, std::size_t whole, const char* spec = "%.1f%%") {
  return whole ? bench::format(spec, 100.0 * double(part) / double(whole)) : "0%";
}

/// A markdown table column: its label, and whether it holds numbers
/// (aligned right).
struct column {
  std::string label;
  bool numeric = false;
};

/// A markdown table's head row and separator row.
inline std::string table_head(const std::vector<column>& columns) {
  std::string head = "|", rule = "|";
  for (const column& c : columns) {
    head += ' ' + c.label + " |";
    rule += c.numeric ? "---:|" : "---|";
  }
  return head + '\n' + rule + '\n';
}

/// "a, b and c".
inline std::string listing(const std::vector<std::string>& items) {
  std::string s;
  for (std::size_t k = 0; k < items.size(); ++k)
    s += (k == 0 ? "" : k + 1 == items.size() ? " and " : ", ") + items[k];
  return s;
}

/// A claim about what happened, made only when it did: otherwise the
/// sentence that says what did.
inline std::string claim(bool happened, const std::string& said, const std::string& otherwise) {
  return happened ? said : otherwise;
}

} // namespace stability
