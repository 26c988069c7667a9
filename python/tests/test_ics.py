"""The Python module against the tool and against independent facts (run by ctest with pytest)."""
import json
import math
import os
import subprocess
import threading
from fractions import Fraction

import numpy as np
import pytest

import ics

ROOT = os.environ.get("ICS_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
TOOL = os.environ.get("ICS_TOOL", os.path.join(ROOT, "build", "ics"))
DATA = os.path.join(ROOT, "data")
CASES = os.path.join(ROOT, "tests", "cli", "cases")


def tool_json(*args):
    out = subprocess.run([TOOL, *args, "--json"], check=False, capture_output=True, text=True)
    return json.loads(out.stdout)


def test_scene_load_from_path_dict_and_text():
    path = os.path.join(DATA, "paper-triangle.json")
    a = ics.Scene.load(path)
    b = ics.Scene.load(json.load(open(path)))
    c = ics.Scene.load(open(path).read())
    assert a.to_dict() == b.to_dict() == c.to_dict()
    assert a.to_dict()["contact_edges"] == [0, 1, 2]


def test_max_ics_floating_point_equals_the_tool():
    s = ics.Scene.load(os.path.join(DATA, "paper-triangle.json"))
    r = s.max_ics(0, (0, -1))
    t = tool_json("maxics", os.path.join(DATA, "paper-triangle.json"), "--disc", "0", "--dir", "0,-1")
    assert r["value"] == t["max_ics"]
    assert r["event"]["kind"] == t["event"]["kind"] == "crossing"


def test_max_ics_exact_equals_the_tool_and_brackets_the_value():
    path = os.path.join(DATA, "rational-triangle.json")
    r = ics.Scene.load(path).max_ics(0, (0, -1), exact=True, digits=30)
    t = tool_json("maxics", path, "--disc", "0", "--dir", "0,-1", "--exact")
    assert r["value"] == t["max_ics"] == "1.09807621135331594029116951226"
    lo, hi = r["interval"]
    assert isinstance(lo, Fraction) and isinstance(hi, Fraction)
    assert (lo, hi) == (Fraction(t["interval"][0]), Fraction(t["interval"][1]))
    # An independent fact: this MaxICS is 3 (sqrt(3) - 1) / 2, so 2 x / 3 + 1 = sqrt(3): squares bracket 3.
    assert (2 * lo / 3 + 1) ** 2 <= 3 <= (2 * hi / 3 + 1) ** 2
    assert hi - lo < Fraction(1, 10**29)


def test_max_ics_complete_criterion_is_not_stricter():
    s = ics.Scene.load(os.path.join(DATA, "pentagon-loose.json"))
    c = s.max_ics(0, (1, -2), criterion="complete")
    i = s.max_ics(0, (1, -2))
    assert c["criterion"] == "complete" and c["value"] >= i["value"]
    t = tool_json("maxics", os.path.join(DATA, "pentagon-loose.json"), "--disc", "0", "--dir", "1,-2", "--criterion",
                  "complete")
    assert c["value"] == t["max_ics"]


def test_complete_criterion_exactly_certify_and_bracket():
    # The unit triangle with midpoint contacts: the two criteria agree, the complete bracket holds
    # the paper's exact MaxICS (an independent computation: Sturm isolation).
    tri = ics.Scene.load(os.path.join(DATA, "paper-triangle.json"))
    ex = tri.max_ics(0, (0, -1), exact=True)
    br = tri.max_ics(0, (0, -1), exact=True, criterion="complete")
    assert br["criterion"] == "complete" and br["event"]["kind"] == "opening"
    lo, hi = br["interval"]
    assert lo <= ex["interval"][0] and ex["interval"][1] <= hi and (hi - lo) / hi < 1e-6
    # A move past it: refuted with a proven escape, under the complete criterion only when asked.
    spec = json.load(open(os.path.join(DATA, "paper-triangle.json")))
    plan = ics.Plan.load({"format": "ics-plan/1", "scene": spec, "steps": [{"disc": 0, "to": ["1/2", "-0.5"]}]})
    rep = plan.certify(criterion="complete")
    assert rep["criterion"] == "complete" and rep.verdict == "refuted"
    assert rep.steps[0]["witness"]["kind"] == "escape"
    assert plan.certify()["criterion"] == "ics"
    with pytest.raises(ics.InputError):
        plan.certify(criterion="strict")


def test_complete_exact_squeeze_located_as_the_tool_has_it():
    # A closing move of the loose pentagon: its hole closes as the triangle of three edge contacts,
    # a root of a quadratic (30 digits); the module and the tool, given the same doubles for the
    # direction, give the same value in all its digits (the module wrote 17 significant digits, a
    # different rational from the shortest decimal the tool is given, until 2026-12-21) and edges.
    plan = json.load(open(os.path.join(CASES, "plan-complete-squeeze-located.json")))
    scene = ics.Scene.load(plan["scene"])
    fx, fy = (Fraction(c) for c in plan["scene"]["discs"][0])
    tx, ty = (Fraction(c) for c in plan["steps"][0]["to"])
    d = (float(tx - fx), float(ty - fy))
    m = scene.max_ics(0, d, exact=True, criterion="complete")
    assert m["event"]["kind"] == "squeeze" and len(m["event"]["edges"]) == 3 and "pair" not in m["event"]
    path = os.path.join(os.environ.get("TMPDIR", "/tmp"), "ics-squeeze-scene-%d.json" % os.getpid())
    json.dump(plan["scene"], open(path, "w"))
    try:
        t = tool_json("maxics", path, "--disc", "0", "--dir=%r,%r" % d, "--criterion", "complete", "--exact")
    finally:
        os.remove(path)
    assert len(m["value"]) >= 30 and list(t["event"]["edges"]) == list(m["event"]["edges"])
    assert Fraction(t["max_ics"]) == Fraction(m["value"]), (t["max_ics"], m["value"])


def test_plan_with_the_complete_criterion_names_it_and_certifies():
    # The pentagon turned by 58 degrees about its area centroid (no translation: no survey).
    poly = [(0, 0), (2, 0), (2.5, 1.2), (1, 2), (-0.5, 1.1)]
    a = cx = cy = 0.0
    for (x0, y0), (x1, y1) in zip(poly, poly[1:] + poly[:1]):
        c = x0 * y1 - x1 * y0
        a, cx, cy = a + c, cx + (x0 + x1) * c, cy + (y0 + y1) * c
    a /= 2
    cx, cy, t = cx / (6 * a), cy / (6 * a), math.radians(58)
    goal = (cx - (math.cos(t) * cx - math.sin(t) * cy), cy - (math.sin(t) * cx + math.cos(t) * cy), t)
    scene = ics.Scene.load({"polygon": [list(p) for p in poly], "disc_radius": "0.1", "object_pose": [0, 0, 0],
                            "grasp": {"edges": [0, 2, 3], "at": ["0.521762", "0.5", "0.485913"]}})
    plan = ics.plan(scene, goal, criterion="complete")
    assert plan.summary["criterion"] == "complete"
    assert plan.to_dict()["criterion"] == "complete"
    rep = plan.certify()  # the criterion the plan names
    assert rep["criterion"] == "complete" and rep.verdict == "certified"
    with pytest.raises(ics.InputError):
        ics.plan(scene, goal, criterion="strict")
    with pytest.raises(ics.InputError):
        ics.plan(scene, goal, method="paper", criterion="complete")


def test_curves_are_numpy_arrays_and_the_minimum_of_the_contact_curve_is_zero():
    s = ics.Scene.load(os.path.join(DATA, "paper-triangle.json"))
    c = s.curves(0, (0, -1), samples=3600)
    assert isinstance(c["theta"], np.ndarray) and c["theta"].shape == (3600,)
    assert c["critical"].shape == (12, 3600)
    # An immobilizing grasp: the contact curve touches delta = 0 at theta = 0 and is >= 0.
    contact = c["contact"][np.isfinite(c["contact"])]
    assert contact.min() == pytest.approx(0, abs=1e-5)
    assert contact.min() >= -1e-9


def test_caged_and_escape():
    s = ics.Scene.load(os.path.join(DATA, "pentagon-loose.json"))
    assert s.caged()["caged"]
    d = s.to_dict()
    d.pop("grasp", None)
    d["contact_edges"] = [0, 2, 3]
    d["discs"] = [[1.2, -0.55], [2.75, 1.9], [-0.3, 1.9]]
    e = ics.Scene.load(d).escape()
    assert e["status"] == "found"
    assert e["path"].shape[1] == 3 and e["path"].shape[0] >= 2
    assert list(e["path"][0]) == [0.3, -0.2, 0.25]


def pushed_grasp(depth):
    """The pentagon's grasp (data/pentagon-loose.json) with disc 0 `depth` diameters into its edge."""
    s = json.load(open(os.path.join(DATA, "pentagon-loose.json")))
    P, r = s["polygon"], float(s["disc_radius"])
    x0, y0, th = (float(v) for v in s["object_pose"])
    d = max(math.dist(a, b) for a in P for b in P)
    discs = []
    for k, (e, t) in enumerate(zip(s["grasp"]["edges"], s["grasp"]["at"])):
        a, b = P[e], P[(e + 1) % len(P)]
        t = float(t)
        px, py = a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])
        L = math.dist(a, b)
        nx, ny = (b[1] - a[1]) / L, -(b[0] - a[0]) / L
        out = r - (depth * d if k == 0 else -1e-12 * d)
        qx, qy = px + out * nx, py + out * ny
        discs.append([x0 + math.cos(th) * qx - math.sin(th) * qy, y0 + math.sin(th) * qx + math.cos(th) * qy])
    s["discs"], s["contact_edges"] = discs, s.pop("grasp")["edges"]
    return s


