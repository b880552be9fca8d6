#include "tests/effects/scene/level_set_files.hpp"

#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/MeshToVolume.h>

namespace plume::test {
namespace {

void write(const std::filesystem::path& file, const openvdb::GridBase::Ptr& grid, const std::string& name) {
  grid->setName(name);
  openvdb::io::File out(file.string());
  out.write(openvdb::GridPtrVec{grid});
  out.close();
}

openvdb::Vec3d vdb(const Vec3f& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

void write_sphere_level_set(const std::filesystem::path& file, const std::string& grid, const Vec3f& centre,
                            float radius, float voxel) {
  openvdb::initialize();
  write(file, openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(radius, openvdb::Vec3f(vdb(centre)), voxel),
        grid);
}

void write_box_level_set(const std::filesystem::path& file, const std::string& grid, const Vec3f& lower,
                         const Vec3f& upper, float voxel) {
  openvdb::initialize();
  const openvdb::math::Transform::Ptr transform = openvdb::math::Transform::createLinearTransform(voxel);
  write(file,
        openvdb::tools::createLevelSetBox<openvdb::FloatGrid>(openvdb::BBoxd(vdb(lower), vdb(upper)), *transform),
        grid);
}

void write_fog_volume(const std::filesystem::path& file, const std::string& grid) {
  openvdb::initialize();
  const openvdb::FloatGrid::Ptr fog = openvdb::FloatGrid::create(0.0f);
  fog->tree().setValue(openvdb::Coord(0, 0, 0), 1.0f);
  fog->setGridClass(openvdb::GRID_FOG_VOLUME);
  write(file, fog, grid);
}

void write_vector_level_set(const std::filesystem::path& file, const std::string& grid) {
  openvdb::initialize();
  const openvdb::Vec3SGrid::Ptr vectors = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
  vectors->tree().setValue(openvdb::Coord(0, 0, 0), openvdb::Vec3s(1.0f));
  vectors->setGridClass(openvdb::GRID_LEVEL_SET);
  write(file, vectors, grid);
}

}  // namespace plume::test
