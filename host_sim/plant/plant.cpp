#include "host_sim/plant/plant.hpp"

namespace rocket::sim {

DisturbanceSource::~DisturbanceSource() = default;
Plant::~Plant() = default;

}  // namespace rocket::sim