def test_tolerance_as_the_tool_takes_it(tmp_path):
    # A disc 1e-6 diameters into the object: refused at the default tolerance (1e-9), touching at
    # 1e-5, as `ics caged/escape/maxics --tolerance` decide it; out of [0, 0.01): an input error.
    d = pushed_grasp(1e-6)
    s = ics.Scene.load(d)
    with pytest.raises(ics.InputError) as err:
        s.caged()
    assert err.value.field == "discs"
    c = s.caged(tolerance=1e-5)
    path = tmp_path / "pushed.json"
    path.write_text(json.dumps(d))
    tool = tool_json("caged", str(path), "--tolerance", "1e-5")
    assert c["caged"] and tool["caged"] and c["interval"] == tuple(tool["interval"])
    assert s.escape(tolerance=1e-5)["status"] == "caged"
    for criterion in ("ics", "complete"):
        m = s.max_ics(1, (0.3, 1.0), criterion=criterion, tolerance=1e-5)
        t = tool_json("maxics", str(path), "--disc", "1", "--dir", "0.3,1.0", "--criterion", criterion, "--tolerance", "1e-5")
        assert m["value"] == pytest.approx(t["max_ics"], rel=1e-12)
        with pytest.raises(ics.InputError):
            s.max_ics(1, (0.3, 1.0), criterion=criterion)
    for bad in (-1e-9, 0.5, float("nan")):
        with pytest.raises(ics.InputError) as err:
            s.caged(tolerance=bad)
        assert err.value.field == "tolerance"


