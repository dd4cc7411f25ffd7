#pragma once
// Built-in household models, so that a world needs no download: each category is a function of a few named
// parameters (sizes in metres, segment counts), with a range that instances are drawn from and a colour palette.
// Every model stands upright in its own frame: base on z = 0, axis (if any) along z.
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpipm_sim/triangle_mesh.hpp"

namespace gpipm::sim {

class ModelError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct ModelParameterSpec {
  std::string name;
  double min = 0, max = 0, default_value = 0;
  bool integer = false;  // segment counts
};

using ModelParameters = std::map<std::string, double>;

// One instance of a category: the parameters that shape it and its main colour.
struct ModelInstance {
  std::string category;
  ModelParameters parameters;
  Rgb8 colour;
  bool operator==(const ModelInstance& o) const {
    return category == o.category && parameters == o.parameters && colour == o.colour;
  }
};

// can, bottle, mug, cup, bowl, plate, box, ball, banana, carton, fruit.
const std::vector<std::string>& model_categories();
bool is_model_category(const std::string& category);

// Throws ModelError naming the category and the known ones.
const std::vector<ModelParameterSpec>& model_parameter_specs(const std::string& category);
const std::vector<Rgb8>& category_palette(const std::string& category);

// Missing parameters take their defaults. Throws ModelError for an unknown category, an unknown parameter name or
// a value outside its range (naming category, parameter, value and range).
TriangleMesh make_model(const std::string& category, const ModelParameters& parameters = {});
TriangleMesh make_model(const ModelInstance& instance);

// Every parameter drawn uniformly from its range, the colour from the palette; same seed -> same instance.
ModelInstance random_instance(const std::string& category, uint64_t seed);

}  // namespace gpipm::sim
