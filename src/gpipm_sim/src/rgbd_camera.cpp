#include "gpipm_sim/rgbd_camera.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace gpipm::sim {

RgbdCamera::RgbdCamera(CameraIntrinsics intrinsics, Eigen::Isometry3d world_T_camera, DepthNoiseOptions noise,
                       uint64_t seed)
    : intrinsics_(intrinsics), pose_(world_T_camera), noise_(noise), random_(seed), rasteriser_(intrinsics) {}

namespace {

struct DrawnMesh {
  const TriangleMesh* mesh;
  int32_t object_id;
  int32_t first_triangle;
  const std::vector<Eigen::Vector3f>* camera_vertices;
  // Mesh files without colours (the YCB scans) are painted in the object's colour.
  bool use_object_colour = false;
  Rgb8 object_colour;
};

// The table, then every object, in the camera frame; `camera_vertices` (one per drawn mesh) keeps the storage
// from frame to frame.
std::vector<DrawnMesh> place_meshes(const World& world, const TriangleMesh& table,
                                    const Eigen::Isometry3d& camera_T_world,
                                    std::vector<std::vector<Eigen::Vector3f>>& camera_vertices) {
  std::vector<DrawnMesh> drawn;
  drawn.reserve(world.objects.size() + 1);
  int32_t next = 0;
  if (camera_vertices.size() < world.objects.size() + 1) camera_vertices.resize(world.objects.size() + 1);
  const auto add = [&](const TriangleMesh& mesh, int32_t id, const Eigen::Isometry3d& world_T_model,
                       const WorldObject* object) {
    std::vector<Eigen::Vector3f>& vertices = camera_vertices[drawn.size()];
    DrawnMesh d{&mesh, id, next, &vertices, false, {}};
    if (object && !object->mesh_file.empty() && mesh.face_colours.empty()) {
      d.use_object_colour = true;
      d.object_colour = object->model.colour;
    }
    const Eigen::Isometry3f camera_T_model = (camera_T_world * world_T_model).cast<float>();
    vertices.resize(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) vertices[i] = camera_T_model * mesh.vertices[i];
    next += static_cast<int32_t>(mesh.faces.size());
    drawn.push_back(d);
  };
  add(table, kTableId, Eigen::Isometry3d::Identity(), nullptr);
  for (const auto& o : world.objects) add(*o.mesh, o.id, o.pose, &o);
  return drawn;
}

// Colour, object id and depth of every pixel a triangle covers, and the cosine of the ray's incidence on it (for
// the depth noise). Light from above and behind the viewer, in the camera frame.
class PixelShader {
 public:
  PixelShader(const std::vector<DrawnMesh>& drawn, const CameraIntrinsics& intrinsics,
              const Eigen::Isometry3d& camera_T_world)
      : drawn_(drawn),
        light_((camera_T_world.linear() * Eigen::Vector3d(0.3, -0.6, 1.0).normalized()).cast<float>()),
        fx_(static_cast<float>(intrinsics.fx)), fy_(static_cast<float>(intrinsics.fy)),
        cx_(static_cast<float>(intrinsics.cx)), cy_(static_cast<float>(intrinsics.cy)) {}

