#include "io/csv_merge.h"

#include <sstream>
#include <vector>

namespace mtc::io {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

std::string key_of(const std::string& row) { return row.substr(0, row.find(',')); }

}  // namespace

std::string merge_csv_rows(const std::string& existing, const std::string& fresh) {
  std::vector<std::string> old = lines_of(existing), add = lines_of(fresh);
  if (old.empty() || add.empty() || old[0] != add[0]) return fresh;
  std::vector<bool> used(add.size(), false);
  std::string out = add[0] + "\n";
  for (size_t i = 1; i < old.size(); ++i) {
    std::string row = old[i];
    for (size_t j = 1; j < add.size(); ++j) {
      if (!used[j] && key_of(add[j]) == key_of(row)) row = add[j], used[j] = true;
    }
    out += row + "\n";
  }
  for (size_t j = 1; j < add.size(); ++j) {
    if (!used[j]) out += add[j] + "\n";
  }
  return out;
}

}  // namespace mtc::io
