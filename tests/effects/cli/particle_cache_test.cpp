// plume simulate --cache: the files read back, each by a reader that is not Plume's
// (OpenVDB's own for .vdb, a PLY and a VTK XML parser written here from the formats'
// specifications), agree to the bit with a --dump CSV of the same steps.
#include <openvdb/openvdb.h>
#include <openvdb/points/PointDataGrid.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "tests/effects/plume_program.hpp"

namespace plume {
namespace {

using testing_support::lines_of;
using testing_support::PlumeProgram;
using testing_support::ProgramRun;
using testing_support::read_file;

const std::string kFireworks = testing_support::scene_path("fireworks.json");
const std::string kSmoke = testing_support::scene_path("smoke.json");

// One particle as both the dump and a cache hold it.
struct Particle {
  std::uint64_t id = 0;
  float x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0;
  bool operator==(const Particle&) const = default;
};

// A layer's particles at one step, by label ("show" or "show/sparks", as the dump names it).
using Layers = std::map<std::string, std::vector<Particle>>;

template <class T>
T number(std::string_view text) {
  T value{};
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

// step,time,effect,id,x,y,z,vx,vy,vz rows of `step`.
Layers dump_at(const std::string& csv, std::uint64_t step) {
  Layers layers;
  for (const std::string& line : lines_of(csv)) {
    std::vector<std::string_view> field;
    std::string_view rest = line;
    for (std::size_t comma; (comma = rest.find(',')) != std::string_view::npos; rest.remove_prefix(comma + 1)) {
      field.push_back(rest.substr(0, comma));
    }
    field.push_back(rest);
    if (field.size() != 10 || field[0] == "step" || number<std::uint64_t>(field[0]) != step) continue;
    layers[std::string(field[2])].push_back({number<std::uint64_t>(field[3]), number<float>(field[4]),
                                             number<float>(field[5]), number<float>(field[6]), number<float>(field[7]),
                                             number<float>(field[8]), number<float>(field[9])});
  }
  return layers;
}

// The dump's label of layer `layer` of an effect of `layers` layers.
std::string label(const std::string& effect, const std::string& layer, std::size_t layers) {
  return layers == 1 ? effect : effect + "/" + layer;
}

// A PLY file read from its header: every vertex property by name, as doubles.
struct PlyFile {
  std::size_t vertices = 0;
  std::vector<std::string> layer_names;
  std::map<std::string, std::vector<double>> property;
};

PlyFile read_ply(const std::string& bytes) {
  PlyFile ply;
  const std::size_t end = bytes.find("end_header\n");
  EXPECT_NE(end, std::string::npos);
  std::vector<std::pair<std::string, std::string>> properties;  // type, name
  for (const std::string& line : lines_of(bytes.substr(0, end))) {
    std::smatch m;
    if (std::regex_match(line, m, std::regex("element vertex (\\d+)"))) ply.vertices = std::stoul(m[1]);
    if (std::regex_match(line, m, std::regex("property (\\w+) (\\w+)"))) properties.emplace_back(m[1], m[2]);
    if (std::regex_match(line, m, std::regex("comment layer (\\d+) (.*)"))) ply.layer_names.push_back(m[2]);
    if (line.rfind("format", 0) == 0) {
      EXPECT_EQ(line, "format binary_little_endian 1.0");
    }
  }
  const std::map<std::string, std::size_t> sizes = {{"float", 4}, {"double", 8}, {"uchar", 1}, {"uint", 4}};
  const char* at = bytes.data() + end + std::strlen("end_header\n");
  for (std::size_t v = 0; v < ply.vertices; ++v) {
    for (const auto& [type, name] : properties) {
      double value = 0;
      if (type == "float") { float f; std::memcpy(&f, at, 4); value = f; }
      if (type == "double") std::memcpy(&value, at, 8);
      if (type == "uchar") value = static_cast<unsigned char>(*at);
      ply.property[name].push_back(value);
      at += sizes.at(type);
    }
  }
  EXPECT_EQ(at, bytes.data() + bytes.size()) << "bytes after the last vertex";
  return ply;
}

// Particles of layer `layer` from columns of doubles (exact for floats and ids < 2^53).
std::vector<Particle> particles_of(const std::map<std::string, std::vector<double>>& c, std::size_t rows,
                                   const std::vector<double>& layer_of, std::size_t layer) {
  std::vector<Particle> out;
  for (std::size_t i = 0; i < rows; ++i) {
    if (layer_of[i] != static_cast<double>(layer)) continue;
    out.push_back({static_cast<std::uint64_t>(c.at("id")[i]), static_cast<float>(c.at("x")[i]),
                   static_cast<float>(c.at("y")[i]), static_cast<float>(c.at("z")[i]),
                   static_cast<float>(c.at("vx")[i]), static_cast<float>(c.at("vy")[i]),
                   static_cast<float>(c.at("vz")[i])});
  }
  return out;
}

// A .vtp's appended arrays by name, as doubles with their component count, and its layers.
struct VtpFile {
  std::size_t points = 0;
  std::vector<std::string> layer_names;
  std::map<std::string, std::vector<double>> array;
};

VtpFile read_vtp(const std::string& bytes) {
  VtpFile vtp;
  const std::size_t data = bytes.find("<AppendedData encoding=\"raw\">");
  EXPECT_NE(data, std::string::npos);
  const std::size_t base = bytes.find('_', data) + 1;
  const std::string xml = bytes.substr(0, data);
  std::smatch m;
  EXPECT_TRUE(std::regex_search(xml, m, std::regex("NumberOfPoints=\"(\\d+)\"")));
  vtp.points = std::stoul(m[1]);
  const std::regex layer("layer (\\d+) ([^,]*?)(,| -->)");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), layer); it != std::sregex_iterator(); ++it) {
    vtp.layer_names.push_back((*it)[2]);
  }
  const std::regex declaration(
      "<DataArray type=\"(\\w+)\" Name=\"(\\w+)\" NumberOfComponents=\"(\\d)\" format=\"appended\" offset=\"(\\d+)\"/>");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), declaration); it != std::sregex_iterator(); ++it) {
    const std::string type = (*it)[1], name = (*it)[2];
    const std::size_t offset = base + std::stoul((*it)[4]);
    std::uint64_t count = 0;
    std::memcpy(&count, bytes.data() + offset, 8);
    const char* at = bytes.data() + offset + 8;
    std::vector<double>& values = vtp.array[name];
    const std::size_t size = type == "Float32" ? 4 : type == "UInt8" ? 1 : 8;
    for (std::size_t k = 0; k < count / size; ++k, at += size) {
      if (type == "Float32") { float f; std::memcpy(&f, at, 4); values.push_back(f); }
      if (type == "UInt64") { std::uint64_t u; std::memcpy(&u, at, 8); values.push_back(static_cast<double>(u)); }
      if (type == "Int64") { std::int64_t s; std::memcpy(&s, at, 8); values.push_back(static_cast<double>(s)); }
      if (type == "UInt8") values.push_back(static_cast<unsigned char>(*at));
    }
  }
  return vtp;
}