  void shade(int u, int v, std::size_t i, const DepthBuffer& buffer, RgbdFrame& frame,
             std::vector<float>& cos_incidence) const {
    const int32_t t = buffer.triangle[i];
    if (t < 0) return;
    // The mesh the triangle belongs to: the last one starting at or before t.
    const auto it = std::upper_bound(drawn_.begin(), drawn_.end(), t,
                                     [](int32_t id, const DrawnMesh& d) { return id < d.first_triangle; }) - 1;
    const std::size_t f = static_cast<std::size_t>(t - it->first_triangle);
    const Face& face = it->mesh->faces[f];
    const std::vector<Eigen::Vector3f>& vertices = *it->camera_vertices;
    const Eigen::Vector3f& a = vertices[face[0]];
    Eigen::Vector3f normal = (vertices[face[1]] - a).cross(vertices[face[2]] - a);
    const float len = normal.norm();
    normal = len > 0 ? Eigen::Vector3f(normal / len) : Eigen::Vector3f(0, 0, -1);
    const Eigen::Vector3f ray = Eigen::Vector3f((u - cx_) / fx_, (v - cy_) / fy_, 1.0f).normalized();
    if (normal.dot(ray) > 0) normal = -normal;  // the side facing the camera
    cos_incidence[i] = -normal.dot(ray);
    const float shade = 0.3f + 0.7f * std::max(0.0f, normal.dot(light_));
    const Rgb8 base = it->use_object_colour ? it->object_colour : it->mesh->face_colour(f);
    frame.colour[i] = {static_cast<uint8_t>(std::min(255.0f, base.r * shade)),
                       static_cast<uint8_t>(std::min(255.0f, base.g * shade)),
                       static_cast<uint8_t>(std::min(255.0f, base.b * shade))};
    frame.object_id[i] = it->object_id;
    frame.depth[i] = 1.0f / buffer.inverse_depth[i];
  }

 private:
  const std::vector<DrawnMesh>& drawn_;
  const Eigen::Vector3f light_;
  const float fx_, fy_, cx_, cy_;
};

// The organised cloud of the frame's depth and colour (NaN where there is no depth).
void fill_cloud(RgbdFrame& frame, const CameraIntrinsics& intrinsics) {
  const int w = intrinsics.width, h = intrinsics.height;
  const float fx = static_cast<float>(intrinsics.fx), fy = static_cast<float>(intrinsics.fy);
  const float cx = static_cast<float>(intrinsics.cx), cy = static_cast<float>(intrinsics.cy);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  frame.cloud.width = static_cast<uint32_t>(w);
  frame.cloud.height = static_cast<uint32_t>(h);
  frame.cloud.points.resize(static_cast<std::size_t>(w) * h);
  bool dense = true;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      CloudPoint& p = frame.cloud.points[i];
      const float z = frame.depth[i];
      p.r = frame.colour[i].r;
      p.g = frame.colour[i].g;
      p.b = frame.colour[i].b;
      if (std::isnan(z)) {
        p.x = p.y = p.z = nan;
        dense = false;
        continue;
      }
      p.x = (u - cx) * z / fx;
      p.y = (v - cy) * z / fy;
      p.z = z;
    }
  }
  frame.cloud.is_dense = dense;
}

}  // namespace

RgbdFrame RgbdCamera::render(const World& world) {
  RgbdFrame frame;
  render(world, frame);
  return frame;
}

void RgbdCamera::render(const World& input, RgbdFrame& frame) {
  const auto start = std::chrono::steady_clock::now();
  const World* world = &input;
  World prepared;
  if (std::any_of(input.objects.begin(), input.objects.end(), [](const WorldObject& o) { return !o.mesh; })) {
    prepared = input;
    prepare(prepared);
    world = &prepared;
  }
  const int w = intrinsics_.width, h = intrinsics_.height;
  const Eigen::Isometry3d camera_T_world = pose_.inverse();
  const TriangleMesh table = table_mesh(world->table);
  const std::vector<DrawnMesh> drawn = place_meshes(*world, table, camera_T_world, camera_vertices_);
  buffer_.reset(w, h);
  for (const auto& d : drawn) rasteriser_.draw(*d.camera_vertices, d.mesh->faces, d.first_triangle, buffer_);

  frame.intrinsics = intrinsics_;
  frame.world_T_camera = pose_;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  frame.depth.assign(n, std::numeric_limits<float>::quiet_NaN());
  frame.colour.assign(n, Rgb8{0, 0, 0});
  frame.object_id.assign(n, kNoObject);
  cos_incidence_.assign(n, 1.0f);
  const PixelShader shader(drawn, intrinsics_, camera_T_world);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) shader.shade(u, v, static_cast<std::size_t>(v) * w + u, buffer_, frame, cos_incidence_);
  apply_depth_noise(noise_, w, h, frame.depth, cos_incidence_, random_);
  fill_cloud(frame, intrinsics_);
  frame.render_milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace gpipm::sim
