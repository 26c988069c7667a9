#!/usr/bin/env python3
"""A new user's sweep of the complete criterion's commands on scenes nobody tuned them for.

Random convex 3..12-gons (fixed seed), r = 0 or 0.05, discs at an `ics grasp` grasp loosened by
0..0.3 along the edge normals; each scene written at the origin and moved exactly (offset 1e6 at
scale 1e-3, 1e3 at scale 1e3 rotated, 1e6 rotated with the object pose there, -5e5 at scale 7 in
the polygon's coordinates). Checks, with the tool itself as the only code under test:
  - `ics caged` gives the same verdict for every copy (its exact copies at the origin are the oracle);
  - `ics maxics --criterion complete` >= the paper's MaxICS (soundness), and the same value (scaled)
    for every copy;
  - every escape path `ics escape` writes passes tests/cli/check_path.py (sampled collision test).
Usage: scripts/complete_sweep.py [SEED] [N] [ICS]   (defaults 5, 10, build/ics)"""
import json, math, os, random, subprocess, sys, tempfile
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from user_scenes import convex_polygon
HERE = os.path.dirname(os.path.abspath(__file__))
ICS = sys.argv[3] if len(sys.argv) > 3 else os.path.join(HERE, '..', 'build', 'ics')
rng = random.Random(int(sys.argv[1]) if len(sys.argv) > 1 else 5)
N = int(sys.argv[2]) if len(sys.argv) > 2 else 10
tmp = tempfile.mkdtemp(prefix='ics-sweep-')
def run(*a, timeout=300):
    p = subprocess.run([ICS, *a], capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr
def write(name, sc):
    path = os.path.join(tmp, name + '.json'); json.dump(sc, open(path, 'w')); return path
def fmt(v): return f"{v:.17g}"
EDGES = None
def transform(poly, discs, r, pose, s, o, phi, in_pose):
    # world = R(phi) * (s*p) + o
    c, sn = math.cos(phi), math.sin(phi)
    W = lambda p: (c * s * p[0] - sn * s * p[1] + o, sn * s * p[0] + c * s * p[1] + o)
    if in_pose:
        P = [(s * x, s * y) for x, y in poly]; pz = [o, o, phi]
    else:
        P = [W(p) for p in poly]; pz = [0, 0, 0]
    return {"polygon": [[fmt(x), fmt(y)] for x, y in P], "disc_radius": fmt(r * s),
            "object_pose": [fmt(v) for v in pz], "discs": [[fmt(x), fmt(y)] for x, y in map(W, discs)], "contact_edges": EDGES}
bad = []
for case in range(N):
    n = rng.randint(3, 12)
    poly = convex_polygon(rng, n)
    n = len(poly)
    r = rng.choice([0.0, 0.05])
    # an immobilizing grasp of `ics grasp`, its discs pushed out along the normals by r + loosen
    gp = write(f'c{case}-poly', {"polygon": [[fmt(x), fmt(y)] for x, y in poly], "disc_radius": fmt(r), "object_pose": [0, 0, 0]})
    g = subprocess.run([ICS, 'grasp', gp, '--json', '--top', '3'], capture_output=True, text=True)
    if g.returncode != 0: print('no grasp', case); continue
    gr = rng.choice(json.loads(g.stdout)['grasps'])
    es = gr['edges']; fr = gr['at']
    loosen = rng.choice([0, 0.01, 0.05, 0.15, 0.3])
    discs = []
    for e, t in zip(es, fr):
        a, b = poly[e], poly[(e + 1) % n]
        ex, ey = b[0] - a[0], b[1] - a[1]; L = math.hypot(ex, ey); nx, ny = ey / L, -ex / L
        mx, my = sum(p[0] for p in poly) / n, sum(p[1] for p in poly) / n
        if nx * (a[0] - mx) + ny * (a[1] - my) < 0: nx, ny = -nx, -ny
        d = r + loosen * rng.uniform(0.5, 1.0)
        discs.append((a[0] + t * ex + d * nx, a[1] + t * ey + d * ny))
    EDGES = es
    base = transform(poly, discs, r, None, 1, 0, 0, False)
    bp = write(f'c{case}-base', base)
    rc, out, err = run('caged', bp, '--json')
    if rc not in (0, 1): bad.append((case, 'caged rc', rc, err.strip())); continue
    cb = json.loads(out)
    k = rng.randrange(3); ang = rng.uniform(0, 2 * math.pi); d = (math.cos(ang), math.sin(ang))
    res = {}
    for crit in ('ics', 'complete'):
        rc2, o2, e2 = run('maxics', bp, '--disc', str(k), '--dir', f'{d[0]:.17g},{d[1]:.17g}', '--criterion', crit, '--json')
        res[crit] = (rc2, json.loads(o2) if rc2 == 0 else e2.strip())
    line = f"[k={k} d={d[0]:.17g},{d[1]:.17g}] case {case}: n={n} r={r} loosen={loosen} caged={cb['status']}"
    if res['complete'][0] == 0:
        mc = res['complete'][1]['max_ics']; line += f" cmax={mc:.6g} ({res['complete'][1]['event']['kind']})"
        if res['ics'][0] == 0:
            mi = res['ics'][1]['max_ics']; line += f" imax={mi:.6g}"
            if mc < mi - 1e-7: bad.append((case, 'complete < ics', mc, mi))
    else:
        line += f" cmaxics rc={res['complete'][0]} {res['complete'][1]}"
        if cb['status'] == 'caged': bad.append((case, 'caged but maxics fails', res['complete']))
    if cb['status'] == 'escapes':
        rc3, o3, e3 = run('escape', bp, '--json')
        if rc3 != 0: bad.append((case, 'escape rc', rc3, e3.strip()))
        else:
            pp = os.path.join(tmp, f'c{case}-path.json'); json.dump(json.loads(o3)['path'], open(pp, 'w'))
            ck = subprocess.run(['python3', os.path.join(HERE, '..', 'tests', 'cli', 'check_path.py'), bp, pp], capture_output=True, text=True)
            if ck.returncode != 0: bad.append((case, 'path check', ck.stdout.strip()[-200:], ck.stderr.strip()[-200:]))
    # transforms
    line_notes = []
    for (s, o, phi, inp) in [(1e-3, 1e6, 0.0, False), (1e3, 1e3, 1.3, True), (1.0, 1e6, 2.0, True), (7.0, -5e5, 0.4, False)]:
        sc = transform(poly, discs, r, None, s, o, phi, inp)
        tp = write(f'c{case}-s{s}-o{o}', sc)
        rc, out, err = run('caged', tp, '--json')
        if rc not in (0, 1):
            # An immobilizing grasp written with 17 digits 1e6 away at scale 1e-3 is off by ~1e-7
            # of the object: as written, a disc may overlap it (what every command then says).
            if loosen == 0 and s < 1 and 'overlaps' in err: line_notes.append('written overlap'); continue
            bad.append((case, s, o, 'caged rc', rc, err.strip())); continue
        ct = json.loads(out)
        if ct['status'] != cb['status']:
            bad.append((case, s, o, phi, inp, 'caged differs', cb['status'], ct['status'], cb.get('margin'), ct.get('margin')))
        if ct['status'] == 'escapes':
            rc3, o3, e3 = run('escape', tp, '--json')
            if rc3 == 0:
                pp = os.path.join(tmp, f'c{case}-tpath.json'); json.dump(json.loads(o3)['path'], open(pp, 'w'))
                # Long paths are a turn in many short pieces: fewer samples each.
                samples = '2000' if len(json.loads(o3)['path']) < 100 else '20'
                ck = subprocess.run(['python3', os.path.join(HERE, '..', 'tests', 'cli', 'check_path.py'), tp, pp, '--samples', samples], capture_output=True, text=True)
                if ck.returncode != 0: bad.append((case, s, o, phi, inp, 'tpath check', ck.stdout.strip()[-200:], ck.stderr.strip()[-200:]))
                else: line += f" [esc {s},{o},{inp}: {len(json.loads(o3)['path'])} poses ok]"
            else: line += f" [esc {s},{o}: rc {rc3}]"
        c, sn = math.cos(phi), math.sin(phi)
        dt = (c * d[0] - sn * d[1], sn * d[0] + c * d[1])
        rc2, o2, e2 = run('maxics', tp, '--disc', str(k), '--dir', f'{dt[0]:.17g},{dt[1]:.17g}', '--criterion', 'complete', '--json')
        if (rc2 == 0) != (res['complete'][0] == 0):
            bad.append((case, s, o, 'maxics rc differs', rc2, res['complete'][0], e2.strip(), tp, k, dt)); continue
        if rc2 == 0:
            mt = json.loads(o2)['max_ics'] / s; mb = res['complete'][1]['max_ics']
            if abs(mt - mb) > 1e-5 * max(1, mb):
                bad.append((case, s, o, phi, inp, 'maxics differs', mb, mt, json.loads(o2)['event']['kind'], res['complete'][1]['event']['kind']))
    print(line + (' (' + ', '.join(line_notes) + ')' if line_notes else ''), flush=True)
print('BAD:', len(bad))
for b in bad: print(' ', b)
