// Everything a plant run needs to continue from one instant: Plant::snapshot() / restore().
#ifndef AMTCAL_PLANT_PLANT_SNAPSHOT_HPP
#define AMTCAL_PLANT_PLANT_SNAPSHOT_HPP

#include <Eigen/Core>

#include "amtcal/plant/plant_io.hpp"
#include "amtcal/plant/plant_modes.hpp"
#include "amtcal/plant/seat_filter.hpp"

namespace amtcal::plant {

/// Complete state: continuous states, modes, held inputs and the discrete seat filter.
struct PlantSnapshot {
  double time_s = 0.0;
  Eigen::VectorXd x;
  PlantModes modes;
  PlantInputs inputs;
  SeatFilterState seat;
  PlantOutputs outputs;
  bool failed = false;
};

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_PLANT_SNAPSHOT_HPP
