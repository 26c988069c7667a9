// The plan viewer page: the plan and its verdicts as embedded JSON, drawn by an inline script.
#include "ics/view/viewer.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "ics/io/error.hpp"
#include "ics/io/json.hpp"
#include "ics/kernel/scene.hpp"

namespace ics::view {
using json = nlohmann::ordered_json;

namespace {

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

/// JSON text safe inside a <script> element ("</script>" in a label cannot end it).
std::string script_safe(std::string s) {
  for (size_t p = 0; (p = s.find("</", p)) != std::string::npos; p += 3) s.replace(p, 2, "<\\/");
  return s;
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// The page: layout, controls, drawing. DATA is inserted before it.
const char* kPage = R"JS(
"use strict";
const errors = [];
window.addEventListener("error", e => { errors.push(String(e.message)); showErrors(); });
function showErrors() { const el = document.getElementById("errors"); if (el) el.textContent = errors.join("\n"); }
const F = DATA.frames, N = F.length - 1, R = DATA.radius, poly = DATA.polygon;
// The frame where the approach moves end: before it the discs do not cage the object, and the
// three lines' triangle is no cage slice (it was drawn as one, a large triangle around the
// object, from the discs' home positions).
const CAGED_FROM = (() => { let a = 0; while (a < N && F[a + 1].approach) a++; return a; })();
const col = ["#d62728", "#2ca02c", "#1f77b4"];
const verdictColour = {certified: "#1a7f37", critical: "#b35900", undecided: "#6e40c9", refuted: "#cf222e"};
// Inward unit normals and offsets of the contacted edges (object frame): n . y >= c inside.
const nrm = DATA.contact_edges.map(e => {
  const a = poly[e], b = poly[(e + 1) % poly.length], dx = b[0] - a[0], dy = b[1] - a[1], L = Math.hypot(dx, dy);
  const n = [-dy / L, dx / L];
  return {n, c: n[0] * a[0] + n[1] * a[1]};
});
function place(p) {  // the polygon at pose p
  const c = Math.cos(p[2]), s = Math.sin(p[2]);
  return poly.map(v => [c * v[0] - s * v[1] + p[0], s * v[0] + c * v[1] + p[1]]);
}
// The area centroid (object frame): the viewer follows it rather than the frame's origin. Taken
// about the first vertex: about the frame's origin, a polygon written 5e5 from it lost its area to
// cancellation (products of 2.5e11 for an area of 1e-5), the centroid fell off the picture, and its
// path and the discs' labels with it.
const cen = (() => { let a = 0, x = 0, y = 0; const o = poly[0];
  for (let k = 0; k < poly.length; k++) {
    const p = [poly[k][0] - o[0], poly[k][1] - o[1]], q0 = poly[(k + 1) % poly.length], q = [q0[0] - o[0], q0[1] - o[1]];
    const w = p[0] * q[1] - q[0] * p[1];
    a += w; x += (p[0] + q[0]) * w; y += (p[1] + q[1]) * w; }
  return [o[0] + x / (3 * a), o[1] + y / (3 * a)]; })();
function centroid(p) { const c = Math.cos(p[2]), s = Math.sin(p[2]); return [c * cen[0] - s * cen[1] + p[0], s * cen[0] + c * cen[1] + p[1]]; }
// The view box: every pose's polygon and every disc, with a margin; y up.
let bx0 = Infinity, bx1 = -Infinity, by0 = Infinity, by1 = -Infinity;
function grow(x, y, m) { bx0 = Math.min(bx0, x - m); bx1 = Math.max(bx1, x + m); by0 = Math.min(by0, y - m); by1 = Math.max(by1, y + m); }
for (const f of F) { for (const v of place(f.pose)) grow(v[0], v[1], 0); for (const d of f.discs) grow(d[0], d[1], R); }
{ const m = 0.06 * Math.max(bx1 - bx0, by1 - by0, 1e-300); bx0 -= m; bx1 += m; by0 -= m; by1 += m; }
const whole = [bx0, bx1, by0, by1];
let diam = 0;
for (const a of poly) for (const b of poly) diam = Math.max(diam, Math.hypot(a[0] - b[0], a[1] - b[1]));
// A plan that travels far is followed by default: a window of 8 diameters around the object.
const farPlan = Math.max(bx1 - bx0, by1 - by0) > 20 * (diam + 2 * R);
const W = 760, H = 560;
let S = 1, ox = 0, oy = 0;
function frameView(c) {
  if (document.getElementById("follow").checked) {
    const h = 4 * (diam + 2 * R);
    bx0 = c[0] - h; bx1 = c[0] + h; by0 = c[1] - h * H / W; by1 = c[1] + h * H / W;
  } else [bx0, bx1, by0, by1] = whole;
  S = Math.min(W / (bx1 - bx0), H / (by1 - by0));
  ox = (W - S * (bx1 - bx0)) / 2; oy = (H - S * (by1 - by0)) / 2;
}
const X = x => ox + (x - bx0) * S, Y = y => H - oy - (y - by0) * S;
const MIN_DISC_PX = 4;
let discPx = 4, discsEnlarged = false;
const fmt = v => Math.abs(v) >= 1e5 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(6) : v.toFixed(6);
const pts = a => a.map(v => X(v[0]).toFixed(2) + "," + Y(v[1]).toFixed(2)).join(" ");
const lerp = (a, b, u) => a + (b - a) * u;

let t = 0, playing = false, speed = 1, last = null;
function stateAt(t) {
  const i = Math.min(Math.floor(t), N), j = Math.min(i + 1, N), u = t - i;
  const A = F[i], B = F[j];
  return {i, u, discs: [0, 1, 2].map(k => [lerp(A.discs[k][0], B.discs[k][0], u), lerp(A.discs[k][1], B.discs[k][1], u)]),
          pose: [0, 1, 2].map(c => lerp(A.pose[c], B.pose[c], u))};
}
// The cage slice T(theta): reference-point positions p with every disc outside its grown edge
// line, (R n_i) . p >= (R n_i) . Q_i - c_i + r; a triangle when non-empty.
function slice(discs, th) {
  const c = Math.cos(th), s = Math.sin(th);
  const L = nrm.map((e, i) => { const m = [c * e.n[0] - s * e.n[1], s * e.n[0] + c * e.n[1]];
    return {m, h: m[0] * discs[i][0] + m[1] * discs[i][1] - e.c + R}; });
  const out = [];
  for (let a = 0; a < 3; a++) {
    const p = L[a], q = L[(a + 1) % 3], det = p.m[0] * q.m[1] - p.m[1] * q.m[0];
    if (Math.abs(det) < 1e-15) return null;
    const x = (p.h * q.m[1] - q.h * p.m[1]) / det, y = (p.m[0] * q.h - q.m[0] * p.h) / det;
    const r3 = L[(a + 2) % 3];
    if (r3.m[0] * x + r3.m[1] * y < r3.h - 1e-12 * (Math.abs(r3.h) + 1)) return null;
    out.push([x, y]);
  }
  return out;
}
function niceLength(w) { const e = Math.pow(10, Math.floor(Math.log10(w))); for (const k of [5, 2, 1]) if (k * e <= w) return k * e; return e; }
function draw() {
  const st = stateAt(t), i = st.i, f = F[i], next = F[Math.min(i + 1, N)];
  frameView(centroid(st.pose));
  discPx = Math.max(MIN_DISC_PX, R * S); discsEnlarged = R * S < MIN_DISC_PX;
  document.getElementById("radius").textContent = "disc radius " + R + (discsEnlarged ? " (discs drawn at " + MIN_DISC_PX + " px to be seen)" : "");
  let g = "";
  // The path of the object's reference point (faint: all of it; dark: travelled).
  g += '<polyline points="' + pts(F.map(q => centroid(q.pose))) + '" style="fill:none;stroke:#c9b78f;stroke-width:1"/>';
  g += '<polyline points="' + pts(F.slice(0, i + 1).map(q => centroid(q.pose)).concat([centroid(st.pose)])) + '" style="fill:none;stroke:#8a6d3b;stroke-width:2"/>';
  g += '<polygon points="' + pts(place(F[0].pose)) + '" style="fill:none;stroke:#777;stroke-width:1;stroke-dasharray:2,3"/>';
  g += '<polygon points="' + pts(place(F[N].pose)) + '" style="fill:none;stroke:#1a7f37;stroke-width:1.5;stroke-dasharray:7,4"/>';
  g += '<polygon points="' + pts(place(st.pose)) + '" style="fill:#f2e6c9;stroke:#8a6d3b;stroke-width:1.5"/>';
  // On top of the object (it usually lies inside it), translucent.
  let sliceShown = false;
  if (document.getElementById("showSlice").checked && t >= CAGED_FROM) {
    // T(theta) holds the frame's origin; shifted by R(theta) c it holds the centroid.
    const T = slice(st.discs, st.pose[2]), c0 = centroid([0, 0, st.pose[2]]);
    if (T) g += '<polygon points="' + pts(T.map(v => [v[0] + c0[0], v[1] + c0[1]])) + '" style="fill:#6f42c1;fill-opacity:0.25;stroke:#6f42c1;stroke-width:1"/>';
    sliceShown = !!T;
  }
  const cp = centroid(st.pose);
  g += '<path d="M' + (X(cp[0]) - 5) + ',' + Y(cp[1]) + 'h10M' + X(cp[0]) + ',' + (Y(cp[1]) - 5) + 'v10" style="stroke:#8a6d3b"/>';
  if (i < N) {  // the move in progress or next
    const k = next.moving, a = f.discs[k], b = next.discs[k];
    g += '<line x1="' + X(a[0]) + '" y1="' + Y(a[1]) + '" x2="' + X(b[0]) + '" y2="' + Y(b[1]) + '" style="stroke:' + col[k] + ';stroke-width:1.5;stroke-dasharray:5,3"/>';
  }
  for (let k = 0; k < 3; k++) {
    const d = st.discs[k];
    g += '<circle cx="' + X(d[0]) + '" cy="' + Y(d[1]) + '" r="' + discPx + '" style="fill:' + col[k] + ';fill-opacity:0.45;stroke:' + col[k] + '"/>';
    // The label on the disc's far side from the object's centroid (at its upper right it sat on
    // the object when the discs are large), kept inside the picture.
    const dx = X(d[0]) - X(cp[0]), dy = Y(d[1]) - Y(cp[1]), dl = Math.hypot(dx, dy) || 1;
    const lx = Math.min(W - 8, Math.max(8, X(d[0]) + dx / dl * (discPx + 9)));
    const ly = Math.min(H - 4, Math.max(12, Y(d[1]) + dy / dl * (discPx + 9) + 4));
    g += '<text x="' + lx + '" y="' + ly + '" text-anchor="middle" style="font-size:12px;fill:' + col[k] + '">' + k + '</text>';
  }
  // Scale bar.
  const len = niceLength((bx1 - bx0) / 5);
  g += '<g transform="translate(16,' + (H - 18) + ')"><line x1="0" y1="0" x2="' + len * S + '" y2="0" style="stroke:#333;stroke-width:2"/>' +
       '<line x1="0" y1="-4" x2="0" y2="4" style="stroke:#333"/><line x1="' + len * S + '" y1="-4" x2="' + len * S + '" y2="4" style="stroke:#333"/>' +
       '<text x="0" y="-7" style="font-size:11px">' + Number(len.toPrecision(1)) + '</text></g>';
  document.getElementById("view").innerHTML = g;
  // Text: where we are, the move, the pose, the verdict of the move.
  const at = i === N && st.u === 0;
  document.getElementById("where").textContent = "step " + i + " of " + N;
  document.getElementById("label").textContent =
    i === 0 && st.u === 0 ? "start" + (N > 0 ? "; next: move 1 (disc " + F[1].moving + ", " + F[1].label + ")" : "")
    : (st.u === 0 ? "after move " + i + " (disc " + f.moving + ", " + f.label + ")" : "move " + (i + 1) + " (disc " + next.moving + ", " + next.label + ")")
      + (at ? "; the end" : "");
  document.getElementById("pose").textContent = "object pose x = " + fmt(st.pose[0]) + ", y = " + fmt(st.pose[1]) + ", theta = " + st.pose[2].toFixed(6) + " rad";
  const s = document.getElementById("state");
  s.dataset.step = String(i); s.dataset.steps = String(N);
  s.dataset.pose = st.pose.map(v => String(v)).join(",");
  s.dataset.centroid = centroid(st.pose).map(v => String(v)).join(",");  // the "+" drawn (tests read it)
  s.dataset.verdict = DATA.verdict || "not certified";
  s.dataset.errors = String(errors.length);
  s.dataset.slice = sliceShown ? "shown" : t < CAGED_FROM ? "before the cage" : "none";
  const sc = document.getElementById("scrub"); if (Number(sc.value) !== i) sc.value = String(i);
  document.getElementById("play").textContent = playing ? "pause" : "play";
  const rows = document.querySelectorAll("#steps tr[data-k]");
  rows.forEach(r => r.classList.toggle("current", Number(r.dataset.k) === i));
  const cur = document.querySelector('#steps tr[data-k="' + i + '"]'), side = document.getElementById("side");
  if (cur && (cur.offsetTop < side.scrollTop || cur.offsetTop + cur.offsetHeight > side.scrollTop + side.clientHeight))
    side.scrollTop = cur.offsetTop - side.clientHeight / 2;
  if (!playing && history.replaceState) history.replaceState(null, "", "#step=" + i);
}
function go(k) { playing = false; t = Math.max(0, Math.min(N, k)); draw(); }
function frame(now) {
  if (!playing) return;
  if (last !== null) t += speed * (now - last) / 700;
  last = now;
  if (t >= N) { t = N; playing = false; }
  draw();
  if (playing) requestAnimationFrame(frame);
}
function toggle() { if (playing) { playing = false; draw(); return; } if (t >= N) t = 0; playing = true; last = null; draw(); requestAnimationFrame(frame); }
function build() {
  document.getElementById("verdict").innerHTML = DATA.verdict
    ? 'exact verdict: <b style="color:' + verdictColour[DATA.verdict] + '">' + DATA.verdict + '</b> (start ' + DATA.start + '; ' + DATA.verdict_source + ')'
    : 'not certified here (run <code>ics view</code> without <code>--no-certify</code>, or give <code>--report</code>)';
  document.getElementById("follow").checked = farPlan;
  document.getElementById("follow").addEventListener("change", draw);
  const sc = document.getElementById("scrub"); sc.max = String(N);
  sc.addEventListener("input", () => go(Number(sc.value)));
  document.getElementById("play").addEventListener("click", toggle);
  document.getElementById("back").addEventListener("click", () => go(Math.ceil(t) - 1));
  document.getElementById("fwd").addEventListener("click", () => go(Math.floor(t) + 1));
  document.getElementById("reset").addEventListener("click", () => go(0));
  document.getElementById("speed").addEventListener("change", e => { speed = Number(e.target.value); });
  document.getElementById("showSlice").addEventListener("change", draw);
  document.addEventListener("keydown", e => {
    if (e.target && e.target.tagName === "SELECT") return;
    if (e.key === " ") { e.preventDefault(); toggle(); }
    else if (e.key === "ArrowRight") { e.preventDefault(); go(Math.floor(t) + 1); }
    else if (e.key === "ArrowLeft") { e.preventDefault(); go(Math.ceil(t) - 1); }
    else if (e.key === "Home") { e.preventDefault(); go(0); }
    else if (e.key === "End") { e.preventDefault(); go(N); }
  });
  const view = document.getElementById("view");
  view.addEventListener("mousemove", e => { const b = view.getBoundingClientRect();
    const x = bx0 + (e.clientX - b.left - ox) / S, y = by0 + (H - oy - (e.clientY - b.top)) / S;
    document.getElementById("mouse").textContent = "(" + fmt(x) + ", " + fmt(y) + ")"; });
  // The step list.
  let h = '<tr><th>#</th><th>disc</th><th>move</th><th>verdict</th><th>min margin</th></tr>';
  // With approach moves first, the start's verdict is the cage's where they end.
  let A = 0;
  while (A < N && F[A + 1].approach) A++;
  const startLabel = A > 0 ? "start (its cage: at the end of move " + A + ")" : "start";
  for (let k = 0; k <= N; k++) {
    const q = F[k], v = q.verdict || "";
    h += '<tr data-k="' + k + '"><td>' + k + '</td><td>' + (k === 0 ? "" : q.moving) + '</td><td>' +
         (k === 0 ? startLabel : q.label.replace(/&/g, "&amp;").replace(/</g, "&lt;") + (q.approach ? " (approach)" : "")) +
         '</td><td style="color:' + (verdictColour[v] || "#666") + '">' + (k === 0 ? (DATA.start || "") : v) +
         (q.decided_by ? ' <span class="by">' + q.decided_by + '</span>' : "") + '</td><td>' +
         (q.min_margin === null || q.min_margin === undefined ? "" : q.min_margin === 0 ? "0" : Number(q.min_margin).toPrecision(3)) + '</td></tr>';
  }
  const tb = document.getElementById("steps"); tb.innerHTML = h;
  tb.addEventListener("click", e => { const r = e.target.closest("tr[data-k]"); if (r) go(Number(r.dataset.k)); });
  const m = /step=(\d+)/.exec(location.hash); t = m ? Math.min(N, Number(m[1])) : 0;
  draw();
}
build();
)JS";

}  // namespace

VerdictInfo verdict_info(const certify::Report& report) {
  VerdictInfo v;
  const bool complete = report.criterion == kernel::Criterion::Complete;
  // Which criterion decided, and how (the complete one proves on boxes: the filter, then MPFI).
  v.source = std::string(complete ? "ics certify --criterion complete" : "ics certify") +
             (report.exact_only ? " --exact-only" : complete ? " (boxes: interval filter, then MPFI)" : " (interval filter, then exact)");
  v.verdict = certify::to_string(report.verdict);
  v.start = certify::to_string(report.start);
  for (const auto& s : report.steps)
    v.steps.push_back({certify::to_string(s.verdict), s.min_margin, s.approach ? "exact" : certify::to_string(s.decided_by)});
  return v;
}

VerdictInfo verdict_info_from_json(const std::string& text, size_t plan_steps, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw io::InputError("--report", "not JSON: " + std::string(e.what()));
  }
  if (!j.is_object() || !j.contains("verdict") || !j.contains("steps") || !j["steps"].is_array())
    throw io::InputError("--report", "not an `ics certify --json` report (no \"verdict\" and \"steps\")");
  if (j["steps"].size() != plan_steps)
    throw io::InputError("--report", "has " + std::to_string(j["steps"].size()) + " steps, the plan " +
                                         std::to_string(plan_steps) + ": a report of another plan");
  VerdictInfo v;
  v.source = "report " + source;
  if (j.contains("criterion") && j["criterion"].is_string()) v.source += ", " + j["criterion"].get<std::string>() + " criterion";
  v.verdict = j["verdict"].get<std::string>();
  v.start = j.value("start", std::string());
  for (const auto& s : j["steps"]) {
    VerdictInfo::Step st;
    st.verdict = s.value("verdict", std::string());
    st.min_margin = s.contains("min_margin") && s["min_margin"].is_number() ? s["min_margin"].get<double>() : NAN;
    st.decided_by = s.value("decided_by", std::string());
    v.steps.push_back(st);
  }
  return v;
}

