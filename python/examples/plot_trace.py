"""Notebook-style example: one vehicle on the UDDS, its speed, state of
charge and fuel rate per step, plotted to a PNG.

    PYTHONPATH=build/<dir>/python /usr/bin/python3 python/examples/plot_trace.py [VEHICLE] [OUT.png]

VEHICLE is a file or a name under data/vehicles (default: the 2016 Toyota
Prius, a power-split hybrid, so that there is a state of charge to plot).
"""

import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402

import hevsim  # noqa: E402

vehicle_arg = sys.argv[1] if len(sys.argv) > 1 else "2016_toyota_prius_two_fwd"
out_png = sys.argv[2] if len(sys.argv) > 2 else "plot_trace.png"

# %% Load and run
car = hevsim.load_vehicle(vehicle_arg)
r = hevsim.simulate(car, "udds", trace=True)
print(f"{car.name}: {r.mpge:.1f} mpge, {r.fuel_L:.3f} L over {r.distance_km:.2f} km, "
      f"delta SoC {r.delta_soc}, limits hit: {r.limits_hit}")

# %% Plot
t = r.trace
time_s = t["time_s"]
soc_col = next((k for k in t if k.endswith("soc")), None)  # "battery.soc" or "soc", whichever the powertrain names

fig, axes = plt.subplots(2, 1, sharex=True, figsize=(10, 6))
axes[0].plot(time_s, t["speed_mps"] * 3.6, lw=0.8)
axes[0].set_ylabel("speed, km/h")
axes[0].set_title(f"{car.name} on the UDDS")
ax = axes[1]
ax.plot(time_s, t["source_fuel_W"] / 1e3, lw=0.6, color="tab:red", label="fuel power")
ax.set_ylabel("fuel power (LHV), kW")
ax.set_xlabel("time, s")
if soc_col:
    ax2 = ax.twinx()
    ax2.plot(time_s, t[soc_col], lw=1.0, color="tab:green", label="SoC")
    ax2.set_ylabel("state of charge")
fig.tight_layout()
fig.savefig(out_png, dpi=120)
print(f"wrote {out_png}")
