#include "effects/scene/text_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include <plume/scene_error.hpp>

namespace plume {

std::string read_text_file(const std::filesystem::path& path, std::string_view what) {
  const auto unreadable = [&] {
    return SceneError("cannot read " + std::string(what) + " file \"" + path.string() + "\": " + std::strerror(errno));
  };
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) throw unreadable();
  std::string text;
  char buffer[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) text.append(buffer, got);
  // A directory opens fine and fails on the first read (EISDIR).
  if (std::ferror(file.get())) throw unreadable();
  return text;
}

}  // namespace plume
