// Rigid-motion cycles: orders of the disc moves, their kernel checks, and the largest step.
#include "ics/planner/rigid_cycle.hpp"

#include <algorithm>
#include <cmath>

#include "ics/planner/complete_moves.hpp"
#include "ics/planner/moves.hpp"

namespace ics::planner {
namespace k = ics::kernel;

std::array<Vec2, 3> grasp_positions(const Scene& s, const std::array<double, 3>& at, const Pose& pose) {
  std::array<Vec2, 3> q;
  for (int i = 0; i < 3; ++i) q[i] = k::disc_centre_on_edge(s.polygon, s.contact_edges[i], at[i], s.disc_radius, pose);
  return q;
}

Pose rotated(const Pose& p, double angle) { return {p.x, p.y, p.theta + angle}; }
Pose translated(const Pose& p, const Vec2& d) { return {p.x + d.x(), p.y + d.y(), p.theta}; }

namespace {
/// One planned move of a cycle.
struct Planned {
  int disc;
  Vec2 target;
  const char* verb;
  bool closing;
};

/// The moves of a cycle of this shape, in order.
std::vector<Planned> planned_moves(const k::CageFrame& f, const Scene& s, const std::array<double, 3>& at,
                                   const Pose& to, const CycleShape& shape, const Options& o) {
  const double slack = absolute_slack(s, o);
  const std::array<Vec2, 3> final_q = grasp_positions(s, at, to);
  auto outward = [&](int i) { return Vec2(-k::rotate(to.theta, f.line[i].n)); };
  const auto& ord = shape.order;
  if (shape.release > 0)
    return {{ord[0], final_q[ord[0]] + shape.release * outward(ord[0]), "release", false},
            {ord[1], final_q[ord[1]], "move", false},
            {ord[2], final_q[ord[2]], "move", false},
            {ord[0], final_q[ord[0]] + slack * outward(ord[0]), "close", true}};
  return {{ord[0], final_q[ord[0]], "move", false},
          {ord[1], final_q[ord[1]], "move", false},
          {ord[2], final_q[ord[2]] + slack * outward(ord[2]), "close", true}};
}

void record(CycleMoves& out, const Planned& m, const Pose& from, const Pose& to, const char* what) {
  // The expected pose: `from` until the cycle closes, then `to` (plan_manipulation moves any
  // recorded pose on a cage's boundary inside it, once, after planning).
  out.steps.push_back({m.disc, m.target, std::string(what) + ": " + m.verb + " disc " + std::to_string(m.disc),
                       m.closing ? to : from, false});
}

/// The cycle checked with the ICS criterion, move by move from the configuration it starts in.
/// Under the complete criterion a closing move is also sampled for pinches on the way (the
/// plan's check does that to every move; the ICS region can thin out before the end).
CycleMoves ics_cycle(const k::CageFrame& f, const Scene& s, const std::array<Vec2, 3>& current, const Pose& from,
                     const Pose& to, const std::vector<Planned>& moves, const char* what, const Options& o) {
  CycleMoves out;
  const double tol = absolute_tolerance(s, o);
  std::array<Vec2, 3> q = current;
  for (const Planned& p : moves) {
    const k::Arc arc = k::feasible_arc(k::cage_family(f, q), 0.0, tol);
    const double theta = arc.empty() ? from.theta : arc.centre;
    const MoveCheck m = check_move(f, q, theta, p.disc, p.target, tol);
    if (!m.caged) return out;
    // Every move but a closing one keeps a relative margin below its MaxICS, so that rounding
    // of the written numbers cannot decide the exact verdict.
    const bool closes = p.closing && m.event.kind == k::CageEvent::Kind::Immobilized;
    if (m.length > 0 && !closes && m.allowed < m.length * (1 + o.safety)) return out;
    if (p.closing && o.criterion == k::Criterion::Complete) {
      const std::optional<k::ReachableSet> reach = complete_reach(s, q, from, o);
      if (!reach || pinches_on_the_way(s, q, *reach, p.disc, p.target, o)) return out;
    }
    q[p.disc] = p.target;
    record(out, p, from, to, what);
  }
  out.caged = true;
  out.discs_after = q;
  return out;
}

/// The cycle checked with the complete criterion: the object's reachable orientations carried
/// from move to move, from its hole at `from`; the cycle must end with one interval around `to`.
CycleMoves complete_cycle(const k::CageFrame& f, const Scene& s, const std::array<Vec2, 3>& current, const Pose& from, const Pose& to,
                          const std::vector<Planned>& moves, const char* what, const Options& o) {
  CycleMoves out;
  std::optional<k::ReachableSet> reach = complete_reach(s, current, from, o);
  if (!reach) return out;
  // The cycle starts from an immobilizing grasp: its first move must release it, by the ICS
  // criterion for at least 1e-3 of the diameter (or the whole move). A move that slides along an
  // edge and pushes into the grasp by a little squeezes the object (its hole vanishes) and lets
  // it out again further on; the walk takes a squeeze shallower than its hole tolerance for room.
  if (!moves.empty()) {
    const MoveCheck first = check_move(f, current, from.theta, moves[0].disc, moves[0].target, absolute_tolerance(s, o));
    if (first.status != k::MaxIcsStatus::Ok || first.allowed < std::min(first.length, 1e-3 * k::diameter(s.polygon)))
      return out;
  }
  std::array<Vec2, 3> q = current;
  // A closing move ends with a hole of the slack's size: bands of the planned jam depth would be
  // taken for room (a squeeze of the object before the move's end), so it is checked with the
  // contact tolerance only.
  Options closing = o;
  closing.complete_jam_depth = 0.0;
  for (const Planned& p : moves) {
    const CompleteMoveCheck m =
        check_move_complete(s, q, *reach, p.disc, p.target, {p.closing ? 0.0 : o.safety, true},
                            p.closing ? closing : o);
    if (!m.caged) return out;
    reach = m.after;
    q[p.disc] = p.target;
    record(out, p, from, to, what);
  }
  if (reach->intervals.size() != 1 || !reach->contains(to.theta)) return out;
  out.caged = true;
  out.discs_after = q;
  return out;
}
}  // namespace

CycleMoves cycle_moves(const k::CageFrame& f, const Scene& s, const std::array<double, 3>& at,
                       const std::array<Vec2, 3>& current, const Pose& from, const Pose& to, const CycleShape& shape,
                       const char* what, const Options& o) {
  const std::vector<Planned> moves = planned_moves(f, s, at, to, shape, o);
  CycleMoves out = ics_cycle(f, s, current, from, to, moves, what, o);
  // The ICS criterion is sufficient: the complete walk only where it fails.
  if (!out.caged && o.criterion == k::Criterion::Complete) out = complete_cycle(f, s, current, from, to, moves, what, o);
  return out;
}

namespace {
/// The shapes tried: three-move cycles in every order, and four-move ones with each release.
void cycle_shapes(double diam, const Options& o, std::vector<CycleShape>& three, std::vector<CycleShape>& four) {
  const std::array<std::array<int, 3>, 6> perms{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const auto& p : perms) {
    three.push_back({p, 0.0});
    for (double rel : o.release_fractions) four.push_back({p, rel * diam});
  }
}
}  // namespace

CycleChoice best_cycle(const k::CageFrame& f, const Scene& s, const std::array<double, 3>& at,
                       const std::array<Vec2, 3>& current, const Pose& from, const std::function<Pose(double)>& target,
                       double hi, const char* what, const Options& o) {
  std::vector<CycleShape> three, four;
  cycle_shapes(k::diameter(s.polygon), o, three, four);
  CycleChoice best;
  for (const std::vector<CycleShape>* group : {&three, &four}) {
    const int moves = (*group)[0].moves();
    CycleChoice c;
    auto feasible = [&](double lambda) {  // a failed probe leaves c alone
      for (const CycleShape& sh : *group) {
        CycleMoves m = cycle_moves(f, s, at, current, from, target(lambda), sh, what, o);
        if (m.caged) {
          c.found = true;
          c.lambda = lambda;
          c.shape = sh;
          c.moves = std::move(m);
          return true;
        }
      }
      return false;
    };
    // To beat what is found already, this group must carry more per move than the best.
    const double need = best.found ? best.lambda / best.shape.moves() * moves * (1 + 1e-9) : 0.0;
    if (need >= hi || (need > 0 && !feasible(need))) continue;
    if (!feasible(hi)) {
      // Halve until a probe is caged, then bisect between it and its double: the resolution is
      // relative to the step found (2^-cycle_bisections), however small it is.
      double lo = need, up = hi;
      for (int it = 0; it < 40 && lo == 0; ++it) {
        const double probe = 0.5 * up;
        (feasible(probe) ? lo : up) = probe;
      }
      if (lo == 0) continue;
      for (int it = 0; it < o.cycle_bisections; ++it) {
        const double mid = 0.5 * (lo + up);
        (feasible(mid) ? lo : up) = mid;
      }
    }
    if (c.found && (!best.found || c.lambda / moves > best.lambda / best.shape.moves())) best = c;
    if (best.found && best.lambda >= hi && best.shape.moves() == 3) break;  // nothing can do better
  }
  return best;
}

}  // namespace ics::planner
