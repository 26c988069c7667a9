// The exact path of one step: Sturm cells over s, exact signs in each, the witness of a failure.
#include "exact_step.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cross_check.hpp"

namespace ics::certify::exact {
namespace {
Verdict worse(Verdict a, Verdict b) { return static_cast<int>(a) > static_cast<int>(b) ? a : b; }
}  // namespace

Cells make_cells(const std::vector<Candidate>& cands, const Q& a, const Q& b, bool include_b) {
  Cells c;
  c.roots = isolate_roots(cands, a, b, &c.equal);
  // Clusters: overlapping intervals (equal roots) merge.
  std::vector<std::pair<Q, Q>> clusters;
  std::vector<int> first_root;
  for (size_t i = 0; i < c.roots.size(); ++i) {
    const Root& r = c.roots[i];
    if (!clusters.empty() && r.lo <= clusters.back().second) {
      clusters.back().second = std::max(clusters.back().second, r.hi);
      continue;
    }
    clusters.push_back({r.lo, r.hi});
    first_root.push_back(static_cast<int>(i));
  }
  c.points.push_back(a);
  c.cell_of_point.push_back(-2);
  Q prev = a;
  for (size_t k = 0; k <= clusters.size(); ++k) {
    const Q next = k < clusters.size() ? clusters[k].first : b;
    if (prev < next) {
      c.points.push_back((prev + next) / Q(2));
      c.cell_of_point.push_back(k == 0 ? -1 : first_root[k - 1]);
    }
    if (k < clusters.size()) {
      if (clusters[k].first == clusters[k].second) {
        c.points.push_back(clusters[k].first);  // a rational root: evaluated exactly
        c.cell_of_point.push_back(-3);
      }
      prev = clusters[k].second;
    }
  }
  if (include_b) {
    c.points.push_back(b);
    c.cell_of_point.push_back(-4);
  }
  return c;
}

Witness crossing_witness(const Frame& f, const Evaluation& e, const std::array<Condition, 12>& conditions, const Q& s,
                         const QPoint& from, const QPoint& to) {
  Witness w;
  w.s = s.doubleValue();
  w.disc_x = (Ex(from[0]) + Ex(s) * (Ex(to[0]) - Ex(from[0]))).doubleValue();
  w.disc_y = (Ex(from[1]) + Ex(s) * (Ex(to[1]) - Ex(from[1]))).doubleValue();
  if (e.slack_sign < 0) {
    w.kind = "empty-slice";
    w.amount = -e.slack;
    w.theta = e.arc_centre;
    return w;
  }
  w.kind = "crossing";
  w.theta = e.worst_theta;
  const Condition& c = conditions[e.worst];
  w.i = c.i, w.j = c.j, w.end = c.end;
  w.vertex = static_cast<int>((f.edges[c.i] + c.end) % f.vertices.size());
  w.amount = -e.margin;
  return w;
}

std::string start_problem(const Frame& f, const std::array<P2, 3>& q, const std::array<QPoint, 3>* qr, const Pose3& pose,
                          const Family& fam, const Evaluation& e) {
  if (e.slack_sign < 0) {
    // No orientation is free: at the object's pose some disc is past its edge's line.
    for (int i = 0; i < 3; ++i) {
      double approx = 0;
      int sign = 0;
      if (pose.theta == Q(0)) {
        const Ex g = (f.D[i] + f.N[i].x * (Ex(pose.x) - q[i].x) + f.N[i].y * (Ex(pose.y) - q[i].y)) / f.len[i];
        sign = g.sign();
        if (sign < 0) approx = g.doubleValue();
      } else if (qr) {
        sign = pose_gap_sign(f, (*qr)[i], i, pose, &approx);
      }
      if (sign < 0) {
        char b[64];
        std::snprintf(b, sizeof b, "%.6g", -approx);
        return "disc " + std::to_string(i) + " overlaps the object at its pose by " + b +
               " (decided exactly; the floating-point commands take overlaps below 1e-9 x the diameter for contact)";
      }
    }
    return "the discs overlap the object: no orientation is free (decided exactly)";
  }
  if (e.margin_sign < 0) {
    const Condition& c = fam.condition[e.worst];
    return "the start configuration is not an ICS region: crossing of disc " + std::to_string(c.j) + "'s line on disc " +
           std::to_string(c.i) + "'s edge passes its end " + std::to_string(c.end) + " (decided exactly)";
  }
  return "";
}

MotionResult certify_motion(const Frame& f, const std::array<QPoint, 3>& q, int k, const QPoint& to,
                            bool start_known) {
  MotionResult r;
  const QPoint step{to[0] - q[k][0], to[1] - q[k][1]};
  std::array<P2, 3> qe;
  for (int i = 0; i < 3; ++i) qe[i] = expr(q[i]);
  const Family fam = family(f, qe, k, expr(step));
  const Cells cells = make_cells(candidates(fam), Q(0), Q(1), true);
  r.cells = static_cast<int>(cells.points.size());
  const FamilyApprox approx = approximate(fam);
  for (size_t p = 0; p < cells.points.size(); ++p) {
    const Q& s = cells.points[p];
    // s = 0 is the configuration the previous step ended in (or the start): already decided.
    if (start_known && p == 0 && s == Q(0)) continue;
    const Evaluation e = evaluate(fam, Ex(s), approx, s.doubleValue());
    r.min_slack = std::min(r.min_slack, e.slack);
    Verdict v = Verdict::Certified;
    if (e.slack_sign < 0 || e.margin_sign < 0) v = Verdict::Refuted;
    else if (e.margin_sign == 0 || (e.slack_sign == 0 && s > Q(0))) v = Verdict::Critical;
    if (e.slack_sign >= 0) r.min_margin = std::min(r.min_margin, e.margin);
    // The arrangement of the contact segments must agree with the polynomial test (every point).
    r.cross_checked = cross_check(f, fam, q, k, step, s, e) || r.cross_checked;
    if (v == Verdict::Refuted) {
      r.verdict = v;
      r.witness = crossing_witness(f, e, fam.condition, s, q[k], to);
      return r;
    }
    r.verdict = worse(r.verdict, v);
  }
  return r;
}

}  // namespace ics::certify::exact
