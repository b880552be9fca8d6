#include "effects/scene/level_set_file.hpp"

#include <openvdb/openvdb.h>

#include <cmath>
#include <stdexcept>

namespace plume {
namespace {

[[noreturn]] void refuse(const std::filesystem::path& path, const std::string& why) {
  throw std::runtime_error(path.string() + ": " + why);
}

openvdb::GridBase::Ptr read_grid(const std::filesystem::path& path, const std::string& name) {
  openvdb::initialize();
  openvdb::io::File file(path.string());
  try {
    file.open(false);  // no delayed loading: the file is read here and closed
  } catch (const openvdb::Exception& e) {
    refuse(path, std::string("not a readable OpenVDB file (") + e.what() + ")");
  }
  if (!file.hasGrid(name)) {
    std::string names;
    for (auto it = file.beginName(); it != file.endName(); ++it) names += (names.empty() ? "" : ", ") + *it;
    refuse(path, "no grid \"" + name + "\" (it has: " + (names.empty() ? "none" : names) + ")");
  }
  try {
    return file.readGrid(name);
  } catch (const openvdb::Exception& e) {
    refuse(path, std::string("cannot read grid \"") + name + "\" (" + e.what() + ")");
  }
}

// The voxel size, if the grid's index-to-world map is a uniform scale and a translation.
float uniform_voxel(const openvdb::math::Transform& transform) {
  if (!transform.isLinear() || !transform.hasUniformScale()) return 0.0f;
  const openvdb::Vec3d origin = transform.indexToWorld(openvdb::Vec3d(0.0));
  const double voxel = transform.voxelSize()[0];
  for (int a = 0; a < 3; ++a) {
    openvdb::Vec3d unit(0.0);
    unit[a] = 1.0;
    const openvdb::Vec3d axis = transform.indexToWorld(unit) - origin;
    for (int b = 0; b < 3; ++b) {
      const double expected = a == b ? voxel : 0.0;
      if (std::abs(axis[b] - expected) > 1e-9 * voxel) return 0.0f;
    }
  }
  return static_cast<float>(voxel);
}

}  // namespace

LevelSetLattice read_level_set(const std::filesystem::path& path, const std::string& name) {
  const openvdb::GridBase::Ptr base = read_grid(path, name);
  if (base->getGridClass() != openvdb::GRID_LEVEL_SET) {
    refuse(path, "grid \"" + name + "\" is not a level set (its class is " +
                     openvdb::GridBase::gridClassToString(base->getGridClass()) + ")");
  }
  const openvdb::FloatGrid::Ptr grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
  if (!grid) refuse(path, "grid \"" + name + "\" is not a float grid (it is " + base->valueType() + ")");
  LevelSetLattice lattice;
  lattice.voxel = uniform_voxel(grid->transform());
  if (!(lattice.voxel > 0.0f) || !std::isfinite(lattice.voxel)) {
    refuse(path, "grid \"" + name + "\" has a transform that rotates, stretches or is not linear");
  }
  openvdb::CoordBBox box = grid->evalActiveVoxelBoundingBox();
  if (box.empty()) refuse(path, "grid \"" + name + "\" has no active voxels");
  box.expand(2);
  const openvdb::Coord dim = box.dim();
  lattice.counts = {static_cast<std::size_t>(dim.x()), static_cast<std::size_t>(dim.y()),
                    static_cast<std::size_t>(dim.z())};
  const double samples = static_cast<double>(dim.x()) * dim.y() * dim.z();
  if (samples > static_cast<double>(kMostLevelSetSamples)) {
    refuse(path, "grid \"" + name + "\" spans " + std::to_string(dim.x()) + " x " + std::to_string(dim.y()) + " x " +
                     std::to_string(dim.z()) + " voxels, more than " + std::to_string(kMostLevelSetSamples));
  }
  const openvdb::Vec3d lower = grid->transform().indexToWorld(box.min());
  lattice.lower = Vec3f(static_cast<float>(lower.x()), static_cast<float>(lower.y()), static_cast<float>(lower.z()));
  lattice.samples.resize(static_cast<std::size_t>(samples));
  const auto access = grid->getConstAccessor();
  std::size_t next = 0;
  for (int z = box.min().z(); z <= box.max().z(); ++z) {
    for (int y = box.min().y(); y <= box.max().y(); ++y) {
      for (int x = box.min().x(); x <= box.max().x(); ++x) {
        const float phi = access.getValue(openvdb::Coord(x, y, z));
        if (!std::isfinite(phi)) refuse(path, "grid \"" + name + "\" holds a non-finite value");
        lattice.samples[next++] = phi;
      }
    }
  }
  return lattice;
}

}  // namespace plume
