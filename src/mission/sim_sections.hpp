#pragma once
// The simulator's sections of a mission file (vehicle, lidars, camera, wind, clutter, sim),
// read field by field so every error points at its line. Ranges match sim::validate.

#include "core/yaml_reader.hpp"
#include "sim/as_built.hpp"
#include "sim/config.hpp"

namespace bi::mission {

void readVehicle(const yaml::MapReader& section, sim::VehicleConfig& config);
void readLidar(const yaml::MapReader& section, sim::LidarConfig& config);
void readCamera(const yaml::MapReader& section, sim::CameraConfig& config);
void readWind(const yaml::MapReader& section, sim::WindConfig& config);
void readClutter(const yaml::MapReader& section, sim::ClutterConfig& config);
void readSim(const yaml::MapReader& section, sim::SimConfig& config);
// The `faults` list (sim/faults.hpp) and the `as_built` section (sim/as_built.hpp).
void readFaults(const yaml::SequenceReader& list, std::vector<sim::FaultConfig>& faults);
void readAsBuilt(const yaml::MapReader& section, sim::AsBuiltConfig& config);

}  // namespace bi::mission
