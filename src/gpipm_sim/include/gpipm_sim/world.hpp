#pragma once
// A table and the objects resting on it, in the world frame: x across the table, y away from the viewer's side,
// z up; the table is centred on the origin and its top is at z = table.height.
#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

#include "gpipm_sim/footprint.hpp"
#include "gpipm_sim/parametric_models.hpp"
#include "gpipm_sim/triangle_mesh.hpp"

namespace gpipm::sim {

struct Table {
  Eigen::Vector2d size{1.2, 0.8};  // metres, x by y
  double height = 0.75;            // top surface above the floor
  double thickness = 0.03;
  Rgb8 colour{150, 110, 75};
};

struct WorldObject {
  int id = 0;             // >= 1: 0 is the table in id images, -1 nothing
  ModelInstance model;    // category always; parameters and colour for parametric models
  std::string mesh_file;  // when not empty the mesh is read from this file (PLY/OBJ) instead of built
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // model frame -> world
  // Built from model / mesh_file by prepare(); shared between copies of a world, never serialised.
  std::shared_ptr<const TriangleMesh> mesh;
  std::shared_ptr<const TriangleMesh> hull;
};

// An object the operator took off the table, and where it went.
struct BinnedObject {
  WorldObject object;
  std::string bin;
};

struct World {
  std::string name;
  uint64_t seed = 0;
  Table table;
  std::vector<WorldObject> objects;
  std::vector<BinnedObject> removed;

  const WorldObject* find(int id) const;
  WorldObject* find(int id);
  int next_id() const;  // one more than any id used so far, on the table or in a bin
};

// Builds (or takes from a per-process cache, for files) the mesh and convex hull of the object. Throws ModelError
// or MeshError.
void prepare(WorldObject& object);
void prepare(World& world);

// The table as a mesh in the world frame (a box whose top is at table.height).
TriangleMesh table_mesh(const Table& table);

// The object's footprint on the table (from its hull and pose); the object must be prepared.
Polygon2 object_footprint(const WorldObject& object);
// Lowest point of the object in the world frame; the object must be prepared.
double object_bottom(const WorldObject& object);

// What is physically wrong with the world, one sentence each (empty = consistent): objects not resting on the
// table (lowest point off the top by more than `tolerance`), overlapping footprints (more than `tolerance`), parts
// hanging over the edge, centre of mass not over the support, duplicate or invalid ids. Prepares nothing: every
// object must be prepared.
std::vector<std::string> check_world(const World& world, double tolerance = 1e-4);

}  // namespace gpipm::sim