class CacheCli : public PlumeProgram {
 protected:
  // Simulates `scene` for `steps`, caching every `every` steps in `format` and dumping the
  // same steps; returns the dump.
  std::string run_cached(const std::string& scene, int steps, int every, const std::string& format) {
    const ProgramRun run = plume("simulate '" + scene + "' --steps " + std::to_string(steps) + " --cache '" +
                                 work("cache") + "' --cache-format " + format + " --cache-every " +
                                 std::to_string(every) + " --dump-every " + std::to_string(every) + " --dump '" +
                                 work("dump.csv") + "'");
    EXPECT_EQ(run.status, 0) << run.err;
    return read_file(work("dump.csv"));
  }
  std::string cached(const std::string& name) const { return work("cache/" + name); }
};

TEST_F(CacheCli, PlyFramesEqualTheDumpToTheBit) {
  const std::string csv = run_cached(kFireworks, 480, 160, "ply");
  bool sparks_seen = false;
  for (std::uint64_t frame = 0; frame <= 3; ++frame) {
    char name[32];
    std::snprintf(name, sizeof name, "show.%04llu.ply", static_cast<unsigned long long>(frame));
    const PlyFile ply = read_ply(read_file(cached(name)));
    const Layers dump = dump_at(csv, frame * 160);
    std::size_t rows = 0;
    for (std::size_t l = 0; l < ply.layer_names.size(); ++l) {
      const std::string key = label("show", ply.layer_names[l], 2);
      EXPECT_EQ(particles_of(ply.property, ply.vertices, ply.property.at("layer"), l), dump.at(key)) << name << " " << key;
      rows += dump.at(key).size();
      sparks_seen |= ply.layer_names[l] == "sparks";
    }
    std::size_t dumped = 0;
    for (const auto& [key, particles] : dump) dumped += key.rfind("show", 0) == 0 ? particles.size() : 0;
    EXPECT_EQ(rows, dumped) << name << ": every live particle is in the cache";
    EXPECT_EQ(rows, ply.vertices);
  }
  EXPECT_TRUE(sparks_seen) << "the run reaches the shells' bursts";
}

TEST_F(CacheCli, VtkFramesEqualTheDumpAndThePvdListsThem) {
  const std::string csv = run_cached(kSmoke, 240, 120, "vtk");
  const std::string pvd = read_file(cached("chimney.pvd"));
  for (std::uint64_t frame = 0; frame <= 2; ++frame) {
    char name[32];
    std::snprintf(name, sizeof name, "chimney.%04llu.vtp", static_cast<unsigned long long>(frame));
    EXPECT_NE(pvd.find(std::string("file=\"") + name + "\""), std::string::npos) << pvd;
    const VtpFile vtp = read_vtp(read_file(cached(name)));
    if (frame == 0) {
      // Before the chimney's first puff: an empty frame, as the dump is.
      EXPECT_EQ(vtp.points, 0u);
      EXPECT_TRUE(dump_at(csv, 0).empty());
      continue;
    }
    ASSERT_EQ(vtp.layer_names, std::vector<std::string>{"smoke"});
    std::map<std::string, std::vector<double>> columns;
    for (std::size_t i = 0; i < vtp.points; ++i) {
      for (int k = 0; k < 3; ++k) {
        columns[std::string(1, "xyz"[k])].push_back(vtp.array.at("position")[3 * i + k]);
        columns["v" + std::string(1, "xyz"[k])].push_back(vtp.array.at("velocity")[3 * i + k]);
      }
    }
    columns["id"] = vtp.array.at("id");
    EXPECT_EQ(particles_of(columns, vtp.points, vtp.array.at("layer"), 0), dump_at(csv, frame * 120)["chimney"]) << name;
    // Every point is one vertex cell.
    ASSERT_EQ(vtp.array.at("offsets").size(), vtp.points);
    EXPECT_EQ(vtp.array.at("offsets").back(), static_cast<double>(vtp.points));
  }
}

