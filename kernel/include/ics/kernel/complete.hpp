// The complete caging test (COMPLETE.md): is the object's component of free poses bounded?
#pragma once

#include <array>
#include <string>
#include <vector>

#include "ics/kernel/scene.hpp"

namespace ics::kernel {

/// The paper's criterion (contact segments enclose the slice; sufficient only) or the complete one.
enum class Criterion { Ics, Complete };
const char* to_string(Criterion c);

/// A contact of a disc with a feature of the polygon (object frame).
struct FeatureContact {
  int disc = 0;
  bool vertex = false;  ///< vertex `index`, else edge `index` (from vertex index to index + 1)
  int index = 0;
};

/// The smallest offset s such that a translate of P (+) D(s) (P (-) D(|s|) for s < 0) holds
/// the given object-frame points: min over u of max_i sd(q_i - u, P). Three points: the
/// triple intersection of the C-obstacles is non-empty iff s < r. Two points: the pair's
/// C-obstacles meet iff s < r.
struct OffsetFit {
  /// Which stage of the search found a minimum that passed the optimality check (each stage runs
  /// only when the ones before it failed): the previous fit's basis, the pieces of each point's
  /// nearest feature, of its neighbourhood, of every feature within two of the nearest, of all.
  enum class Search { Basis, Local, Neighbourhood, Wide, Every };
  double s = 0.0;
  Vec2 u = Vec2::Zero();                ///< a minimiser (the translation, object frame)
  std::vector<FeatureContact> contacts;  ///< the features of the basis at the minimum
  Search search = Search::Basis;
};

/// Where a walk in theta was: the last minimiser (a translation, world frame of the slices)
/// and its basis; the next fit tries that basis first.
struct FitHint {
  Vec2 tau = Vec2::Zero();
  std::vector<FeatureContact> basis;
  bool set = false;
};

/// The end of an orientation interval of the hole.
struct HoleEnd {
  enum class Kind {
    Jam,      ///< the triple intersection appears: the hole shrinks to a point
    Opening,  ///< pair (i, j) separates: the hole opens to the outside
    Critical, ///< both at once, within the tolerance
    None,     ///< the interval is the whole circle
  };
  Kind kind = Kind::None;
  double theta = 0.0;
  int i = -1, j = -1;                  ///< the pair, for an opening
  std::vector<FeatureContact> contacts;  ///< the jam's contacts
};
const char* to_string(HoleEnd::Kind k);

enum class CompleteStatus {
  Caged,         ///< both ends of the object's interval are jams (or it is the whole circle)
  Escapes,       ///< an end opens, or there is no hole around the object at its orientation
  InvalidInput,  ///< the scene fails validation
  Collides,      ///< a disc overlaps the object beyond the tolerance
};
const char* to_string(CompleteStatus s);

/// Why an escaping configuration escapes.
enum class EscapeReason {
  None,         ///< caged
  PairApart,    ///< at the object's orientation a pair of C-obstacles does not meet
  Triple,       ///< at the object's orientation the three C-obstacles have a common point
  OutsideHole,  ///< the hole exists but the object's translation is not in it
  Opening,      ///< an end of the object's interval is an opening
};
const char* to_string(EscapeReason r);

struct CompleteOptions {
  /// Relative to the polygon's diameter: overlaps below this count as touching; a jam margin
  /// within it of zero is a jam (an immobilizing start has a one-point interval). Never below
  /// the scene's own rounding, 16 units in the last place of its largest coordinate.
  double contact_tolerance = kDefaultOverlapTolerance;
  /// Relative to the diameter: a pair margin and a jam margin both within it of zero at an end
  /// make that end Critical.
  double critical_tolerance = 1e-9;
};

struct CompleteCage {
  CompleteStatus status = CompleteStatus::InvalidInput;
  EscapeReason reason = EscapeReason::None;
  std::string message;
  double lo = 0.0, hi = 0.0;  ///< the object's orientation interval [lo, hi] (lo <= theta_0 <= hi)
  bool whole_circle = false;
  HoleEnd lower, upper;
  /// Caged: the smallest pair margin over the interval (a length: how far the nearest pair is
  /// from letting the object through), at margin_theta by pair margin_pair. Escapes: minus the
  /// jam margin at the opening end (how far the hole is from closing there), <= 0.
  double margin = 0.0;
  double margin_theta = 0.0;
  std::array<int, 2> margin_pair{-1, -1};
  int evaluations = 0;  ///< jam-margin evaluations
  bool caged() const { return status == CompleteStatus::Caged; }
};

/// The scene's own rounding: 16 units in the last place of its largest coordinate (distances
/// computed from double coordinates are uncertain by that much; an exact grasp written at an
/// offset of 1e6 overlaps by ~1e-10).
double scene_rounding(const Scene& scene);

/// The complete test of a static configuration, r >= 0.
CompleteCage caged(const Scene& scene, const CompleteOptions& options = {});

/// The orientation interval of the hole at orientation theta, whatever the object's translation
/// (the complete test without its collision and in-hole checks): for following a hole the object
/// may have been pushed around in, and for proposing certificates to the exact certifier. Its
/// scan checks secant steps by samples only (as the motion walks do; `caged` covers them with
/// Lipschitz steps): the interval may reach across a jam band into a neighbouring hole, still
/// bounded by jams (a valid slab for a proof, which is what the certifier needs; the certifier's
/// regression tests lost proofs with the covered scan).
CompleteCage hole_interval(const Scene& scene, double theta, const CompleteOptions& options = {});

/// The slice functions of a configuration, for tests and pictures: in the frame where the
/// object's centroid (here and below: the mean of its vertices) is at the origin at its scene pose.
class CompleteSlices {
 public:
  explicit CompleteSlices(const Scene& scene);
  /// The same configuration with disc k's centre at `world` (the polygon's data are kept: a
  /// motion walk makes five configurations per step of one disc, and P - P is a hull of n^2 points).
  CompleteSlices with_disc(int k, const Vec2& world) const;
  /// r - sd(R(-theta)(Q_i - Q_j), P - P) / 2: > 0 iff the C-obstacles of i and j meet.
  double pair_margin(int i, int j, double theta) const;
  /// s*(theta) - r (OffsetFit of the three discs): >= 0 iff there is no common point.
  /// `hint`, when set, is the previous fit of a walk in theta (its basis is tried first, the
  /// search starts at its minimiser); it receives this one's.
  double jam_margin(double theta, OffsetFit* fit = nullptr, FitHint* hint = nullptr) const;
  OffsetFit fit(double theta, const std::vector<int>& discs, const FitHint* hint = nullptr) const;
  /// The same for `count` (1 to 3) discs `discs[0..count)`.
  OffsetFit fit(double theta, const int* discs, int count, const FitHint* hint = nullptr) const;
  /// The first t in [0, length] with pair_margin(i, j, from + sigma t) = level, or infinity:
  /// in closed form, where the circle of R(-theta)(Q_i - Q_j) meets the offset boundary of P - P
  /// (lines of its edges, circles of its vertices). A touch counts as a crossing.
  double pair_first_level(int i, int j, double from, double sigma, double level, double length) const;
  /// sd(x, P) for P centred (polygon()), with its nearest feature, in one pass over the edges'
  /// lines (signed_distance_feature's value to rounding; its feature but at near ties).
  double polygon_distance(const Vec2& x, bool* vertex, int* index) const;
  /// Lipschitz constants in theta.
  double pair_lipschitz(int i, int j) const;
  double jam_lipschitz() const { return jam_lip_; }
  const std::vector<Vec2>& polygon() const { return poly_; }        ///< centred at its centroid
  const std::vector<Vec2>& difference_body() const { return diff_; } ///< P - P, counter-clockwise
  const std::array<Vec2, 3>& discs() const { return discs_; }        ///< relative to origin()
  Vec2 origin() const { return origin_; }                            ///< world point of the centroid at the scene pose
  Vec2 centroid() const { return centroid_; }                        ///< object frame
  double radius() const { return r_; }
  double diameter() const { return diam_; }
  /// Scene pose of the object whose centroid is at world origin() + tau, orientation theta.
  Pose scene_pose(const Vec2& tau, double theta) const;
  /// Smallest of sd(R(-theta)(Q_i - tau), P) - r: > 0 iff the pose is free.
  double clearance(const Vec2& tau, double theta) const;
  /// The object at (tau, theta) lies in the hole: the triangle of pair points winds around it.
  bool in_hole(const Vec2& tau, double theta) const;
  /// Where the hole is deepest in [lo, hi]: the orientation of the largest jam margin, by golden
  /// section (`iterations` steps, or until the bracket is narrower than 1e-15 rad; exact for a
  /// margin unimodal there). Near a closing move's end the hole is a flat region of margins
  /// ~1e-9 wide, and only its deepest point is of use to a certificate.
  double deepest_hole(double lo, double hi, int iterations) const;

