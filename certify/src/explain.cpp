// Explain: every exactly decided degeneracy of a scene or a plan, named and located.
#include <optional>

#include "exact_step.hpp"
#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "mpfi_interval.hpp"

namespace ics::certify {
using namespace exact;

namespace {

std::string condition_text(const Frame& f, const Condition& c) {
  return "the line of disc " + std::to_string(c.j) + " crossing the edge of disc " + std::to_string(c.i) + " (edge " +
         std::to_string(f.edges[c.i]) + ") at its end " + std::to_string(c.end) + " (vertex " +
         std::to_string((f.edges[c.i] + c.end) % f.vertices.size()) + ")";
}

std::string candidate_text(const Frame& f, const Family& fam, const Candidate& c) {
  if (c.condition < 0) return "the slice (the feasible arc appears, vanishes or becomes the circle)";
  return std::string(c.kind == std::string("contact") ? "the critical curve of " : "the minimum of the critical curve of ") +
         condition_text(f, fam.condition[c.condition]);
}

/// Parallel contacted edges, exactly (before make_frame refuses them).
std::vector<Degeneracy> parallel_edges(const io::SceneSpec& s) {
  std::vector<Degeneracy> out;
  const size_t n = s.polygon.size();
  std::array<QPoint, 3> d;
  for (int i = 0; i < 3; ++i) {
    const int e = s.contact_edges[i];
    if (e < 0 || e >= static_cast<int>(n)) throw io::InputError("contact_edges", "edge out of range");
    const QPoint a{rational(s.polygon[e][0].text), rational(s.polygon[e][1].text)};
    const QPoint b{rational(s.polygon[(e + 1) % n][0].text), rational(s.polygon[(e + 1) % n][1].text)};
    d[i] = {b[0] - a[0], b[1] - a[1]};
  }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (d[i][0] * d[j][1] - d[i][1] * d[j][0] == Q(0)) {
        const bool anti = d[i][0] * d[j][0] + d[i][1] * d[j][1] < Q(0);
        out.push_back({"parallel-edges",
                       "contacted edges " + std::to_string(s.contact_edges[i]) + " and " + std::to_string(s.contact_edges[j]) +
                           (anti ? " are exactly anti-parallel" : " are exactly parallel"),
                       "their normals cannot positively span with a third: no three-disc cage holds this object "
                       "(the slice is an unbounded strip)",
                       -1});
      }
  return out;
}

void explain_configuration(const Frame& f, const std::array<P2, 3>& qe, const std::array<QPoint, 3>* qr,
                           const Pose3& pose, int step, std::vector<Degeneracy>& out) {
  const Family fam = family(f, qe, -1, {Ex(0), Ex(0)});
  const Evaluation e = evaluate(fam, Ex(0));
  // Not a cage at all: said in the words `ics maxics` uses.
  const std::string problem = start_problem(f, qe, qr, pose, fam, e);
  if (!problem.empty()) {
    out.push_back({"not-caged", problem,
                   "the discs do not cage the object by the ICS criterion here: MaxICS is undefined and a plan "
                   "cannot start from it",
                   step});
    return;
  }
  if (e.slack_sign == 0)
    out.push_back({"exactly-immobilizing",
                   "the contact normals are exactly concurrent: the feasible arc is the single orientation " +
                       std::to_string(e.arc_centre) + " rad",
                   "the object is immobilized; a disc may only move to open the grasp (closing directions are refused)",
                   step});
  if (e.margin_sign == 0) {
    const Condition& c = fam.condition[e.worst];
    if (e.slack_sign == 0)
      out.push_back({"contact-at-edge-end", condition_text(f, c) + ": a contact lies exactly at an edge end",
                     "the cage holds with zero margin (verdict critical): any motion that lets the contact slide past the "
                     "vertex lets the object out",
                     step});
    else
      out.push_back({"zero-margin", condition_text(f, c) + " is exactly at the edge end on the feasible arc",
                     "the cage holds with zero margin (verdict critical)", step});
  }
}

}  // namespace

/// The exact frame, or the parallel contacted edges as findings (the polygon's own errors come
/// first, in the words of every command).
std::optional<Frame> frame_or_findings(const io::SceneSpec& scene, std::vector<Degeneracy>& out) {
  try {
    return make_frame(scene);
  } catch (const io::InputError& e) {
    if (e.field() != "contact_edges") throw;
    out = parallel_edges(scene);
    if (out.empty()) throw;
    return std::nullopt;
  }
}

std::vector<Degeneracy> explain_scene(const io::SceneSpec& scene) {
  std::vector<Degeneracy> out;
  const std::optional<Frame> frame = frame_or_findings(scene, out);
  if (!frame) return out;
  const Frame& f = *frame;
  std::array<QPoint, 3> qr;
  if (scene.discs) qr = disc_centres(scene);
  explain_configuration(f, disc_centres_exact(f, scene), scene.discs ? &qr : nullptr, pose_of(scene.object_pose), -1, out);
  return out;
}

std::vector<Degeneracy> explain_plan(const io::PlanSpec& plan) {
  std::vector<Degeneracy> out;
  const std::optional<Frame> frame = frame_or_findings(plan.scene, out);
  if (!frame) return out;
  const Frame& f = *frame;
  std::array<QPoint, 3> q = disc_centres(plan.scene);
  size_t i = 0;
  for (; i < plan.steps.size() && plan.steps[i].approach; ++i)
    q[plan.steps[i].disc] = {rational(plan.steps[i].to[0].text), rational(plan.steps[i].to[1].text)};
  {
    std::array<P2, 3> qe;
    for (int d = 0; d < 3; ++d) qe[d] = expr(q[d]);
    explain_configuration(f, qe, &q, pose_of(plan.scene.object_pose), -1, out);
  }
  for (; i < plan.steps.size(); ++i) {
    const auto& st = plan.steps[i];
    const QPoint to{rational(st.to[0].text), rational(st.to[1].text)};
    const QPoint step{to[0] - q[st.disc][0], to[1] - q[st.disc][1]};
    std::array<P2, 3> qe;
    for (int d = 0; d < 3; ++d) qe[d] = expr(q[d]);
    const Family fam = family(f, qe, st.disc, expr(step));
    const std::vector<Candidate> cands = candidates(fam);
    const Cells cells = make_cells(cands, Q(0), Q(1), true);
    for (const auto& [a, b] : cells.equal) {
      if (cands[a].condition < 0 || cands[b].condition < 0) continue;
      const Condition& ca = fam.condition[cands[a].condition];
      const Condition& cb = fam.condition[cands[b].condition];
      if (ca.i == cb.i && ca.j == cb.j) continue;  // the two ends of one crossing
      out.push_back({"coincident-events",
                     candidate_text(f, fam, cands[a]) + " and " + candidate_text(f, fam, cands[b]) +
                         " are attained at the same motion parameter",
                     "two critical events of different pairs happen at one configuration; the verdict is decided there "
                     "exactly",
                     static_cast<int>(i)});
    }
    for (const Root& r : cells.roots)
      if (cands[r.candidate].condition >= 0 && std::string(cands[r.candidate].kind) == "contact" &&
          is_multiple_root(cands[r.candidate], r))
        out.push_back({"tangent-critical-curve",
                       candidate_text(f, fam, cands[r.candidate]) + " is tangent to the contact curve at s = " +
                           decimal((r.lo + r.hi) / Q(2), 12),
                       "the critical curve touches the boundary of the feasible region without crossing it",
                       static_cast<int>(i)});
    const MotionResult m = certify_motion(f, q, st.disc, to);
    if (m.verdict == Verdict::Critical)
      out.push_back({"zero-margin-step", "step " + std::to_string(i) + " reaches a critical configuration exactly",
                     "caged, with zero margin somewhere on the step (verdict critical): any further motion breaks the cage",
                     static_cast<int>(i)});
    q[st.disc] = to;
  }
  return out;
}

}  // namespace ics::certify
