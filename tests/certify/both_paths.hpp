// Certifies a plan on both paths (interval filter first, and --exact-only) and requires the same
// verdicts and witnesses step by step: the exact path is the filter's reference.
#pragma once

#include <catch2/catch.hpp>

#include "ics/certify/certify.hpp"

namespace ics::testing {

inline certify::Report certify_both(const io::PlanSpec& plan) {
  const certify::Report filtered = certify::certify_plan(plan);
  certify::CertifyOptions exact_only;
  exact_only.exact_only = true;
  const certify::Report exact = certify::certify_plan(plan, exact_only);
  REQUIRE(exact.filtered_steps == 0);
  REQUIRE(filtered.verdict == exact.verdict);
  REQUIRE(filtered.start == exact.start);
  REQUIRE(filtered.first_failure == exact.first_failure);
  REQUIRE(filtered.steps.size() == exact.steps.size());
  for (size_t i = 0; i < exact.steps.size(); ++i) {
    INFO("step " << i << " decided by " << certify::to_string(filtered.steps[i].decided_by));
    const certify::StepReport &a = filtered.steps[i], &b = exact.steps[i];
    REQUIRE(a.verdict == b.verdict);
    // A zero is never the filter's to decide: `critical` only ever comes from the exact path.
    if (a.decided_by == certify::DecidedBy::Filter) REQUIRE(a.verdict != certify::Verdict::Critical);
    REQUIRE(a.witness.has_value() == b.witness.has_value());
    if (a.witness) {
      // The same cell of the motion fails on both paths; its sample may differ.
      CHECK(a.witness->kind == b.witness->kind);
      CHECK(a.witness->s >= 0.0);
      CHECK(a.witness->s <= 1.0);
      // Which condition is the most violated there depends on the sample; each names one.
      CHECK((a.witness->i >= 0) == (b.witness->i >= 0));
    }
  }
  return filtered;
}

}  // namespace ics::testing
