#!/usr/bin/env python3
"""The analysis's time averages (tsunagi_results.moving_average, probe_average) against
analytic records sampled on a changing step, as the probes are (every solver step, and the step
shrinks by about 40 % at the flume's impact).

- Trailing 0.05 s average of v = t over steps of 2.0e-3 s, then 1.0e-3 s: each sample weighs
  its step, so the average is the right Riemann sum of the mean of t over (t_i - 0.05, t_i],
  t_i - 0.025 + dt/2 once the window holds only one step size. Tolerance 1e-9 s: round-off
  only. A window of a fixed number of samples fails one of the two: here it would take 50
  (0.05 s over the median step, 1.0e-3 s), 0.1 s on the coarse steps, 0.025 s off.
- Centred 0.1 s average of v = t: t_i itself inside the record, where the window is full and
  the steps are uniform (tolerance 1e-9); of v = 1, exactly 1 everywhere, even at the ends.
- probe_average on the archived l0 = 0.005 m run of the 3.0 cm wave (docs/data): its p_front
  is averaged over 0.05 s by the solver (the scene's `window: 0.05`), so it comes back as
  probes.csv holds it; its gauge_apron is not, so it is averaged here; asking for another
  window of p_front is an error."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tsunagi_results as tr  # noqa: E402

ok = True
coarse, fine = 2.0e-3, 1.0e-3
t = np.cumsum(np.r_[np.full(200, coarse), np.full(200, fine)])
avg = tr.moving_average(t, t, 0.05)
sel = t > t[199] + 0.05 + 1e-9  # windows wholly on the fine steps
err = np.max(np.abs(avg[sel] - (t[sel] - 0.025 + fine / 2)))
ok &= tr.check(err < 1e-9, f"trailing 0.05 s average of v = t on 1.0e-3 s steps: largest error {err:.2e} s (limit 1e-9)")
sel = (t > 0.05 + 1e-9) & (t < t[199])  # wholly on the coarse steps
err = np.max(np.abs(avg[sel] - (t[sel] - 0.025 + coarse / 2)))
ok &= tr.check(err < 1e-9, f"trailing 0.05 s average of v = t on 2.0e-3 s steps: largest error {err:.2e} s (limit 1e-9)")
cen = tr.moving_average(t, t, 0.1, centred=True)
sel = (t > t[199] + 0.05 + 1e-9) & (t < t[-1] - 0.05 - 1e-9)
err = np.max(np.abs(cen[sel] - t[sel]))
ok &= tr.check(err < 1e-9, f"centred 0.1 s average of v = t: largest error {err:.2e} s (limit 1e-9)")
ones = tr.moving_average(t, np.ones_like(t), 0.1, centred=True)
ok &= tr.check(np.allclose(ones, 1.0, rtol=0, atol=1e-12), "centred average of v = 1 is 1 to the ends of the record")

run = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs", "data", "flume_l0_0.005",
                   "flume_H0.030_l0_0.005")
pr = tr.read_csv(os.path.join(run, "probes.csv"))
same = np.array_equal(tr.probe_average(run, pr, "p_front", 0.05), pr["p_front"])
ok &= tr.check(same, "p_front, averaged over 0.05 s by the solver, is not averaged again")
apron = tr.probe_average(run, pr, "gauge_apron", 0.05)
again = np.allclose(apron, tr.moving_average(pr["time"], pr["gauge_apron"], 0.05)) and not np.allclose(apron, pr["gauge_apron"])
ok &= tr.check(again, "gauge_apron, not averaged by the solver, is averaged over 0.05 s here")
try:
    tr.probe_average(run, pr, "p_front", 0.1)
    ok &= tr.check(False, "p_front asked for over 0.1 s is an error")
except ValueError as e:
    ok &= tr.check(True, f"p_front asked for over 0.1 s is an error ({e})")
sys.exit(0 if ok else 1)
