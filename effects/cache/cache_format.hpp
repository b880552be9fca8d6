#pragma once
// The particle cache formats and their file extensions.
#include <optional>
#include <string_view>

namespace plume {

enum class CacheFormat {
  vdb,  // OpenVDB points (.vdb): Houdini
  ply,  // binary PLY (.ply): Blender
  vtk,  // VTK XML PolyData (.vtp) with a .pvd collection: ParaView
};

[[nodiscard]] constexpr std::optional<CacheFormat> parse_cache_format(std::string_view name) noexcept {
  if (name == "vdb") return CacheFormat::vdb;
  if (name == "ply") return CacheFormat::ply;
  if (name == "vtk") return CacheFormat::vtk;
  return std::nullopt;
}

[[nodiscard]] constexpr std::string_view extension(CacheFormat format) noexcept {
  switch (format) {
    case CacheFormat::vdb: return "vdb";
    case CacheFormat::ply: return "ply";
    case CacheFormat::vtk: return "vtp";
  }
  return "";
}

}  // namespace plume
