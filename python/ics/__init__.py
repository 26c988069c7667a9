"""ICS from Python: plan and exactly certify three-disc cages of convex polygons.

The API mirrors the ``ics`` tool::

    import ics
    scene = ics.Scene.load("data/paper-triangle.json")     # a path, a dict or JSON text
    scene.max_ics(0, (0, -1))                               # floating point
    scene.max_ics(0, (0, -1), exact=True)                   # exact: Fraction bounds, decimal value
    plan = ics.plan(scene, goal=(1, 0.5, 0.3))
    report = plan.certify()
    plan.save("plan.json")

Bad input raises ``ics.InputError`` (a ValueError) whose ``field`` names the culprit; a plan the
exact certifier does not certify raises ``ics.NotCertified`` (its ``plan`` and ``reason``). Long calls
release the GIL, so threads certify in parallel.
"""
import json as _json
import os as _os
from fractions import Fraction as _Fraction

from ._ics import InputError, version as __version__
from . import _ics

__all__ = ["Scene", "Plan", "Report", "InputError", "NotCertified", "grasps", "plan", "explain", "certify_files", "__version__"]


class NotCertified(Exception):
    """ics.plan made a plan the exact certifier does not certify as written (`ics plan` writes
    nothing then and exits 5): `plan` is that plan, `reason` names its first failing step."""

    def __init__(self, plan, reason):
        super().__init__(reason)
        self.plan = plan
        self.reason = reason


def _text_of(source, kind):
    """JSON text from a path, a dict or JSON text."""
    if isinstance(source, dict):
        return _json.dumps(source)
    if isinstance(source, (str, _os.PathLike)):
        text = _os.fspath(source)
        if text.lstrip().startswith("{"):
            return text
        try:
            with open(text, encoding="utf-8") as f:
                return f.read()
        except OSError as e:
            err = InputError(f"cannot read '{text}': {e.strerror}")
            err.field = kind
            raise err from None
    raise TypeError(f"{kind}: expected a path, a dict or JSON text, got {type(source).__name__}")


class Scene:
    """A scene file (polygon, disc radius, object pose, discs or a grasp), numbers kept exactly."""

    def __init__(self, core):
        self._core = core

    @classmethod
    def load(cls, source):
        return cls(_ics.SceneCore.from_text(_text_of(source, "scene")))

    def to_dict(self):
        return _json.loads(self._core.to_json())

    def max_ics(self, disc, direction, exact=False, digits=30, criterion="ics", tolerance=1e-9):
        """MaxICS of `disc` along `direction`: a dict with `value` (a float; exact: the correctly
        rounded decimal string, with `interval` = (Fraction lo, Fraction hi) around the exact value),
        and the `event` that ends the cage. criterion="complete": can the object get away at all
        (exact: a rigorous bracket, a certified move below and a proven escape above, ~1e-9 wide).
        `tolerance` (floating point only, as `ics maxics --tolerance`): discs overlapping the object
        by less than this many diameters touch it."""
        r = self._core.max_ics(disc, tuple(float(x) for x in direction), exact, digits, criterion, tolerance)
        if exact:
            r["interval"] = (_Fraction(r.pop("lo")), _Fraction(r.pop("hi")))
        return r

    def curves(self, disc, direction, samples=721):
        """theta (numpy), the contact curve and the twelve critical curves (numpy, NaN where absent)."""
        return self._core.curves(disc, tuple(float(x) for x in direction), samples)

    def caged(self, tolerance=1e-9):
        """The complete criterion: the object's orientation interval, its ends, the margin.
        `tolerance` as `ics caged --tolerance` (relative to the diameter)."""
        return self._core.caged(tolerance)

    def escape(self, tolerance=1e-9):
        """An escape path (numpy array of poses x, y, theta) when the object is not caged."""
        return self._core.escape(tolerance)


class Report(dict):
    """The certifier's report: verdict, start, per-step results with witnesses, first failure."""

    @property
    def verdict(self):
        return self["verdict"]

    @property
    def steps(self):
        return self["steps"]


class Plan:
    """A plan file (ics-plan/1)."""

    def __init__(self, core):
        self._core = core

    @classmethod
    def load(cls, source):
        return cls(_ics.PlanCore.from_text(_text_of(source, "plan")))

    @property
    def summary(self):
        return self._core.summary

    def __len__(self):
        return self._core.steps

    def to_dict(self):
        return _json.loads(self._core.to_json())

    def certify(self, exact_only=False, criterion=None):
        """Exact verdict of the plan as written. criterion: "ics" (the paper's), "complete" (can the
        object get away at all), None: the one the plan names, else "ics"."""
        return Report(self._core.certify(exact_only, criterion or ""))

    def save(self, path, force=False):
        """Writes the plan file; an existing file is replaced only with force=True."""
        path = _os.fspath(path)
        if _os.path.exists(path) and not force:
            err = InputError(f"'{path}' exists (pass force=True to replace it)")
            err.field = "path"
            raise err
        with open(path, "w", encoding="utf-8") as f:
            f.write(self._core.to_json())


def grasps(scene, top=5):
    """Immobilizing three-edge grasps of the scene's polygon, best first."""
    return _as_scene(scene)._core.grasps(top)


def plan(scene, goal, method="direct", max_moves=20000, criterion="ics", certify=True):
    """Capture (from home positions), rotation and translation to `goal` = (x, y, theta).

    criterion: "ics" (the paper's) or "complete" (every move caged under the complete criterion:
    longer moves, planning in seconds to a minute; the plan names its criterion).
    certify: as `ics plan` does, the plan is certified exactly as it will be written (summary:
    exact_verdict, certify_seconds); one that is not certified raises NotCertified. Under the
    complete criterion, a plan not planned or not certified is replaced by the paper's criterion's
    plan when that certifies (summary["fallback_from"] says so: moves, reason).
    certify=False: the plan as planned, unchecked, and no fallback.
    """
    p = Plan(_as_scene(scene)._core.plan([_exact_text(g) for g in goal], method, max_moves, criterion, certify))
    if certify and p.summary["exact_verdict"] != "certified":
        raise NotCertified(p, p.summary.get("reason", p.summary["exact_verdict"]))
    return p


def explain(source):
    """Every degeneracy of a scene or a plan, decided exactly."""
    if isinstance(source, (Scene, Plan)):
        return _ics.explain_text(source._core.to_json())
    return _ics.explain_text(_text_of(source, "input"))


def certify_files(paths, threads=1, exact_only=False, criterion=None):
    """Certifies plan files on `threads` threads; one record per file, in input order."""
    return _ics.certify_files([_os.fspath(p) for p in paths], threads, exact_only, criterion or "")


def _as_scene(scene):
    return scene if isinstance(scene, Scene) else Scene.load(scene)


def _exact_text(x):
    """A number's text as the tool reads it: Fractions as p/q, floats by their shortest repr."""
    if isinstance(x, _Fraction):
        return f"{x.numerator}/{x.denominator}"
    if isinstance(x, str):
        return x
    return repr(float(x))
