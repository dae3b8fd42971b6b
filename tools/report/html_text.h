#pragma once
/// @file
/// Text made safe inside an HTML page (element content and quoted attributes).

#include <string>

namespace aerocosim {

inline std::string htmlText(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

}  // namespace aerocosim
