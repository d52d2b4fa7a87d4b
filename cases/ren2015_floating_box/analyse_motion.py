#!/usr/bin/python3
"""Motions of the Ren et al. (2015) floating box against the experiment (issue #4).

usage: analyse_motion.py RUN_DIR [--reference CSV] [--t-min S] [--json FILE]
       analyse_motion.py RUN_DIR --against OTHER_RUN_DIR [--same-times] [--json FILE]

Reads RUN_DIR/bodies.csv (body `box`) and the measured motions
(cases/ren2015_floating_box/reference/ren2015_floating_box_motion.csv: time, surge, heave,
roll in degrees). The experiment's time origin and surge/heave origins are not those of the
run, so phases are not compared; what is compared is per wave period, over windows of
length T = 1.2 s:
  - heave half-range (max - min)/2 of y, target within 15 % of the experiment's mean;
  - roll half-range (max - min)/2 of the angle in degrees, target within 25 %;
  - surge drift: the change of the window mean of x per period, which must be in the
    wave direction (+x);
  - mean roll over the windows (the experiment's is about +5.7 degrees; its sign
    convention is not stated in the source, so only the magnitude is compared).
The run's windows start at --t-min (default: when the ramped wave train has passed the
box, x_box / c_g + ramp + T, x_box measured from the paddle or from the inner edge of a
relaxation inlet) and tile the run to its end; the
experiment's tile its record. Prints a table and, with --json, writes the figures.

With --against, the run is compared with another run of the box instead (issue #4: the
relaxation-zone variant must give the piston case's heave and roll half-ranges within 5 %).
Each run's windows start at its own default t_min, so window i of both is the i-th period
after the ramped train passed that run's box (the variant's box stands 0.6 m past its inlet,
the piston case's 1.8 m past its paddle: the same absolute time is not the same state of the
box; --t-min moves the run's own start); --same-times puts both on the other run's windows
instead, whatever --t-min says. The windows compared are
those both runs have; the figure is the ratio of the mean half-ranges, per window and over all.
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'wave_flume'))
from analyse_gauges import Flume  # noqa: E402


def read_columns(path, keep=None):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith('#'))]
    head, body = rows[0], rows[1:]
    if keep is not None:
        body = [r for r in body if keep(dict(zip(head, r)))]
    return {h: np.array([float(r[i]) for r in body]) for i, h in enumerate(head)
            if h != 'body'}


def per_period(t, q, t0, period):
    """Half-range and mean of q over consecutive whole windows [t0 + iT, t0 + (i+1)T]."""
    half, mean = [], []
    n = int(math.floor((t[-1] - t0) / period + 1e-9))
    for i in range(n):
        m = (t >= t0 + i * period - 1e-9) & (t <= t0 + (i + 1) * period + 1e-9)
        if np.count_nonzero(m) < 8:
            continue
        half.append(0.5 * (q[m].max() - q[m].min()))
        mean.append(q[m].mean())
    return np.array(half), np.array(mean)


def motion_figures(t, surge, heave, roll_deg, t0, period):
    h_half, _ = per_period(t, heave, t0, period)
    r_half, r_mean = per_period(t, roll_deg, t0, period)
    _, s_mean = per_period(t, surge, t0, period)
    drift = np.diff(s_mean)
    return {
        'windows': int(len(h_half)),
        'heave_half_ranges_m': [float(v) for v in h_half],
        'roll_half_ranges_deg': [float(v) for v in r_half],
        'heave_half_range_m': float(h_half.mean()) if len(h_half) else float('nan'),
        'heave_half_range_span_m': [float(h_half.min()), float(h_half.max())] if len(h_half) else [],
        'roll_half_range_deg': float(r_half.mean()) if len(r_half) else float('nan'),
        'roll_half_range_span_deg': [float(r_half.min()), float(r_half.max())] if len(r_half) else [],
        'roll_mean_deg': float(r_mean.mean()) if len(r_mean) else float('nan'),
        'surge_drift_m_per_period': float(drift.mean()) if len(drift) else float('nan'),
    }


def box_run(run_dir, t_min=None):
    """The box's motion in a run directory: its case's wave period, the first window's start
    (t_min, or the default of the module docstring) and bodies.csv's columns for `box`."""
    case = yaml.safe_load(open(os.path.join(run_dir, 'case.yaml')))
    flume = Flume(case)  # the maker's wave; distances from the paddle or the inlet's inner edge
    body = next(b for b in case['bodies'] if b['name'] == 'box')
    x_box = float(body['position'][0]) - flume.x_maker
    t0 = t_min if t_min is not None else x_box / flume.cg + flume.ramp + flume.T
    run = read_columns(os.path.join(run_dir, 'bodies.csv'), keep=lambda r: r['body'] == 'box')
    if run['time'][-1] < t0 + 2 * flume.T:
        sys.exit(f"analyse_motion: {run_dir} ends at t = {run['time'][-1]:.3f} s, fewer than two "
                 f"periods after t_min = {t0:.3f} s")
    return flume.T, t0, run