def test_caged_decides_the_scene_as_written_far_away():
    # Regression: in world doubles a scene 1e6 away at scale 1e-3 was caged within its rounding;
    # as written (the tool's `caged`, in the scene's frame) it escapes. The module decides as the tool.
    far = os.path.join(CASES, "far-small-escapes.json")
    c = ics.Scene.load(far).caged()
    tool = tool_json("caged", far)
    assert not c["caged"] and c["lower"]["kind"] == "opening" == tool["lower"]["kind"]
    assert c["lower"]["theta"] == tool["lower"]["theta"] and c["interval"] == tuple(tool["interval"])
    # An escape with the object's frame 5e5 from it: the same poses as the tool's (a turn in pieces).
    frame_far = os.path.join(CASES, "far-frame-opening.json")
    e, te = ics.Scene.load(frame_far).escape(), tool_json("escape", frame_far)
    assert e["status"] == "found" and len(te["path"]) > 10 and e["path"].tolist() == te["path"]
    assert e["clearance"] == te["clearance"] > 0


def test_grasps_plan_certify_save():
    g = ics.grasps(os.path.join(DATA, "pentagon-loose.json"), top=3)
    assert 1 <= len(g) <= 3 and len(g[0]["edges"]) == 3
    p = ics.plan(os.path.join(DATA, "paper-triangle-grasp-r0.05.json"), goal=(0.5, 0.2, 0.3))
    assert len(p) == p.summary["moves"] > 0
    # Certified as written by ics.plan itself (as `ics plan` does), and not when asked not to.
    assert p.summary["exact_verdict"] == "certified" and "fallback_from" not in p.summary
    unchecked = ics.plan(os.path.join(DATA, "paper-triangle-grasp-r0.05.json"), goal=(0.5, 0.2, 0.3), certify=False)
    assert unchecked.summary["exact_verdict"] == "not checked" and "certify_seconds" not in unchecked.summary
    assert unchecked.to_dict() == p.to_dict()
    r = p.certify()
    assert r.verdict == "certified" and len(r.steps) == len(p)
    assert all(st["verdict"] in ("certified", "critical") for st in r.steps)


