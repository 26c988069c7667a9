// The walk over a plan's caged steps under the complete criterion: certificates proposed by the
// floating-point kernel, each checked rigorously (complete_certificate.hpp).
#pragma once

#include "cage_frame.hpp"
#include "ics/certify/certify.hpp"

namespace ics::certify::complete {

/// Certifies the start and the caged steps from index `first` on, with the discs at q after the
/// approach steps; fills rep (start, steps, verdict, first_failure, counts).
void certify_caged_steps(const io::PlanSpec& plan, const exact::Frame& f, std::array<exact::QPoint, 3> q, size_t first,
                         Report& rep, const CertifyOptions& options);

/// The complete MaxICS of disc `disc` along (dx, dy), bracketed rigorously: caged for every travel
/// up to `lo` (a certified one-step plan), escaping at a travel below `hi` (a proven escape); the
/// event is the opening pair. Throws io::InputError when the start is not caged or no bracket
/// is found.
ExactMaxIcs complete_max_ics(const io::SceneSpec& scene, int disc, const io::Number& dx, const io::Number& dy,
                             int max_digits);

}  // namespace ics::certify::complete
