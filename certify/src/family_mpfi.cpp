// The cage algebra instantiated on MPFI intervals: high-precision signs for refining roots.
#include "family_impl.hpp"
#include "mpfi_interval.hpp"

namespace ics::certify::exact {
ICS_INSTANTIATE_FAMILY(Mpfi)
}  // namespace ics::certify::exact
