#pragma once
// Reading a level set from an OpenVDB file into Plume's own lattice, once, at scene load,
// so that no step calls OpenVDB (core/colliders/level_set.hpp). The only file of the engine
// that includes OpenVDB: its templates are slow to compile.
#include <filesystem>
#include <string>

#include "core/colliders/level_set.hpp"

namespace plume {

// The float grid `grid` of class level set, sampled densely over its active voxels' box
// padded by two voxels (so the box's faces hold the band's outside value). Its transform
// must be a uniform scale and a translation. Throws std::runtime_error with a message that
// names the file: unreadable, not a .vdb, no such grid (the grids it has are listed), not a
// level set, not float, a transform that rotates or stretches, no active voxels, non-finite
// values, or a box of more than kMostLevelSetSamples samples.
LevelSetLattice read_level_set(const std::filesystem::path& path, const std::string& grid);

inline constexpr std::size_t kMostLevelSetSamples = std::size_t{1} << 26;  // 256 MB of floats

}  // namespace plume
