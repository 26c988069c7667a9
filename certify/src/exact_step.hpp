// The exact path of one step: cells of the motion parameter between the candidates' roots
// (Sturm isolation) and exact signs at a sample of each cell and at the ends.
#pragma once

#include <optional>
#include <string>

#include "cage_frame.hpp"
#include "ics/certify/certify.hpp"
#include "mpfi_interval.hpp"

namespace ics::certify::exact {

/// Cells of the motion parameter over (a, b) and the exact points to evaluate.
struct Cells {
  std::vector<Root> roots;
  std::vector<std::pair<int, int>> equal;  ///< candidates whose roots were proven equal
  std::vector<Q> points;  ///< a, b (when closed), one sample per cell, rational roots
  std::vector<int> cell_of_point;  ///< for samples: the index of the root cluster below (-1: none)
};

Cells make_cells(const std::vector<Candidate>& cands, const Q& a, const Q& b, bool include_b);

/// The witness of a failure at s of a step from `from` to `to` (e: the evaluation there, on
/// either path; `conditions` name its margins).
Witness crossing_witness(const Frame& f, const Evaluation& e, const std::array<Condition, 12>& conditions, const Q& s,
                         const QPoint& from, const QPoint& to);

/// What keeps the configuration from being a cage, in the kernel's words (validate_scene,
/// max_ics), decided exactly; empty when it is one. The discs alone decide (for fixed centres the
/// free orientations form one arc); the object's `pose` names the overlapping disc when no
/// orientation is free. `qr`: the centres as rationals when they are (for a pose angle not 0).
std::string start_problem(const Frame& f, const std::array<P2, 3>& q, const std::array<QPoint, 3>* qr, const Pose3& pose,
                          const Family& fam, const Evaluation& e);

/// What one step's decision found (on either path).
struct MotionResult {
  Verdict verdict = Verdict::Certified;
  double min_margin = INFINITY, min_slack = INFINITY;
  std::optional<Witness> witness;
  int cells = 0;
  bool cross_checked = false;
};


/// Disc k moves from q[k] to `to`: decides the whole segment exactly. start_known: s = 0 is the
/// configuration the previous step ended in (or the start), decided already.
MotionResult certify_motion(const Frame& f, const std::array<QPoint, 3>& q, int k, const QPoint& to,
                            bool start_known = false);

}  // namespace ics::certify::exact
