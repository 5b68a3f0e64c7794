#include "amtcal/plant/gearbox.hpp"

namespace amtcal::plant {

double gear_ratio(const GearboxParams& p, int gear) {
  if (gear >= 1 && gear <= 5) return p.forward_ratio[static_cast<std::size_t>(gear - 1)];
  if (gear == kReverseGear) return p.reverse_ratio;
  return 0.0;
}

int gear_in_gate(Gate gate, int side) {
  switch (gate) {
    case Gate::G12:
      return side < 0 ? 1 : 2;
    case Gate::G34:
      return side < 0 ? 3 : 4;
    case Gate::G5:
      return side < 0 ? 5 : 0;
    case Gate::GR:
      return side < 0 ? kReverseGear : 0;
  }
  return 0;
}

Gate gate_of_gear(int gear) {
  switch (gear) {
    case 3:
    case 4:
      return Gate::G34;
    case 5:
      return Gate::G5;
    case kReverseGear:
      return Gate::GR;
    default:
      return Gate::G12;
  }
}

int side_of_gear(int gear) { return (gear == 2 || gear == 4) ? 1 : -1; }

const SynchronizerParams& synchronizer_of_gear(const GearboxParams& p, int gear) {
  switch (gear) {
    case 3:
    case 4:
      return p.sync34;
    case 5:
      return p.sync5;
    case kReverseGear:
      return p.sync_reverse;
    default:
      return p.sync12;
  }
}

}  // namespace amtcal::plant
