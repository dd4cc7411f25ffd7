#include "gpipm_sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "gpipm_sim/convex_hull.hpp"
#include "gpipm_sim/mesh_builders.hpp"
#include "gpipm_sim/mesh_io.hpp"

namespace gpipm::sim {

const WorldObject* World::find(int id) const {
  for (const auto& o : objects) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

WorldObject* World::find(int id) {
  for (auto& o : objects) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

int World::next_id() const {
  int id = 0;
  for (const auto& o : objects) id = std::max(id, o.id);
  for (const auto& r : removed) id = std::max(id, r.object.id);
  return id + 1;
}

namespace {

struct CachedMesh {
  std::shared_ptr<const TriangleMesh> mesh, hull;
};

// Mesh files are read once per process: a dataset renders the same YCB object hundreds of times.
CachedMesh cached_file_mesh(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, CachedMesh> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(path);
  if (it != cache.end()) return it->second;
  auto mesh = std::make_shared<TriangleMesh>(read_mesh(path));
  CachedMesh entry{mesh, std::make_shared<TriangleMesh>(convex_hull(*mesh))};
  cache.emplace(path, entry);
  return entry;
}

}  // namespace

void prepare(WorldObject& object) {
  if (object.mesh && object.hull) return;
  if (!object.mesh_file.empty()) {
    const CachedMesh c = cached_file_mesh(object.mesh_file);
    object.mesh = c.mesh;
    object.hull = c.hull;
    return;
  }
  auto mesh = std::make_shared<TriangleMesh>(make_model(object.model));
  object.hull = std::make_shared<TriangleMesh>(convex_hull(*mesh));
  object.mesh = std::move(mesh);
}

void prepare(World& world) {
  for (auto& o : world.objects) prepare(o);
}

TriangleMesh table_mesh(const Table& table) {
  TriangleMesh mesh = make_box({table.size.x(), table.size.y(), table.thickness},
                               {0.0, 0.0, table.height - 0.5 * table.thickness});
  mesh.colour = table.colour;
  return mesh;
}

Polygon2 object_footprint(const WorldObject& object) { return footprint(*object.hull, object.pose); }

double object_bottom(const WorldObject& object) {
  double bottom = std::numeric_limits<double>::infinity();
  for (const auto& v : object.hull->vertices) bottom = std::min(bottom, (object.pose * v.cast<double>()).z());
  return bottom;
}

std::vector<std::string> check_world(const World& world, double tolerance) {
  std::vector<std::string> problems;
  auto say = [&](const std::string& s) { problems.push_back(s); };
  const Eigen::Vector2d half = 0.5 * world.table.size;
  if (!(world.table.size.x() > 0 && world.table.size.y() > 0 && world.table.thickness > 0)) {
    say("table size and thickness must be positive");
  }
  std::set<int> ids;
  std::vector<Polygon2> outlines;
  for (const auto& o : world.objects) {
    std::ostringstream name;
    name << "object " << o.id << " (" << o.model.category << ")";
    if (o.id < 1) say(name.str() + ": id must be >= 1");
    if (!ids.insert(o.id).second) say(name.str() + ": id used twice");
    if (!o.mesh || !o.hull) {
      say(name.str() + ": not prepared (no mesh)");
      outlines.emplace_back();
      continue;
    }
    const double bottom = object_bottom(o);
    if (std::abs(bottom - world.table.height) > tolerance) {
      std::ostringstream s;
      s << name.str() << ": lowest point at z = " << bottom << " m, table top at " << world.table.height
        << " (" << (bottom > world.table.height ? "floating" : "sunk into the table") << ")";
      say(s.str());
    }
    const Polygon2 outline = object_footprint(o);
    const double edge = margin_inside_rectangle(outline, half);
    if (edge < -tolerance) {
      std::ostringstream s;
      s << name.str() << ": reaches " << -edge << " m over the table edge";
      say(s.str());
    }
    // The centre of mass must lie over the contact polygon (hull points on the table), or it would tip over.
    std::vector<Eigen::Vector2d> contact;
    const double contact_tolerance = std::max(tolerance, 5e-4);
    for (const auto& v : o.hull->vertices) {
      const Eigen::Vector3d p = o.pose * v.cast<double>();
      if (p.z() - bottom <= contact_tolerance) contact.push_back(p.head<2>());
    }
    const Polygon2 support = convex_hull_2d(contact);
    const Eigen::Vector2d com = (o.pose * centre_of_mass(*o.mesh)).head<2>();
    if (support.size() >= 3) {
      const Polygon2 point{com};
      // polygon_gap of a point and a polygon is positive when the point is outside.
      if (polygon_gap(support, point) > tolerance) say(name.str() + ": centre of mass is not over its support (it would tip)");
    } else {
      say(name.str() + ": rests on a point or an edge");
    }
    for (std::size_t k = 0; k < outlines.size(); ++k) {
      if (outlines[k].empty()) continue;
      const double gap = polygon_gap(outlines[k], outline);
      if (gap < -tolerance) {
        std::ostringstream s;
        s << name.str() << ": overlaps object " << world.objects[k].id << " by " << -gap << " m";
        say(s.str());
      }
    }
    outlines.push_back(outline);
  }
  for (const auto& r : world.removed) {
    if (ids.count(r.object.id)) say("object " + std::to_string(r.object.id) + " is both on the table and in bin " + r.bin);
  }
  return problems;
}

}  // namespace gpipm::sim
