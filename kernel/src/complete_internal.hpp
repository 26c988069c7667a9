// Internal pieces of the complete caging test shared by offset_fit.cpp, complete.cpp, escape.cpp.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "ics/kernel/complete.hpp"

namespace ics::kernel::complete_detail {

/// One convex piece of sd(q_i - u, P): the line of an edge or the circle of a vertex.
struct Piece {
  int point;
  bool vertex;
  int index;
};

/// min over u of max_i sd(q_i - u, P) by bases of at most three pieces: the previous basis, local
/// searches from the features nearest to the current minimiser and from their neighbours, wider
/// ones, and every triple of pieces; each stage's best point is accepted when a dual lower bound
/// (`optimal`) is within 1e-12 of the scale of its value.
struct OffsetSolver {
  /// At most three points, held in place (the fit runs millions of times in a walk).
  struct Points {
    Vec2 at[3];
    int count = 0;
    void push_back(const Vec2& p) { at[count++] = p; }
    const Vec2& back() const { return at[count - 1]; }
    size_t size() const { return static_cast<size_t>(count); }
    const Vec2& operator[](int i) const { return at[i]; }
    const Vec2* begin() const { return at; }
    const Vec2* end() const { return at + count; }
  };
  const std::vector<Vec2>& poly;
  const std::vector<Vec2>& normals;
  const std::vector<double>& offsets;
  Points points;
  double scale = 1.0;

  struct Best {
    double f = INFINITY;
    Vec2 u = Vec2::Zero();
  };
  /// The points' distances at the last u whose objective was evaluated in full: optimal() is
  /// called at the point just evaluated (a warm fit's basis), and uses them.
  struct Distances {
    Vec2 u = Vec2::Constant(NAN);
    double d[3];
    bool vertex[3];
    int index[3];
  };
  mutable Distances last;
  double sd(const Vec2& x, bool* vertex, int* index) const;
  double objective(const Vec2& u, double stop_above) const;
  void add_candidate(const Vec2& u, double s_claim, Best& best) const;
  void solve_triple(const Piece& a, const Piece& b, const Piece& c, Best& best) const;
  void solve_pair(const Piece& a, const Piece& b, Best& best) const;
  /// Pairs and triples of `pieces`; unless `every_triple`, only triples whose pieces may share a
  /// basis (may_share_basis).
  void search(const std::vector<Piece>& pieces, Best& best, bool every_triple) const;
  static bool may_share_basis(const Piece& a, const Piece& b);
  /// Each point's pieces near u: those of its nearest feature (an edge's line and its ends'
  /// circles; a vertex's circle and its edges' lines; inside, the three nearest lines), or, with
  /// `neighbours`, those of the features next to it as well.
  std::vector<Piece> local_pieces(const Vec2& u, bool neighbours) const;
  /// u (value f) is a minimiser: a dual lower bound from the directions of the points within
  /// `tau` of f is within 1e-12 scale of f. `contacts` receives those points' nearest features.
  bool optimal(const Vec2& u, double f, double tau, std::vector<FeatureContact>* contacts) const;
  /// From `start`; `basis` (`basis_size` pieces; 2 or 3 are used), when given, is tried first
  /// (the previous fit's, in a walk).
  OffsetFit solve(const Vec2& start, const Piece* basis = nullptr, int basis_size = 0) const;
};

}  // namespace ics::kernel::complete_detail

