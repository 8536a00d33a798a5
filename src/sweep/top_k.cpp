#include "drivesweep/sweep/top_k.hpp"

namespace drivesweep {

template class TopK<NoPayload>;

}  // namespace drivesweep