def test_plan_save_refuses_to_overwrite(tmp_path):
    p = ics.Plan.load(os.path.join(CASES, "plan-certified.json"))
    out = tmp_path / "p.json"
    p.save(out)
    with pytest.raises(ics.InputError) as e:
        p.save(out)
    assert e.value.field == "path"
    p.save(out, force=True)
    assert ics.Plan.load(str(out)).certify().verdict == "certified"


def test_refuted_plan_has_a_witness_and_the_tool_agrees():
    path = os.path.join(CASES, "plan-refuted.json")
    r = ics.Plan.load(path).certify()
    t = tool_json("certify", path)
    assert r.verdict == t["verdict"] == "refuted"
    assert r["first_failure"] == t["first_failure"] == 1
    assert r.steps[1]["witness"]["kind"] == t["steps"][1]["witness"]["kind"]


def test_explain_finds_the_exact_immobilization():
    kinds = [d["kind"] for d in ics.explain(os.path.join(DATA, "paper-triangle.json"))]
    assert "exactly-immobilizing" in kinds


def test_input_errors_name_the_field():
    with pytest.raises(ics.InputError) as e:
        ics.Scene.load({"polygon": [[0, 0], [1, 0]], "disc_radius": 0, "object_pose": [0, 0, 0],
                        "discs": [[0, 0], [1, 1], [2, 2]], "contact_edges": [0, 1, 2]})
    assert e.value.field == "polygon"
    s = ics.Scene.load(os.path.join(DATA, "paper-triangle.json"))
    with pytest.raises(ics.InputError) as e:
        s.max_ics(5, (0, -1))
    assert e.value.field == "disc"
    with pytest.raises(ics.InputError) as e:
        s.max_ics(0, (0, 0))
    assert e.value.field == "direction"
    with pytest.raises(ics.InputError):
        ics.Scene.load("/nonexistent/scene.json")
    assert issubclass(ics.InputError, ValueError)


