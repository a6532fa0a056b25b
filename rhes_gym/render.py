"""Plots, imported lazily (matplotlib only when a figure is asked for)."""

from __future__ import annotations


def _plt():
    import matplotlib

    if matplotlib.get_backend().lower() not in ("agg", "module://matplotlib_inline.backend_inline"):
        try:
            matplotlib.use("Agg")
        except Exception:  # a GUI backend already in use: keep it
            pass
    import matplotlib.pyplot as plt

    return plt


def four_panel(trajectories, labels=None, title: str | None = None, path=None):
    """The layout of the paper's Figures 6-9: road profile, suspension response, damping force, power.

    Args:
        trajectories: one ``Trajectory`` or a list of them (overlaid).
        labels: legend labels, one per trajectory.
        title: figure title.
        path: where to save (PNG, PDF ...); the figure is returned either way.
    """
    import numpy as np

    plt = _plt()
    if not isinstance(trajectories, (list, tuple)):
        trajectories = [trajectories]
    labels = labels or [None] * len(trajectories)
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    many = len(trajectories) > 1
    for k, (tr, lab) in enumerate(zip(trajectories, labels)):
        d = tr.data
        color = f"C{k % 10}"
        same_road = np.array_equal(d["w"], trajectories[0].data["w"])
        if k == 0 or not same_road:
            one_road = many and all(np.array_equal(t.data["w"], trajectories[0].data["w"]) for t in trajectories)
            axes[0].plot(d["t"], d["w"] * 1e3, lw=0.8, color="0.3" if one_road else color, label=lab)
        axes[1].plot(d["t"], d["x_s"] * 1e3, lw=0.8, color=color, label="body $x_s$" if not many else lab)
        axes[1].plot(d["t"], d["x_us"] * 1e3, lw=0.5, ls="--" if many else "-", alpha=0.7,
                     color=color if many else "C1", label=None if many else "wheel $x_{us}$")
        axes[2].plot(d["t"], d["damping_force"] / 1e3, lw=0.6, color=color, label=lab)
        axes[3].plot(d["t"], d["power"], lw=0.6, color=color, label=lab)
    axes[0].set_ylabel("road $w$ [mm]")
    axes[1].set_ylabel("displacement [mm]" if not many else "body (solid), wheel (dashed) [mm]")
    axes[2].set_ylabel("damping force [kN]")
    axes[3].set_ylabel("regenerated power [W]")
    axes[3].set_xlabel("time [s]")
    axes[0].set_title("a) road profile", loc="left", fontsize=9)
    axes[1].set_title("b) suspension response", loc="left", fontsize=9)
    axes[2].set_title("c) damping force", loc="left", fontsize=9)
    axes[3].set_title("d) power regeneration", loc="left", fontsize=9)
    for ax in axes:
        ax.grid(alpha=0.3)
    if any(labels):
        axes[2].legend(fontsize=8, loc="upper right")
    else:
        axes[1].legend(fontsize=8, loc="upper right")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig


def env_frame(env, fig=None):
    """One frame of a single env (``car_frame`` of its car, with its live history)."""
    x, t = env.state
    return car_frame(x, t, env.road, env.speed, env.road_class, env._history, fig, live=env.render_mode == "human")


def car_frame(x, t, road, speed, road_class, history, fig=None, live=False):
    """One frame of a car: the quarter car on its road (left), live power and acceleration (right).

    Returns ``(rgb array, figure)``; the figure is reused between frames.
    """
    import numpy as np

    from . import model as M

    plt = _plt()
    if fig is None:
        fig = plt.figure(figsize=(8, 4), dpi=80)
    fig.clf()
    ax_car = fig.add_axes([0.04, 0.1, 0.32, 0.85])
    ax_p = fig.add_axes([0.45, 0.57, 0.52, 0.38])
    ax_a = fig.add_axes([0.45, 0.12, 0.52, 0.38], sharex=ax_p)
    # road profile around the car, 2 m either side, drawn at 8x vertical exaggeration
    pos = road.x_start + speed * t
    xs = np.linspace(max(road.x_start, pos - 2.0), min(road.x_start + road.length, pos + 2.0), 200)
    zs = road.table_height(xs)
    k = 8.0
    ax_car.plot(xs - pos, k * zs, color="0.3")
    ax_car.fill_between(xs - pos, k * zs, -1.5, color="0.85")
    wheel = k * x[M.X_US] + 0.3
    body = k * x[M.X_S] + 1.4
    ax_car.add_patch(plt.Circle((0.0, wheel), 0.3, color="0.2"))
    ax_car.add_patch(plt.Rectangle((-0.8, body), 1.6, 0.5, color="tab:blue"))
    ax_car.plot([-0.2, -0.2], [wheel + 0.3, body], color="tab:orange", lw=3, label="spring")
    ax_car.plot([0.2, 0.2], [wheel + 0.3, body], color="tab:green", lw=6, label="RHES cylinder")
    ax_car.set_xlim(-2, 2)
    ax_car.set_ylim(-1.5, 2.5)
    ax_car.set_aspect("equal")
    ax_car.axis("off")
    ax_car.set_title(f"t = {t:5.2f} s, {speed:.1f} m/s, class {road_class}", fontsize=9)
    hist = history or {"t": [], "power": [], "accel": []}
    ht = np.asarray(hist["t"][-500:])
    ax_p.plot(ht, hist["power"][-500:], color="tab:green", lw=0.8)
    ax_p.set_ylabel("power [W]", fontsize=8)
    ax_a.plot(ht, hist["accel"][-500:], color="tab:blue", lw=0.8)
    ax_a.set_ylabel("body accel [m/s$^2$]", fontsize=8)
    ax_a.set_xlabel("time [s]", fontsize=8)
    for ax in (ax_p, ax_a):
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
    fig.canvas.draw()
    frame = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
    if live:
        plt.pause(0.001)
    return frame, fig