std::string plan_viewer_html(const io::PlanSpec& plan, const std::optional<VerdictInfo>& verdicts, const std::string& title) {
  const kernel::Scene s = io::to_kernel(plan.scene);
  if (auto e = kernel::validate_polygon(s.polygon)) throw io::InputError("scene." + e->field, e->message);
  json d;
  d["title"] = title;
  d["polygon"] = json::array();
  for (const auto& v : s.polygon) d["polygon"].push_back({v.x(), v.y()});
  d["radius"] = s.disc_radius;
  d["contact_edges"] = {s.contact_edges[0], s.contact_edges[1], s.contact_edges[2]};
  std::array<kernel::Vec2, 3> discs = s.discs;
  std::array<double, 3> pose{s.object_pose.x, s.object_pose.y, s.object_pose.theta};
  auto frame = [&](int moving, const std::string& label, bool approach) {
    json f{{"discs", json::array()}, {"pose", {pose[0], pose[1], pose[2]}}, {"moving", moving}, {"label", label},
           {"approach", approach}};
    for (const auto& q : discs) f["discs"].push_back({q.x(), q.y()});
    return f;
  };
  d["frames"] = json::array();
  d["frames"].push_back(frame(-1, "start", false));
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    const auto& st = plan.steps[i];
    discs[st.disc] = kernel::Vec2(st.to[0].value, st.to[1].value);
    if (st.object_pose) pose = {(*st.object_pose)[0].value, (*st.object_pose)[1].value, (*st.object_pose)[2].value};
    json f = frame(st.disc, st.label.empty() ? "move " + std::to_string(i + 1) : st.label, st.approach);
    if (verdicts && i < verdicts->steps.size()) {
      f["verdict"] = verdicts->steps[i].verdict;
      f["min_margin"] = number_or_null(verdicts->steps[i].min_margin);
      f["decided_by"] = verdicts->steps[i].decided_by;
    }
    d["frames"].push_back(f);
  }
  if (verdicts) {
    d["verdict"] = verdicts->verdict;
    d["start"] = verdicts->start;
    d["verdict_source"] = verdicts->source;
  }
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + html_escape(title) + "</title>\n";
  h += R"(<style>
