// The TNLP of the shipped horizon, compiled once (other horizons are instantiated where used).
#include "host_sim/ipopt/landing_tnlp.hpp"

namespace rocket::ipopt {

template class OcpTnlp<Dims>;

}  // namespace rocket::ipopt
