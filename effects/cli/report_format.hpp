#pragma once
// Small formatting shared by the reports of `plume simulate` and `plume check`.
#include <cstddef>
#include <cstdio>
#include <string>

namespace plume::cli {

// "0.48 MB", "120 MB": decimal megabytes, three significant digits.
inline std::string megabytes(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g MB", static_cast<double>(bytes) / 1e6);
  return text;
}

}  // namespace plume::cli
