#include "gpipm_sim/parametric_models.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "gpipm_sim/convex_hull.hpp"
#include "gpipm_sim/mesh_builders.hpp"
#include "gpipm_sim/random.hpp"

namespace gpipm::sim {

namespace {

using Profile = std::vector<Eigen::Vector2d>;

struct Values {
  const ModelParameters& values;
  double operator()(const std::string& name) const { return values.at(name); }
  int integer(const std::string& name) const { return static_cast<int>(std::lround(values.at(name))); }
};

Rgb8 shade(Rgb8 c, double factor) {
  auto f = [factor](uint8_t v) { return static_cast<uint8_t>(std::clamp(v * factor, 0.0, 255.0)); };
  return {f(c.r), f(c.g), f(c.b)};
}

const Rgb8 kSilver{190, 190, 195};
const Rgb8 kWhite{235, 235, 230};
const Rgb8 kBrown{90, 60, 30};

// Faces of lathe band i (the profile segment from point i to i + 1) in make_lathe's order.
std::size_t lathe_band_start(std::size_t band, int segments) {
  return band == 0 ? 0 : segments + (band - 1) * 2 * static_cast<std::size_t>(segments);
}

void paint_bands(TriangleMesh& mesh, std::size_t first_band, std::size_t end_band, int segments, Rgb8 c) {
  mesh.paint(c, lathe_band_start(first_band, segments), lathe_band_start(end_band, segments));
}

TriangleMesh can(const Values& p, Rgb8 colour) {
  const double r = p("radius"), h = p("height"), c = std::min(0.004, 0.1 * r);
  const int seg = p.integer("segments");
  const Profile profile{{0, 0}, {r - c, 0}, {r, c}, {r, h - c}, {r - c, h}, {r - 2 * c, h - 0.5 * c}, {0, h - 0.5 * c}};
  TriangleMesh mesh = make_lathe(profile, seg);
  mesh.colour = colour;
  paint_bands(mesh, 0, 2, seg, kSilver);
  paint_bands(mesh, 3, 6, seg, kSilver);
  return mesh;
}

TriangleMesh bottle(const Values& p, Rgb8 colour) {
  const double rb = p("body_radius"), hb = p("body_height"), hs = p("shoulder_height");
  const double rn = std::min(p("neck_radius"), 0.8 * rb), hn = p("neck_height"), hc = p("cap_height");
  const int seg = p.integer("segments");
  const double c = 0.1 * rb;
  Profile profile{{0, 0}, {rb - c, 0}, {rb, c}, {rb, hb}};
  const int shoulder_steps = 6;
  for (int i = 1; i <= shoulder_steps; ++i) {
    const double t = static_cast<double>(i) / shoulder_steps;
    profile.emplace_back(rn + (rb - rn) * 0.5 * (1 + std::cos(M_PI * t)), hb + hs * t);
  }
  const double neck_top = hb + hs + hn;
  profile.emplace_back(rn, neck_top);
  const std::size_t cap_band = profile.size() - 1;
  profile.emplace_back(rn + 0.002, neck_top);
  profile.emplace_back(rn + 0.002, neck_top + hc);
  profile.emplace_back(0, neck_top + hc);
  TriangleMesh mesh = make_lathe(profile, seg);
  mesh.colour = colour;
  paint_bands(mesh, cap_band, profile.size() - 1, seg, colour == kWhite ? Rgb8{30, 90, 200} : kWhite);
  return mesh;
}

TriangleMesh mug(const Values& p, Rgb8 colour) {
  const double r = p("radius"), h = p("height"), w = p("wall");
  const int seg = p.integer("segments");
  const double c = 0.5 * w;
  const Profile profile{{0, 0}, {r - c, 0}, {r, c}, {r, h}, {r - w, h}, {r - w, 1.5 * w}, {0, 1.5 * w}};
  TriangleMesh mesh = make_lathe(profile, seg);
  mesh.colour = colour;
  // The handle: a bent tube in the x-z plane whose ends sink into the wall.
  const double reach = p("handle_reach"), thick = p("handle_thickness");
  const double z_top = 0.82 * h, z_bottom = 0.22 * h;
  std::vector<Eigen::Vector3d> path;
  std::vector<double> radii;
  const int steps = 14;
  for (int i = 0; i <= steps; ++i) {
    const double s = static_cast<double>(i) / steps;
    path.emplace_back(r - 0.5 * w + (reach + 0.5 * w) * std::sin(M_PI * s), 0.0, z_top - (z_top - z_bottom) * s);
    radii.push_back(thick);
  }
  TriangleMesh handle = make_tube(path, radii, 12);
  handle.colour = colour;
  mesh.append(handle);
  return mesh;
}

TriangleMesh cup(const Values& p, Rgb8 colour) {
  const double rb = p("bottom_radius"), rt = std::max(p("top_radius"), rb), h = p("height"), w = p("wall");
  const int seg = p.integer("segments");
  const Profile profile{{0, 0}, {rb, 0}, {rt, h}, {rt - w, h}, {rb - w, w}, {0, w}};
  TriangleMesh mesh = make_lathe(profile, seg);
  mesh.colour = colour;
  return mesh;
}

TriangleMesh bowl(const Values& p, Rgb8 colour) {
  const double r = p("radius"), h = p("height"), w = p("wall"), rb = p("base_fraction") * r;
  const int seg = p.integer("segments");
  const int steps = 8;
  Profile profile{{0, 0}, {rb, 0}};
  auto outer = [&](double t) {
    return Eigen::Vector2d(rb + (r - rb) * std::sin(0.5 * M_PI * t), h * (1 - std::cos(0.5 * M_PI * t)));
  };
  for (int i = 1; i <= steps; ++i) profile.push_back(outer(static_cast<double>(i) / steps));
  for (int i = steps; i >= 0; --i) {
    const double t = static_cast<double>(i) / steps;
    const Eigen::Vector2d o = outer(t);
    profile.emplace_back(o.x() - w, std::min(o.y() + w * (1 - t), h));
  }
  profile.emplace_back(0, w);
  TriangleMesh mesh = make_lathe(profile, seg);
  mesh.colour = colour;
  return mesh;
}

TriangleMesh plate(const Values& p, Rgb8 colour) {
  const double r = p("radius"), h = p("height"), t = p("thickness"), rf = p("well_fraction") * r;
  const int seg = p.integer("segments");
  const Profile profile{{0, 0}, {0.85 * rf, 0}, {r, h - t}, {r, h}, {r - 1.5 * t, h}, {rf, t}, {0, t}};
  TriangleMesh mesh = make_lathe(profile, seg);
  mesh.colour = colour;
  return mesh;
}

TriangleMesh box(const Values& p, Rgb8 colour) {
  TriangleMesh mesh = make_box({p("size_x"), p("size_y"), p("size_z")}, {0, 0, 0.5 * p("size_z")});
  mesh.colour = colour;
  mesh.paint(shade(colour, 1.25), 2, 4);  // a lighter top, so that faces can be told apart in the image
  return mesh;
}

TriangleMesh ball(const Values& p, Rgb8 colour) {
  const double r = p("radius");
  const int seg = p.integer("segments");
  TriangleMesh mesh = make_sphere(r, seg, std::max(3, seg / 2), {0, 0, r});
  mesh.colour = colour;
  return mesh;
}

TriangleMesh banana(const Values& p, Rgb8 colour) {
  const double length = p("length"), r = p("radius"), bend = p("bend");
  const double arc_radius = length / bend;
  const int steps = 24;
  std::vector<Eigen::Vector3d> path;
  std::vector<double> radii;
  for (int i = 0; i <= steps; ++i) {
    const double s = static_cast<double>(i) / steps;
    const double a = bend * (s - 0.5);
    path.emplace_back(arc_radius * std::sin(a), 0.0, arc_radius * (1 - std::cos(a)));
    radii.push_back(r * (0.2 + 0.8 * std::pow(std::sin(M_PI * s), 0.5)));
  }
  TriangleMesh mesh = make_tube(path, radii, 16);
  mesh.colour = colour;
  // Brown tips: the first and last ring bands and the caps.
  const std::size_t band = 2 * 16;
  mesh.paint(kBrown, 0, band);
  mesh.paint(kBrown, (steps - 1) * band, mesh.faces.size());
  return mesh;
}

TriangleMesh carton(const Values& p, Rgb8 colour) {
  const double sx = p("size_x"), sy = p("size_y"), h = p("height"), g = p("gable_height");
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 8; ++i) {
    points.emplace_back(static_cast<float>((i & 1) ? 0.5 * sx : -0.5 * sx), static_cast<float>((i & 2) ? 0.5 * sy : -0.5 * sy),
                        static_cast<float>((i & 4) ? h : 0.0));
  }
  points.emplace_back(static_cast<float>(-0.5 * sx), 0.0f, static_cast<float>(h + g));
  points.emplace_back(static_cast<float>(0.5 * sx), 0.0f, static_cast<float>(h + g));
  TriangleMesh mesh = convex_hull(points);
  mesh.colour = colour;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    if (face_normal(mesh, f).z() > 0.1f) mesh.paint(kWhite, f, f + 1);  // the gable roof
  }
  return mesh;
}

