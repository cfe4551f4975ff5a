# %% [markdown]
# # A first look, from Python
#
# A notebook in the percent format: run it as a script (`python docs/examples/first_look.py`), or open it
# in Jupyter (with jupytext) or VS Code, cell by cell. It writes its figures beside it, into
# `results/examples/`.

# %%
import os

import model

out = os.path.join("results", "examples")
os.makedirs(out, exist_ok=True)

# %% [markdown]
# One run of the paper's reference scenario (1000 s of the 600 s competition cycle), and one look at it.

# %%
reference = model.simulate(model.compose([]))
s = reference.summary
print(f"{s['distance_km']:.3f} km, {s['energy_kwh']:.4f} kWh, {s['specific_energy_wh_per_km']:.1f} Wh/km")
reference.plot(os.path.join(out, "reference.png"))

# %% [markdown]
# The same run at three gear ratios: the energy per km and the top of the motor's speed.

# %%
for gear in (6.0, 8.0, 10.0):
    r = model.simulate(model.compose([f"driveline.gear_ratio={gear}"]))
    print(
        f"G_r {gear:4.1f}: {r.summary['specific_energy_wh_per_km']:.2f} Wh/km, "
        f"motor speed max {r.timeseries['motor_speed_rpm'].max():.0f} rpm"
    )

# %% [markdown]
# An event on a surface: the 45.72 m acceleration run on dry dirt, with slipping tyres.

# %%
accel = model.simulate(model.compose(["scenario=acceleration", "surface=dry_dirt", "tyre=magic_formula"]))
print(f"45.72 m in {accel.summary['time_to_45_72m_s']:.2f} s")
accel.plot(os.path.join(out, "acceleration.png"))