TEST_F(CacheCli, VdbPointsReadByOpenVdbEqualTheDump) {
  const std::string csv = run_cached(kFireworks, 400, 200, "vdb");
  openvdb::initialize();
  for (std::uint64_t frame = 1; frame <= 2; ++frame) {
    char name[32];
    std::snprintf(name, sizeof name, "show.%04llu.vdb", static_cast<unsigned long long>(frame));
    openvdb::io::File file(cached(name));
    file.open();
    const openvdb::GridPtrVecPtr grids = file.getGrids();
    file.close();
    const Layers dump = dump_at(csv, frame * 200);
    for (const openvdb::GridBase::Ptr& base : *grids) {
      const auto grid = openvdb::gridPtrCast<openvdb::points::PointDataGrid>(base);
      ASSERT_TRUE(grid) << base->getName();
      std::vector<Particle> read;
      for (auto leaf = grid->tree().cbeginLeaf(); leaf; ++leaf) {
        const openvdb::points::AttributeHandle<openvdb::Vec3f> p(leaf->constAttributeArray("P"));
        const openvdb::points::AttributeHandle<openvdb::Vec3f> v(leaf->constAttributeArray("v"));
        const openvdb::points::AttributeHandle<std::int64_t> id(leaf->constAttributeArray("id"));
        for (auto index = leaf->beginIndexOn(); index; ++index) {
          const openvdb::Vec3d world = grid->transform().indexToWorld(p.get(*index) + index.getCoord().asVec3d());
          const openvdb::Vec3f velocity = v.get(*index);
          read.push_back({static_cast<std::uint64_t>(id.get(*index)), static_cast<float>(world.x()),
                          static_cast<float>(world.y()), static_cast<float>(world.z()), velocity.x(), velocity.y(),
                          velocity.z()});
        }
      }
      std::sort(read.begin(), read.end(), [](const Particle& a, const Particle& b) { return a.id < b.id; });
      EXPECT_EQ(read, dump.at(label("show", grid->getName(), 2))) << name << " " << grid->getName();
    }
    EXPECT_FALSE(grids->empty());
  }
}

TEST_F(CacheCli, FilesAreTheSameAtOneAndTwoThreads) {
  for (const char* threads : {"1", "2"}) {
    ASSERT_EQ(plume("simulate '" + kFireworks + "' --steps 300 --threads " + threads + " --cache '" +
                    work(std::string("t") + threads) + "' --cache-format ply --cache-every 300")
                  .status,
              0);
  }
  EXPECT_EQ(read_file(work("t1/show.0001.ply")), read_file(work("t2/show.0001.ply")));
  EXPECT_FALSE(read_file(work("t1/show.0001.ply")).empty());
}

TEST_F(CacheCli, AFrameThatCannotBeWrittenLeavesNoFileUnderItsName) {
  // A file size limit of 8 KiB (SIGXFSZ ignored, so the write fails with EFBIG): frame 0
  // is a header alone, frame 1 holds hundreds of sparks.
  const ProgramRun run = plume("simulate '" + kFireworks + "' --steps 480 --cache '" + work("cache") +
                                   "' --cache-format ply --cache-every 480",
                               testing_support::size_limit(16));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("cache/show.0001.ply\": File too large"), std::string::npos) << run.err;
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(work("cache"))) {
    files.push_back(entry.path().filename().string());
  }
  EXPECT_EQ(files, std::vector<std::string>{"show.0000.ply"}) << "no partial frame, no temporary left";
}

TEST_F(CacheCli, BadOptionsAndFoldersAreRefused) {
  ProgramRun run = plume("simulate '" + kSmoke + "' --steps 1 --cache '" + work("c") + "' --cache-format obj");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "plume: --cache-format: expected vdb, ply or vtk, got \"obj\"\n");
  run = plume("simulate '" + kSmoke + "' --steps 1 --cache-every 4");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "plume: --cache-every needs --cache DIR\n");
  write("taken", "a file, not a folder");
  run = plume("simulate '" + kSmoke + "' --steps 1 --cache '" + work("taken") + "'");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("taken"), std::string::npos) << run.err;
  EXPECT_EQ(read_file(work("taken")), "a file, not a folder");
}

}  // namespace
}  // namespace plume
