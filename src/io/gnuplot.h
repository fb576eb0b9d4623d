#pragma once
// Helpers for the gnuplot scripts mtc writes beside its figures.
#include <string>

namespace mtc::io {

// Text for a gnuplot single-quoted string: a quote is escaped by doubling it.
inline std::string gnuplot_escape(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out;
}

}  // namespace mtc::io