TriangleMesh fruit(const Values& p, Rgb8 colour) {
  const double r = p("radius"), squash = p("squash"), dimple = p("dimple");
  const int seg = p.integer("segments");
  const int rings = std::max(6, seg / 2);
  Profile profile;
  for (int i = 0; i <= rings; ++i) {
    const double a = -M_PI / 2 + M_PI * i / rings;
    double z = r * squash * (1 + std::sin(a));
    // A dimple around both poles, as on apples and peaches.
    const double from_pole = M_PI / 2 - std::abs(a);
    if (from_pole < 0.5) z -= (a > 0 ? 1 : -1) * dimple * r * std::pow(1 - from_pole / 0.5, 2);
    profile.emplace_back(i == 0 || i == rings ? 0.0 : r * std::cos(a), z);
  }
  TriangleMesh mesh = make_lathe(profile, seg);
  mesh.colour = colour;
  return mesh;
}

struct Category {
  std::string name;
  std::vector<ModelParameterSpec> specs;
  std::vector<Rgb8> palette;
  std::function<TriangleMesh(const Values&, Rgb8)> build;
};

ModelParameterSpec range(const std::string& name, double lo, double hi) { return {name, lo, hi, 0.5 * (lo + hi), false}; }
ModelParameterSpec segments(int lo, int hi) { return {"segments", double(lo), double(hi), double((lo + hi) / 2), true}; }

