#pragma once
/// @file
/// A table for the terminal whose columns are as wide as their widest cell, header included:
/// nothing is cut. The first `left` columns are left-aligned (names), the rest right-aligned
/// (numbers).

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace aerocosim {

class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header, std::size_t left = 1) : rows_{std::move(header)}, left_(left) {}
  /// A row; a shorter one leaves its last cells empty, a longer one runs on past the header
  /// (its extra cells as text: an error message).
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }

  void print(std::FILE* out = stdout) const {
    std::vector<std::size_t> width(rows_[0].size(), 0);
    for (const auto& r : rows_)
      for (std::size_t c = 0; c < std::min(r.size(), width.size()); ++c) width[c] = std::max(width[c], r[c].size());
    for (const auto& r : rows_) {
      std::string line;
      for (std::size_t c = 0; c < r.size(); ++c) {
        if (c > 0) line += "  ";
        const std::size_t pad = c < width.size() && r[c].size() < width[c] ? width[c] - r[c].size() : 0;
        if (c < left_ || c >= width.size())
          line += r[c] + std::string(c + 1 < r.size() ? pad : 0, ' ');
        else
          line += std::string(pad, ' ') + r[c];
      }
      std::fprintf(out, "%s\n", line.c_str());
    }
  }

 private:
  std::vector<std::vector<std::string>> rows_;
  std::size_t left_;
};

}  // namespace aerocosim