def test_a_goal_far_from_the_polygon_names_the_frame_as_the_tool_does():
    # A polygon written 5e5 from its frame's origin (pose 0), the goal given as the polygon's place:
    # the goal needs billions of moves (the count was an int that wrapped round), and the message says
    # why, as `ics plan` does (the hint was the CLI's only).
    scene = json.load(open(os.path.join(CASES, "far-frame-grasp-hexagon.json")))
    with pytest.raises(ics.InputError) as e:
        ics.plan(ics.Scene.load(scene), (500000.004, 500000.002, 1.2))
    import re
    needed = int(re.search(r"the goal needs at least (\d+) moves", str(e.value)).group(1))
    # A cycle (three moves) translates the object at most 2 diameters: an independent bound.
    pts = [(float(x), float(y)) for x, y in scene["polygon"]]
    diam = max(math.dist(a, b) for a in pts for b in pts)
    cx, cy = sum(p[0] for p in pts) / len(pts), sum(p[1] for p in pts) / len(pts)
    c, s_ = math.cos(1.2), math.sin(1.2)
    moved = math.dist((cx, cy), (500000.004 + c * cx - s_ * cy, 500000.002 + s_ * cx + c * cy))
    assert needed >= 1.5 * moved / diam  # 2.5e8: the int that wrapped round said 59 641 322
    assert "the goal is the pose of the object's frame" in str(e.value)


def test_certify_files_in_input_order_and_threads_release_the_gil():
    files = [os.path.join(CASES, f) for f in ("plan-certified.json", "plan-refuted.json", "plan-critical.json")] * 3
    one = ics.certify_files(files, threads=1)
    two = ics.certify_files(files, threads=2)
    assert [r["verdict"] for r in one] == [r["verdict"] for r in two] == ["certified", "refuted", "critical"] * 3
    # Python threads certify at the same time (the GIL is released in long calls).
    plan = ics.Plan.load(os.path.join(CASES, "plan-certified.json"))
    results = []
    workers = [threading.Thread(target=lambda: results.append(plan.certify().verdict)) for _ in range(4)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    assert results == ["certified"] * 4


def test_dask_local_cluster_of_two_worker_processes():
    distributed = pytest.importorskip("distributed")
    import ics.distributed
    files = [os.path.join(CASES, f) for f in ("plan-certified.json", "plan-refuted.json", "plan-critical.json")]
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            records = ics.distributed.certify_many(files * 2, client)
    assert [r["verdict"] for r in records] == ["certified", "refuted", "critical"] * 2
    assert [r["file"] for r in records] == files * 2


def test_examples_run(tmp_path):
    ex = os.path.join(ROOT, "examples")
    env = dict(os.environ)
    subprocess.run(["/usr/bin/python3", os.path.join(ex, "plot_curves.py"), os.path.join(DATA, "paper-triangle.json"), "0",
                    "0,-1", str(tmp_path / "curves.png")], check=True, env=env, capture_output=True)
    assert (tmp_path / "curves.png").stat().st_size > 10000
    out = subprocess.run(["/usr/bin/python3", os.path.join(ex, "degenerate_sweep.py"), str(tmp_path / "sweep.png"), "6"],
                         check=True, env=env, capture_output=True, text=True).stdout
    assert out.count("exact verdict of the fp move") == 6 and (tmp_path / "sweep.png").exists()
    res = subprocess.run(["/usr/bin/python3", os.path.join(ex, "certify_dir.py"), CASES, "2"], env=env,
                         capture_output=True, text=True)
    assert "refuted" in res.stdout and res.returncode == 1


def test_plan_that_is_not_certified_raises_not_certified_with_the_plan():
    # The planner's plans certify (the tests above); the wrapper's handling of one that does not
    # is checked with a stand-in core that reports a refuted plan as `ics plan` would.
    class Core:
        def plan(self, goal, method, max_moves, criterion, certify):
            assert certify is True and criterion == "complete"
            return FakePlan()

    class FakePlan:
        summary = {"moves": 3, "exact_verdict": "refuted",
                   "reason": "the planned plan is refuted by the exact certifier at step 2 (rotate: close disc 1)"}
        steps = 3

    with pytest.raises(ics.NotCertified) as e:
        ics.plan(ics.Scene(Core()), (0, 0, 0), criterion="complete")
    assert "step 2" in e.value.reason and len(e.value.plan) == 3
    assert isinstance(e.value, Exception) and "step 2" in str(e.value)