namespace ics::kernel::complete_detail {

/// A lower bound of the jam margin for every orientation, from the fit at one: a cos + b sin + c.
/// For unit directions n_i and weights w_i >= 0 with sum w_i n_i = 0, every translation tau has
/// max_i sd(x_i - tau, P) >= sum w_i (n_i . x_i - h(n_i)) (sd(y, P) >= n . y - h(n), h the support
/// function of P; the tau terms cancel), with x_i = R(-theta) Q_i, so n_i . x_i is a first harmonic
/// in theta. The directions are the outward normals of the discs' nearest features at the fit
/// (weights mu_i = n_{i+1} x n_{i+2}, all of one sign: three contacts; the bound is the margin
/// itself there when the three are active), or a pair's most opposite ones made exactly opposite
/// (two contacts). Where one basis of contacts lasts, the bound is the margin: a walk steps to
/// where the bound reaches its level instead of by Lipschitz steps across a shallow, wide hole.
struct JamBound {
  bool valid = false;
  double a = 0, b = 0, c = 0;
  double at(double theta) const { return a * std::cos(theta) + b * std::sin(theta) + c; }
};

JamBound jam_bound(const CompleteSlices& sl, double theta, const OffsetFit& fit);

/// The largest t <= length with bound(from + sigma t') > target for every t' in [0, t) (0 when
/// it is not above the target at from), in closed form, stopping 1e-9 of the way short.
double bound_step(const JamBound& bound, double from, double sigma, double target, double length);

/// A walk in theta along the jam margin: the first t in [0, length] where
/// sign * jam_margin(from + sigma t) - level <= eta.
struct JamWalk {
  double t = INFINITY;        ///< infinity: not within length
  double value = 0.0;         ///< sign * jam margin there (or at the end of the walk)
  OffsetFit fit;              ///< the offset fit there
  bool went_negative = false; ///< the jam margin was negative somewhere along the walk
};

/// Steps are the margin to the level over the Lipschitz constant, so no crossing is stepped over;
/// two accelerations: a secant step that lands past the level brackets the crossing (regula
/// falsi), and where the steps fall below 1e-6 rad (a shallow well of the margin, the thin necks
/// of COMPLETE.md section 3) the well is bracketed by doubling and its minimum found by golden
/// section; the walk jumps over it when that minimum stays above the level. The second is a
/// numerical judgement (a well with two minima in 1e-6 rad could hide a crossing), documented in
/// docs/math.md; the exact path does not rely on it.
/// `start`, when set, is a fit at (or near) `from` whose basis the first probe tries (a walk
/// that goes on where another stopped: a cold fit costs ~13 warm ones).
/// `check`: how a secant step's crossing is made the first one (jam_walk.cpp): Sampled (three
/// samples before it past 32 Lipschitz steps: the motion walks, calibrated on it) or Covered
/// (Lipschitz steps cover the way to it: the static test, whose walks start at a hole's peak).
/// `bounded`: a walk falling to its level (sign +1) also steps as far as a lower bound of the
/// margin from each fit stays above the level (a first harmonic in theta: the Farkas weights of
/// the fit's contacts, jam_walk.cpp), when that is farther than the Lipschitz step; where one
/// basis of contacts lasts the bound is the margin, and a shallow, wide hole is crossed in a few
/// steps instead of thousands. Used by the motion walks (complete MaxICS); the static test and
/// hole_interval, whose slabs the certifier's proofs were tuned on, keep Lipschitz steps.
enum class SecantCheck { Sampled, Covered };
JamWalk walk_jam(const CompleteSlices& sl, double from, double sigma, double length, double level, double eta,
                 double sign, int* evaluations, const FitHint* start = nullptr,
                 SecantCheck check = SecantCheck::Sampled, bool bounded = false);

/// The same walk on max(jam margin of `first`, jam margin of `second`) (sign +1): the first
/// orientation where both configurations are jammed to below the level. For a step of one disc
/// along a line these are the step's two ends, and the jam margin at a fixed orientation is
/// convex in the travel (docs/math.md, section 7), so there it stays below the level
/// throughout the step. `went_negative` follows `first`. Bounded (walk_jam).
JamWalk walk_jam_joint(const CompleteSlices& first, const CompleteSlices& second, double from, double sigma,
                       double length, double level, double eta, int* evaluations,
                       const FitHint* start_first = nullptr, const FitHint* start_second = nullptr);

/// A hint for the next fit at orientation theta from a fit there (object frame).
inline FitHint hint_from(const OffsetFit& fit, double theta) { return {rotate(theta, fit.u), fit.contacts, true}; }

}  // namespace ics::kernel::complete_detail
