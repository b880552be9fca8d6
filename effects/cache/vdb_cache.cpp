#include "effects/cache/vdb_cache.hpp"

#include <openvdb/openvdb.h>
#include <openvdb/points/PointConversion.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace plume {
namespace {

namespace points = openvdb::points;
using PositionArray = points::PointAttributeVector<openvdb::Vec3f>;

// A power of two near the edge of a cube that holds about eight of the layer's points, so
// leaves are neither empty nor crowded; clamped so voxel indices stay well inside int32.
double voxel_size(const CacheFrame& frame, std::size_t first, std::size_t last) {
  const std::size_t n = last - first;
  if (n == 0) return 1.0;
  const auto extent = [&](const std::vector<float>& column) {
    const auto [low, high] = std::minmax_element(column.begin() + static_cast<std::ptrdiff_t>(first),
                                                 column.begin() + static_cast<std::ptrdiff_t>(last));
    return static_cast<double>(*high) - static_cast<double>(*low);
  };
  const double volume = std::max(extent(frame.x), 1e-3) * std::max(extent(frame.y), 1e-3) * std::max(extent(frame.z), 1e-3);
  const double edge = std::cbrt(8.0 * volume / static_cast<double>(n));
  return std::exp2(std::clamp(std::round(std::log2(edge)), -8.0, 12.0));
}

template <class Value>
void add_attribute(points::PointDataGrid& grid, const openvdb::tools::PointIndexGrid& index, const char* name,
                   const std::vector<Value>& values) {
  points::appendAttribute<Value>(grid.tree(), name);
  const points::PointAttributeVector<Value> wrapper(values);
  points::populateAttribute<points::PointDataTree, openvdb::tools::PointIndexTree, points::PointAttributeVector<Value>>(
      grid.tree(), index.tree(), name, wrapper);
}

openvdb::GridBase::Ptr layer_grid(const CacheFrame& frame, std::size_t layer) {
  const std::size_t first = frame.layer_start[layer], last = frame.layer_start[layer + 1];
  std::vector<openvdb::Vec3f> position, velocity, colour;
  std::vector<float> alpha, size, age;
  std::vector<std::int64_t> id;
  for (std::size_t i = first; i < last; ++i) {
    position.emplace_back(frame.x[i], frame.y[i], frame.z[i]);
    velocity.emplace_back(frame.vx[i], frame.vy[i], frame.vz[i]);
    colour.emplace_back(frame.red[i], frame.green[i], frame.blue[i]);
    alpha.push_back(frame.alpha[i]);
    size.push_back(frame.size[i]);
    age.push_back(frame.age[i]);
    id.push_back(static_cast<std::int64_t>(frame.id[i]));
  }
  const PositionArray positions(position);
  const openvdb::math::Transform::Ptr transform =
      openvdb::math::Transform::createLinearTransform(voxel_size(frame, first, last));
  const auto index = openvdb::tools::createPointIndexGrid<openvdb::tools::PointIndexGrid>(positions, *transform);
  const auto grid = points::createPointDataGrid<points::NullCodec, points::PointDataGrid>(*index, positions, *transform);
  add_attribute(*grid, *index, "v", velocity);
  add_attribute(*grid, *index, "Cd", colour);
  add_attribute(*grid, *index, "Alpha", alpha);
  add_attribute(*grid, *index, "pscale", size);
  add_attribute(*grid, *index, "age", age);
  add_attribute(*grid, *index, "id", id);
  grid->setName(frame.layers[layer]);
  grid->insertMeta("effect", openvdb::StringMetadata(frame.effect));
  grid->insertMeta("step", openvdb::Int64Metadata(static_cast<std::int64_t>(frame.step)));
  grid->insertMeta("time", openvdb::DoubleMetadata(frame.time));
  return grid;
}

}  // namespace

void write_vdb(const CacheFrame& frame, const std::string& path) {
  static std::once_flag initialised;
  std::call_once(initialised, [] { openvdb::initialize(); });
  openvdb::GridPtrVec grids;
  for (std::size_t layer = 0; layer < frame.layers.size(); ++layer) grids.push_back(layer_grid(frame, layer));
  try {
    openvdb::io::File file(path);
    file.write(grids);
    file.close();
  } catch (const openvdb::Exception& error) {
    throw std::runtime_error(error.what());
  }
}

}  // namespace plume
