#pragma once
// The robustness sweep's cars (docs/robustness.md): simulator truths that differ from the
// controller's model the way real cars do, read from a YAML file such as
// params/robustness/cars.yaml:
//
//   robustness:
//     cars:
//       - name: nominal                      # required, unique
//         description: "as params/pacifica.yaml"  # optional, one line
//         seed: 1                            # optional simulator seed (sensor noise), default 1
//         sim:                               # optional: fields of the vehicle file's sim:
//           longitudinal: {mass_kg: 2875}    # section that this car changes
//
// Each car's sim: is merged field by field onto the vehicle file's sim: section and then read
// by params::load_sim, so every field keeps its range check and a misspelt one is an error
// naming the car.

#include <cstdint>
#include <string>
#include <vector>

#include "ulc/params/sim.hpp"

namespace ulc::runner {

struct Car {
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  params::SimParams sim;  ///< the vehicle file's truth with this car's changes
};

/// Reads the cars of `cars_file` on top of the sim: section of `vehicle_file`. Throws
/// params::ParamError naming the file, the car and the field.
std::vector<Car> load_cars(const std::string& cars_file, const std::string& vehicle_file);

}  // namespace ulc::runner
