#include "apps/ulc_scenarios/cars.hpp"

#include <set>

#include "ulc/params/load.hpp"

namespace ulc::runner {
namespace {

// Copies every field of `change` (at `where`, "file: path") onto `base`, descending into
// mappings present in both.
void merge(YAML::Node base, const YAML::Node& change, const std::string& where) {
  for (const auto& kv : change) {
    const std::string key = params::key_name(kv.first, where);
    if (kv.second.IsMap() && base[key] && base[key].IsMap()) {
      std::string inner = where;
      inner += '.';
      inner += key;
      merge(base[key], kv.second, inner);
    } else {
      base[key] = YAML::Clone(kv.second);
    }
  }
}

}  // namespace

std::vector<Car> load_cars(const std::string& cars_file, const std::string& vehicle_file) {
  const YAML::Node root = params::load_yaml_file(cars_file);
  const YAML::Node vehicle = params::load_yaml_file(vehicle_file);
  params::Section top(root, "robustness", cars_file);
  const YAML::Node list = top.node("cars");
  top.reject_unknown();
  if (!list.IsSequence() || list.size() == 0) {
    throw params::ParamError(cars_file + ": robustness.cars must be a non-empty list");
  }
  std::vector<Car> cars;
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "robustness.cars[" + std::to_string(i) + "]";
    YAML::Node holder;
    holder[at] = list[i];
    params::Section c(holder, at, cars_file);
    Car car;
    car.name = c.text("name");
    if (car.name.empty() || !names.insert(car.name).second) {
      throw params::ParamError(c.where("name") + " = '" + car.name + "' must be a unique, non-empty name");
    }
    if (c.has("description")) car.description = c.text("description");
    if (c.has("seed")) car.seed = static_cast<std::uint64_t>(c.integer("seed", 1, 1000000));
    YAML::Node merged = YAML::Clone(vehicle);
    if (c.has("sim")) {
      const YAML::Node change = c.node("sim");
      if (!change.IsMap()) throw params::ParamError(c.where("sim") + " must be a mapping");
      merge(merged["sim"], change, c.where("sim"));
    }
    c.reject_unknown();
    std::string where = cars_file;
    where += " (car ";
    where += car.name;
    where += " on ";
    where += vehicle_file;
    where += ")";
    car.sim = params::load_sim(merged, where);
    cars.push_back(car);
  }
  return cars;
}

}  // namespace ulc::runner