 private:
  std::vector<Vec2> poly_, normals_, diff_;  ///< P centred, its outward normals, P - P
  std::vector<double> offsets_;
  std::vector<Vec2> diff_normals_;       ///< outward unit normals of P - P's edges
  std::vector<double> diff_offsets_;     ///< and their lines' offsets
  /// sd(x, P - P) in one pass over its lines (as the offset fit's), equal to signed_distance's
  /// to rounding: the pair margins' inner loop.
  double diff_distance(const Vec2& x) const;
  void set_jam_lipschitz();
  std::array<Vec2, 3> discs_;
  Vec2 origin_, centroid_;
  double r_ = 0, diam_ = 1, jam_lip_ = 0;
  friend struct OffsetSolver;
};

/// Signed distance from p to a convex CCW polygon (negative inside), with the nearest feature.
double signed_distance_feature(const std::vector<Vec2>& polygon, const Vec2& p, bool* vertex, int* index);

}  // namespace ics::kernel

#include "ics/kernel/max_ics.hpp"

namespace ics::kernel {

/// What ends a motion under the complete criterion.
struct CompleteMotionEvent {
  enum class Kind {
    Opening,   ///< pair (i, j) separates at theta inside a reachable interval or at its end
    Merge,     ///< a reachable interval joins, across a closing neck, one that opens at pair (i, j)
    Vanishes,  ///< a reachable interval shrinks to nothing: the object, if there, is squeezed (closing move)
    Limit,     ///< still caged after the largest travel searched
  };
  Kind kind = Kind::Opening;
  double theta = 0.0;
  int i = -1, j = -1;
};
const char* to_string(CompleteMotionEvent::Kind k);

/// The orientation intervals the object may be in under a motion (COMPLETE.md section 4): the
/// state a sequence of disc moves carries from one move to the next. Each interval is a hole's
/// orientation range; splits are kept, so there may be several.
struct ReachableSet {
  std::vector<std::array<double, 2>> intervals;  ///< [lo, hi], increasing, disjoint, unwrapped
  bool contains(double theta) const;             ///< modulo 2 pi
};

struct CompleteMaxIcs {
  MaxIcsStatus status = MaxIcsStatus::InvalidInput;
  std::string message;
  double max_ics = 0.0;  ///< distance along the unit direction
  CompleteMotionEvent event;
  CompleteCage start;    ///< the complete test at the start
  int steps = 0;         ///< accepted motion steps
  int evaluations = 0;   ///< jam-margin evaluations
  /// Where the object may be at the travel `CompleteMotionOptions::record_at` (when the motion is
  /// caged that far; empty otherwise).
  ReachableSet reach;
};

struct CompleteMotionOptions {
  CompleteOptions cage;
  /// Relative to the diameter: the event is located to within this travel.
  double travel_tolerance = 1e-10;
  /// Relative to the diameter: the largest travel searched.
  double max_travel = 100.0;
  /// Relative to the diameter: a jam margin above minus this counts as hole when the walk scans
  /// for holes, so a jam band shallower than this joins the intervals on its sides (conservative:
  /// the object is taken to pass it). The walk uses at least the contact tolerance; a planner
  /// sets more so that none of its cages rests on a band its certificates cannot resolve.
  double hole_tolerance = 0.0;
  /// Relative to the diameter: the travel at which CompleteMaxIcs::reach is recorded (a check of
  /// one move: its length, with max_travel a little beyond it for a margin); <= 0: none.
  double record_at = 0.0;
};

/// The largest travel of disc k along dir keeping the object caged under the complete
/// criterion (COMPLETE.md section 4). The set of orientation intervals the object can reach is
/// followed step by step, each step checked at its two ends: at a fixed orientation the jam
/// margin is convex and the pair margins concave in the travel (docs/math.md, section 7), so
/// an orientation jammed at both ends is a wall throughout the step and a pair meeting at both
/// ends meets throughout. A step of length D is taken if every pair meets at both ends over the
/// reachable intervals extended to the first walls, and each interval's hole lasts through it;
/// the travel is bisected to the tolerance. Splits are kept; a merge is seen as the extension
/// reaching an opening.
CompleteMaxIcs max_ics_complete(const Scene& scene, int k, const Vec2& dir, const CompleteMotionOptions& options = {});
/// The same from a reachable set (the object's pose in `scene` is not used; the set comes from a
/// previous motion): for checking a sequence of moves.
CompleteMaxIcs max_ics_complete(const Scene& scene, int k, const Vec2& dir, const ReachableSet& from,
                                const CompleteMotionOptions& options = {});

}  // namespace ics::kernel