def run_motion(run, t0, period):
    return motion_figures(run['time'], run['x'], run['y'], np.degrees(run['angle']), t0, period)


def compare_runs(a):
    """--against: the run's per-window half-ranges against another run's (module docstring)."""
    period, t0, run = box_run(a.run, a.t_min)
    period_o, t0_o, other = box_run(a.against)
    if abs(period - period_o) > 1e-12:
        sys.exit(f"analyse_motion: the runs' wave periods differ ({period} and {period_o} s)")
    if a.same_times:
        t0 = t0_o
    sim, ref = run_motion(run, t0, period), run_motion(other, t0_o, period)
    n = min(sim['windows'], ref['windows'])
    rows = []
    for key in ('heave_half_ranges_m', 'roll_half_ranges_deg'):
        mine, theirs = np.array(sim[key][:n]), np.array(ref[key][:n])
        rows.append((mine, theirs, mine / theirs - 1, mine.mean() / theirs.mean() - 1))
    (h, h_o, dh, err_h), (r, r_o, dr, err_r) = rows
    out = {'t_min': t0, 't_min_against': t0_o, 'windows': n, 'run': sim, 'against': ref,
           'heave_error': float(err_h), 'roll_error': float(err_r),
           'heave_error_per_window': [float(v) for v in dh],
           'roll_error_per_window': [float(v) for v in dr],
           'heave_within_5_percent': bool(abs(err_h) <= 0.05),
           'roll_within_5_percent': bool(abs(err_r) <= 0.05)}
    print(f"{n} windows of T = {period} s: from t = {t0:.2f} s in {a.run}, from {t0_o:.2f} s in {a.against}")
    print(f"{'window':>6s}{'heave (m)':>10s}{'against':>9s}{'error':>8s}{'roll (deg)':>12s}{'against':>9s}{'error':>8s}")
    for i in range(n):
        print(f"{i + 1:6d}{h[i]:10.4f}{h_o[i]:9.4f}{100 * dh[i]:7.1f}%{r[i]:12.2f}{r_o[i]:9.2f}{100 * dr[i]:7.1f}%")
    print(f"{'mean':>6s}{h.mean():10.4f}{h_o.mean():9.4f}{100 * err_h:7.1f}%{r.mean():12.2f}{r_o.mean():9.2f}"
          f"{100 * err_r:7.1f}%  (target 5 %)")
    return out


def compare_experiment(a):
    period, t0, run = box_run(a.run, a.t_min)
    sim = run_motion(run, t0, period)
    ref_d = read_columns(a.reference)
    ref = motion_figures(ref_d['time'], ref_d['surge'], ref_d['heave'], ref_d['roll_deg'],
                         ref_d['time'][0], period)

    err_h = sim['heave_half_range_m'] / ref['heave_half_range_m'] - 1
    err_r = sim['roll_half_range_deg'] / ref['roll_half_range_deg'] - 1
    out = {'t_min': t0, 't_end': float(run['time'][-1]), 'run': sim, 'experiment': ref,
           'heave_error': err_h, 'roll_error': err_r,
           'heave_within_15_percent': abs(err_h) <= 0.15,
           'roll_within_25_percent': abs(err_r) <= 0.25,
           'surge_drift_in_wave_direction': sim['surge_drift_m_per_period'] > 0}
    print(f"windows of T = {period} s from t = {t0:.2f} s to {out['t_end']:.2f} s "
          f"({sim['windows']} run, {ref['windows']} experiment)")
    print(f"{'':28s}{'run':>12s}{'experiment':>12s}{'error':>9s}")
    print(f"{'heave half-range (m)':28s}{sim['heave_half_range_m']:12.4f}"
          f"{ref['heave_half_range_m']:12.4f}{100 * err_h:8.1f}%  (target 15 %)")
    print(f"{'roll half-range (deg)':28s}{sim['roll_half_range_deg']:12.2f}"
          f"{ref['roll_half_range_deg']:12.2f}{100 * err_r:8.1f}%  (target 25 %)")
    print(f"{'roll mean (deg)':28s}{sim['roll_mean_deg']:12.2f}{ref['roll_mean_deg']:12.2f}")
    print(f"{'surge drift (m/period)':28s}{sim['surge_drift_m_per_period']:12.4f}"
          f"{ref['surge_drift_m_per_period']:12.4f}")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('run')
    ap.add_argument('--reference', default=os.path.join(HERE, 'reference',
                                                        'ren2015_floating_box_motion.csv'))
    ap.add_argument('--t-min', type=float)
    ap.add_argument('--against', help='another run of the box to compare with instead of the experiment')
    ap.add_argument('--same-times', action='store_true',
                    help="with --against: this run's windows are the other run's")
    ap.add_argument('--json')
    a = ap.parse_args()
    if a.same_times and not a.against:
        ap.error('--same-times needs --against')
    out = compare_runs(a) if a.against else compare_experiment(a)
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(out, f, indent=1)


if __name__ == '__main__':
    main()
