// The discrete part of the plant's state: one mode per piecewise-smooth component. The model
// (src/plant_model.hpp) evaluates its equations in given modes; the driver (plant.hpp) owns the
// modes and switches them at events.
#ifndef AMTCAL_PLANT_PLANT_MODES_HPP
#define AMTCAL_PLANT_PLANT_MODES_HPP

#include "amtcal/plant/driveline.hpp"
#include "amtcal/plant/end_stop.hpp"
#include "amtcal/plant/gate_selection.hpp"
#include "amtcal/plant/hydraulic_supply.hpp"
#include "amtcal/plant/sleeve_stages.hpp"

namespace amtcal::plant {

/// Every mode of the plant (the discrete part of its state).
struct PlantModes {
  PumpMode pump = PumpMode::Off;
  StopMode pcv1_stop = StopMode::AtLower;
  StopMode pcv2_stop = StopMode::AtLower;
  SleeveMode sleeve;
  Gate gate = Gate::G12;
  StopMode clutch_piston_stop = StopMode::AtLower;
  DrivelineModes driveline;
};

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_PLANT_MODES_HPP