const std::vector<Category>& categories() {
  static const std::vector<Category> all = {
      {"can",
       {range("radius", 0.026, 0.05), range("height", 0.06, 0.16), segments(24, 64)},
       {{200, 30, 30}, {30, 120, 200}, {230, 190, 40}, {40, 150, 60}, {150, 150, 160}},
       can},
      {"bottle",
       {range("body_radius", 0.028, 0.045), range("body_height", 0.1, 0.19), range("shoulder_height", 0.025, 0.06),
        range("neck_radius", 0.011, 0.017), range("neck_height", 0.015, 0.045), range("cap_height", 0.012, 0.025),
        segments(24, 56)},
       {{240, 200, 30}, {60, 140, 230}, {235, 235, 230}, {40, 170, 120}, {220, 90, 40}},
       bottle},
      {"mug",
       {range("radius", 0.035, 0.05), range("height", 0.08, 0.11), range("wall", 0.003, 0.006),
        range("handle_reach", 0.018, 0.032), range("handle_thickness", 0.005, 0.008), segments(32, 64)},
       {{235, 235, 230}, {40, 60, 150}, {180, 40, 40}, {60, 60, 60}, {220, 200, 150}},
       mug},
      {"cup",
       {range("bottom_radius", 0.022, 0.034), range("top_radius", 0.035, 0.048), range("height", 0.06, 0.12),
        range("wall", 0.002, 0.004), segments(32, 64)},
       {{230, 60, 60}, {60, 200, 80}, {70, 120, 230}, {240, 210, 50}, {240, 140, 30}},
       cup},
      {"bowl",
       {range("radius", 0.06, 0.1), range("height", 0.04, 0.075), range("wall", 0.003, 0.006),
        range("base_fraction", 0.4, 0.55), segments(32, 64)},
       {{235, 235, 230}, {200, 60, 50}, {90, 140, 200}, {120, 170, 90}},
       bowl},
      {"plate",
       {range("radius", 0.09, 0.135), range("height", 0.015, 0.028), range("thickness", 0.003, 0.006),
        range("well_fraction", 0.55, 0.7), segments(40, 72)},
       {{240, 240, 235}, {210, 90, 70}, {120, 160, 210}},
       plate},
      // Packaging sizes as measured on the real mOSD and YCB boxes (bench/sim/category_review): a thin side
      // (size_y, 3-9 cm), a wide one of 7-26 cm and a height of 5-27 cm. The earlier 4-20 x 3-10 x 3-24 cm
      // made boxes smaller than real ones (none as wide as a cereal box) and slabs thicker than packaging.
      {"box",
       {range("size_x", 0.07, 0.26), range("size_y", 0.03, 0.09), range("size_z", 0.05, 0.27)},
       {{210, 60, 40}, {230, 200, 60}, {60, 110, 190}, {150, 90, 160}, {90, 160, 90}},
       box},
      {"ball",
       {range("radius", 0.03, 0.07), segments(24, 48)},
       {{220, 230, 60}, {240, 120, 20}, {230, 230, 230}, {50, 90, 200}, {200, 40, 40}},
       ball},
      {"banana",
       {range("length", 0.15, 0.22), range("radius", 0.015, 0.02), range("bend", 0.6, 1.2)},
       {{240, 210, 60}, {220, 200, 70}, {180, 190, 60}},
       banana},
      {"carton",
       {range("size_x", 0.06, 0.095), range("size_y", 0.06, 0.095), range("height", 0.15, 0.24),
        range("gable_height", 0.02, 0.035)},
       {{235, 235, 240}, {60, 120, 200}, {230, 120, 40}, {80, 170, 80}},
       carton},
      {"fruit",
       {range("radius", 0.028, 0.045), range("squash", 0.82, 1.05), range("dimple", 0.03, 0.12), segments(24, 48)},
       {{200, 30, 30}, {140, 190, 40}, {250, 150, 40}, {245, 220, 60}, {110, 40, 90}},
       fruit},
  };
  return all;
}