body{font-family:sans-serif;margin:12px;color:#222}
#main{display:flex;gap:14px;align-items:flex-start}
#view{border:1px solid #ccc;background:#fff}
#side{max-height:600px;overflow:auto;border:1px solid #ddd;min-width:380px}
#steps{border-collapse:collapse;font-size:12px}#steps td,#steps th{padding:2px 6px;border-bottom:1px solid #eee;text-align:left}
#steps tr.current{background:#fff3c4}#steps tr[data-k]{cursor:pointer}.by{color:#888;font-size:10px}
#controls button{min-width:56px}#controls{margin:6px 0}.info{font-size:13px;margin:3px 0}
.legend span{margin-right:12px;font-size:12px}#errors{color:#cf222e;white-space:pre}
</style></head><body>
)";
  h += "<h3>" + html_escape(title) + "</h3>\n";
  h += R"(<div class="info" id="verdict"></div>
<div id="controls"><button id="reset" title="Home">reset</button> <button id="back" title="left arrow">&#9664; back</button>
<button id="play" title="space">play</button> <button id="fwd" title="right arrow">forward &#9654;</button>
<input id="scrub" type="range" min="0" value="0" style="width:300px;vertical-align:middle">
speed <select id="speed"><option value="0.5">0.5x</option><option value="1" selected>1x</option><option value="2">2x</option><option value="4">4x</option><option value="16">16x</option></select>
<label><input id="showSlice" type="checkbox" checked> cage slice T(theta)</label>
<label><input id="follow" type="checkbox"> follow the object</label></div>
<div class="info"><b id="where"></b>: <span id="label"></span></div>
<div class="info" id="pose"></div>
<div id="main"><div><svg id="view" width="760" height="560" role="img" aria-label="the plan at the current step"></svg>
<div class="legend"><span style="color:#8a6d3b">&#9632; object (+ its centroid, and the centroid's path)</span><span style="color:#777">&#9633; start (dotted)</span><span style="color:#1a7f37">&#9633; end of the plan (dashed)</span><span style="color:#6f42c1">&#9632; cage slice T(theta): where the centroid may be at this orientation (once the approach moves end)</span></div>
<div class="info"><span id="radius"></span>; pointer at <span id="mouse">-</span>. Keys: space play/pause, arrows step, Home/End.</div></div>
<div id="side"><table id="steps"></table></div></div>
<div id="state" hidden></div><div id="errors"></div>
<script>
const DATA = )";
  h += script_safe(d.dump()) + ";\n" + kPage + "</script></body></html>\n";
  return h;
}

}  // namespace ics::view
