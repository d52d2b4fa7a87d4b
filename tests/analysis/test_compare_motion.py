#!/usr/bin/python3
"""Unit test of analyse_motion.py --against (cases/ren2015_floating_box) on runs written by hand.

Two run directories hold a case.yaml and a bodies.csv of the box sampled every 0.05 s to 9 s,
as the shipped cases write them:
  - "piston": the piston at x = 0.2 m, the box at 2.0 m (its first window from 4.01 s);
  - "inlet": a relaxation inlet ending at 2.54 m, the box at 3.14 m (first window 2.94 s).
In both the box heaves and rolls at T = 1.2 s, q = A_i clip(2 sin(2 pi s / T), -1, 1), s the
time since that run's first window and A_i = A_0 (1 + 0.1 i) in its window i: a motion that
grows window by window, with flat crests and troughs a third of a period long, so the
samples every 0.05 s (whatever their offset from the window) hold the exact half-range A_i.
The inlet run's amplitudes are 3 % (heave) and 7 % (roll) above the piston run's. Checks:
1. windows counted from each run's own start (the default): heave +3 %, roll +7 % in each of
   the four windows both runs have and over all, to 1e-9; the JSON's within-5 % verdicts say
   heave met, roll not;
2. --same-times, both runs on the piston run's windows: these start 1.07 s (0.9 T) later in
   the inlet run's own time, so each holds the inlet run's next window whole and its
   half-range is 1.07 A_(i+1) / A_i - 1, to 1e-9: the figure the alignment is there to avoid.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, '..', '..', 'cases', 'ren2015_floating_box', 'analyse_motion.py')
T, D = 1.2, 0.4
HEAVE0, ROLL0 = 0.045, math.radians(10.0)
GROWTH = 0.1  # of the amplitude per window


def amplitude(i):
    return 1 + GROWTH * max(i, 0)


def write_run(run, maker, x_box, t0, scale_heave, scale_roll):
    case = {'name': os.path.basename(run), 'waves': {'maker': maker},
            'bodies': [{'name': 'box', 'position': [x_box, 0.4]}]}
    with open(os.path.join(run, 'case.yaml'), 'w') as f:
        yaml.safe_dump(case, f)
    with open(os.path.join(run, 'bodies.csv'), 'w') as f:
        f.write('time,body,x,y,angle,vx,vy,omega,fx,fy,mz,coupling_iterations\n')
        for n in range(181):
            t = 0.05 * n
            shape = max(-1.0, min(1.0, 2 * math.sin(2 * math.pi * (t - t0) / T)))
            a = amplitude(math.floor((t - t0) / T)) * shape
            f.write(f'{t:.2f},box,{x_box + 0.01 * t!r},{0.4 + scale_heave * HEAVE0 * a!r},'
                    f'{scale_roll * ROLL0 * a!r},0,0,0,0,0,0,1\n')


def analyse(a, b, *extra):
    with tempfile.NamedTemporaryFile(suffix='.json') as j:
        subprocess.run([sys.executable, TOOL, a, '--against', b, '--json', j.name, *extra],
                       check=True, stdout=subprocess.DEVNULL)
        return json.load(open(j.name))


failures = []
with tempfile.TemporaryDirectory() as tmp:
    piston, inlet = os.path.join(tmp, 'piston'), os.path.join(tmp, 'inlet')
    os.mkdir(piston)
    os.mkdir(inlet)
    sys.path.insert(0, os.path.join(HERE, '..', '..', 'cases', 'wave_flume'))
    from analyse_gauges import Flume  # noqa: E402
    m_p = {'type': 'piston', 'x': 0.2, 'height': 0.1, 'period': T, 'depth': D, 'ramp': 1.2}
    m_r = {'type': 'relaxation', 'from': 0.6, 'to': 2.54, 'height': 0.1, 'period': T, 'depth': D, 'ramp': 1.2}
    cg = Flume({'waves': {'maker': m_p}}).cg
    t0_p = 1.8 / cg + 1.2 + T
    t0_r = 0.6 / cg + 1.2 + T
    write_run(piston, m_p, 2.0, t0_p, 1.0, 1.0)
    write_run(inlet, m_r, 3.14, t0_r, 1.03, 1.07)

    out = analyse(inlet, piston)
    if out['windows'] != 4:
        failures.append(f"windows: {out['windows']}, expected 4 (the piston run's from {t0_p:.2f} s)")
    for key, want in (('heave', 0.03), ('roll', 0.07)):
        errs = out[f'{key}_error_per_window'] + [out[f'{key}_error']]
        if max(abs(e - want) for e in errs) > 1e-9:
            failures.append(f"aligned {key}: {errs}, expected {want} each")
    if not (out['heave_within_5_percent'] and not out['roll_within_5_percent']):
        failures.append(f"verdicts: heave {out['heave_within_5_percent']}, roll {out['roll_within_5_percent']}")

    same = analyse(inlet, piston, '--same-times')
    want = [1.07 * amplitude(i + 1) / amplitude(i) - 1 for i in range(4)]
    got = same['roll_error_per_window']
    if len(got) != 4 or max(abs(e - w) for e, w in zip(got, want)) > 1e-9:
        failures.append(f"same times roll: {got}, expected {want}")

print(f"aligned: heave {out['heave_error']:+.6f}, roll {out['roll_error']:+.6f}; "
      f"same times: roll {same['roll_error']:+.6f}")
for f in failures:
    print('FAIL:', f)
sys.exit(1 if failures else 0)