const Category& find_category(const std::string& name) {
  for (const Category& c : categories()) {
    if (c.name == name) return c;
  }
  std::ostringstream message;
  message << "unknown model category '" << name << "' (known:";
  for (const Category& c : categories()) message << ' ' << c.name;
  message << ')';
  throw ModelError(message.str());
}

ModelParameters complete(const Category& category, const ModelParameters& given) {
  ModelParameters values;
  for (const auto& spec : category.specs) values[spec.name] = spec.default_value;
  for (const auto& [name, value] : given) {
    const auto spec = std::find_if(category.specs.begin(), category.specs.end(),
                                   [&](const ModelParameterSpec& s) { return s.name == name; });
    if (spec == category.specs.end()) {
      std::ostringstream message;
      message << "model '" << category.name << "': unknown parameter '" << name << "' (known:";
      for (const auto& s : category.specs) message << ' ' << s.name;
      message << ')';
      throw ModelError(message.str());
    }
    const double slack = 1e-9 * std::max(1.0, std::abs(spec->max));
    if (!std::isfinite(value) || value < spec->min - slack || value > spec->max + slack) {
      std::ostringstream message;
      message << "model '" << category.name << "': parameter '" << name << "' = " << value << " is outside ["
              << spec->min << ", " << spec->max << "]";
      throw ModelError(message.str());
    }
    values[name] = value;
  }
  return values;
}

}  // namespace

const std::vector<std::string>& model_categories() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Category& c : categories()) n.push_back(c.name);
    return n;
  }();
  return names;
}

bool is_model_category(const std::string& category) {
  const auto& names = model_categories();
  return std::find(names.begin(), names.end(), category) != names.end();
}

const std::vector<ModelParameterSpec>& model_parameter_specs(const std::string& category) {
  return find_category(category).specs;
}

const std::vector<Rgb8>& category_palette(const std::string& category) { return find_category(category).palette; }

namespace {

// Every model stands on z = 0, whatever its builder's own origin.
TriangleMesh on_ground(TriangleMesh mesh) {
  const float lowest = static_cast<float>(bounds(mesh).min.z());
  for (auto& v : mesh.vertices) v.z() -= lowest;
  return mesh;
}

}  // namespace

TriangleMesh make_model(const std::string& category, const ModelParameters& parameters) {
  const Category& c = find_category(category);
  const ModelParameters values = complete(c, parameters);
  return on_ground(c.build(Values{values}, c.palette.front()));
}

TriangleMesh make_model(const ModelInstance& instance) {
  const Category& c = find_category(instance.category);
  const ModelParameters values = complete(c, instance.parameters);
  return on_ground(c.build(Values{values}, instance.colour));
}

ModelInstance random_instance(const std::string& category, uint64_t seed) {
  const Category& c = find_category(category);
  Random random(seed);
  ModelInstance instance;
  instance.category = category;
  for (const auto& spec : c.specs) {
    double v = random.uniform(spec.min, spec.max);
    if (spec.integer) v = std::round(v);
    instance.parameters[spec.name] = v;
  }
  instance.colour = c.palette[static_cast<std::size_t>(random.uniform_int(0, static_cast<int>(c.palette.size()) - 1))];
  return instance;
}

}  // namespace gpipm::sim
