// The cage algebra instantiated on certified intervals: the filter stage's signs.
#include "interval_numbers.hpp"
#include "family_impl.hpp"

namespace ics::certify::exact {
ICS_INSTANTIATE_FAMILY(Iv)
}  // namespace ics::certify::exact
