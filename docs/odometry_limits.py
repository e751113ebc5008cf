"""Regenerate docs/figures/odometry_limits.png: first-order odometry covariance vs Monte Carlo.

Run: .venv/bin/python docs/odometry_limits.py
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from robotraffic.localization import straight_covariance  # noqa: E402

k, d, length, n, runs = 1e-4, 0.5, 20.0, 800, 4000
rng = np.random.default_rng(1)
ds = length / n
wl = ds + rng.standard_normal((runs, n)) * np.sqrt(k * ds)
wr = ds + rng.standard_normal((runs, n)) * np.sqrt(k * ds)
phi = np.cumsum((wr - wl) / d, axis=1)
x = np.cumsum((wl + wr) / 2 * np.cos(phi), axis=1)
y = np.cumsum((wl + wr) / 2 * np.sin(phi), axis=1)
s = np.arange(1, n + 1) * ds
first = straight_covariance(np.zeros((3, 3)), 0.0, s, wheel_base=d, k_left=k, k_right=k)
fig, axes = plt.subplots(1, 2, figsize=(10, 4), dpi=110)
for ax, mc, fo, name in ((axes[0], x.var(axis=0), first[:, 0, 0], "along track (x)"),
                         (axes[1], y.var(axis=0), first[:, 1, 1], "across track (y)")):
    ax.plot(s, mc, label="Monte Carlo, 4000 runs")
    ax.plot(s, fo, "--", label="first-order model")
    ax.set_xlabel("distance driven s [m]")
    ax.set_ylabel("variance [m²]")
    ax.set_title(name, fontsize=10)
    ax.legend(fontsize=8)
i10 = int(10 / ds) - 1
fig.suptitle(f"k = 1e-4 m, d = 0.5 m: at 10 m the Monte Carlo along-track variance is "
             f"{x.var(axis=0)[i10] / first[i10, 0, 0]:.1f}x the first-order value", fontsize=10)
fig.tight_layout()
out = Path(__file__).parent / "figures" / "odometry_limits.png"
fig.savefig(out)
print(f"wrote {out}; along ratio at 10 m {x.var(axis=0)[i10] / first[i10, 0, 0]:.2f}, "
      f"across ratio {y.var(axis=0)[i10] / first[i10, 1, 1]:.2f}")
