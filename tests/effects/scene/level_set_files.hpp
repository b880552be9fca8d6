#pragma once
// OpenVDB files for the signed-distance collider's tests and benchmark, written with
// OpenVDB's own level-set tools: in one file of its own, as OpenVDB's templates are slow to
// compile.
#include <filesystem>
#include <string>

#include "core/vec3.hpp"

namespace plume::test {

// A narrow-band level set of the sphere |x - centre| = radius, voxels of `voxel` metres.
void write_sphere_level_set(const std::filesystem::path& file, const std::string& grid, const Vec3f& centre,
                            float radius, float voxel);
// A narrow-band level set of the box [lower, upper].
void write_box_level_set(const std::filesystem::path& file, const std::string& grid, const Vec3f& lower,
                         const Vec3f& upper, float voxel);
// Grids that are not float level sets: a float fog volume and a vector grid of class level set.
void write_fog_volume(const std::filesystem::path& file, const std::string& grid);
void write_vector_level_set(const std::filesystem::path& file, const std::string& grid);

}  // namespace plume::test
