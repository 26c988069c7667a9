// The cage algebra instantiated on exact numbers (CORE::Expr): the exact path's signs.
#include "exact_algebra.hpp"
#include "family_impl.hpp"

namespace ics::certify::exact {
ICS_INSTANTIATE_FAMILY(Ex)
}  // namespace ics::certify::exact
