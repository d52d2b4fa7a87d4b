#!/usr/bin/python3
"""Unit test of the wave-flume period estimator (cases/wave_flume/analyse_gauges.py).

fitted_period() fits mean, drift, first and second harmonic with the frequency free. Checks:
1. a noiseless Stokes-like record (second harmonic, mean, drift) over 3 periods sampled every
   0.05 s, like the flume gauges: the period to 1e-6 relative (the golden-section bracket
   closes to ~1e-9; the fit is exact for a signal in its own model);
2. with white noise of 8 mm (the scatter of the flume gauges, 0.4 dx), over 200 seeds: the
   estimates are unbiased (mean within 3 standard errors of the mean of 200) and the stated
   standard error matches the scatter of the estimates within 25 % (the spread of a standard
   deviation estimated from 200 samples is 5 %; the curvature formula is first order);
3. the mean zero-up-crossing period over the same noisy 3-wave records scatters more than the
   fit: the reason the fit judges the flume's 1 % target.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "cases", "wave_flume"))
from analyse_gauges import fitted_period, zero_up_crossing  # noqa: E402

T, H = 1.2, 0.1
w = 2 * math.pi / T
ts = np.arange(8.78, 8.78 + 3 * T + 1e-9, 0.05)
clean = 0.002 + 0.001 * ts + H / 2 * np.cos(w * ts + 0.3) + 0.007 * np.cos(2 * w * ts + 0.6)
failures = []

Tf, sT = fitted_period(ts, clean, 1.02 * w)  # started 2 % off
if abs(Tf - T) > 1e-6 * T:
    failures.append(f"noiseless: T = {Tf:.9f} s, expected {T}")

rng = np.random.default_rng(7)
fits, ses, zcs = [], [], []
for _ in range(200):
    eta = clean + rng.normal(0.0, 0.008, ts.size)
    Tf, sT = fitted_period(ts, eta, w)
    fits.append(Tf)
    ses.append(sT)
    zcs.append(zero_up_crossing(ts, eta)[0].mean())
fits, ses, zcs = np.array(fits), np.array(ses), np.array(zcs)
bias, spread, stated = fits.mean() - T, fits.std(ddof=1), ses.mean()
if abs(bias) > 3 * spread / math.sqrt(len(fits)):
    failures.append(f"noisy: bias {bias:.2e} s against a standard error of the mean {spread / math.sqrt(len(fits)):.2e} s")
if not 0.75 <= stated / spread <= 1.25:
    failures.append(f"noisy: stated standard error {stated:.2e} s, scatter of the estimates {spread:.2e} s")
if not zcs.std(ddof=1) > spread:
    failures.append(f"zero crossing scatter {zcs.std(ddof=1):.2e} s not above the fit's {spread:.2e} s")

print(f"fit: bias {bias:+.2e} s, scatter {spread:.2e} s ({100 * spread / T:.2f} %), stated {stated:.2e} s; "
      f"zero-up-crossing scatter {zcs.std(ddof=1):.2e} s ({100 * zcs.std(ddof=1) / T:.2f} %)")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
