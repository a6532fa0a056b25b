"""Plots, imported lazily (matplotlib only when a figure is asked for)."""

from __future__ import annotations


NON_INTERACTIVE = ("agg", "pdf", "ps", "svg", "cairo", "template", "module://matplotlib_inline.backend_inline")
GUI_BACKENDS = ("TkAgg", "QtAgg", "GTK4Agg", "GTK3Agg", "WXAgg", "MacOSX")


def _plt():
    """pyplot for figures drawn off-screen: a GUI backend is left alone only when one is already in use."""
    import matplotlib

    if matplotlib.get_backend().lower() not in ("agg", "module://matplotlib_inline.backend_inline"):
        try:
            matplotlib.use("Agg")
        except Exception:  # a GUI backend already in use: keep it
            pass
    import matplotlib.pyplot as plt

    return plt


def has_display() -> bool:
    """Whether a window can be shown: a desktop (macOS, Windows) or an X11 or Wayland display."""
    import os
    import sys

    return sys.platform in ("darwin", "win32") or bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def interactive_plt():
    """pyplot on an interactive backend (the one in use, else the first GUI backend that loads), or None when
    there is no display or no GUI backend can load."""
    if not has_display():
        return None
    import matplotlib
    import matplotlib.pyplot as plt

    if matplotlib.get_backend().lower() not in NON_INTERACTIVE:
        return plt
    for backend in GUI_BACKENDS:
        try:
            plt.switch_backend(backend)
            return plt
        except Exception:  # this GUI toolkit is not installed or cannot reach the display
            continue
    return None


class LiveWindow:
    """The ``"human"`` render mode: the car's frames in a window, in real time. The env calls ``show`` after
    every step; a frame is drawn when at least ``1 / max_fps`` of wall time has passed since the last one
    (frames in between are skipped, so that the simulation keeps pace with the clock), and a step that runs
    ahead of the clock waits for it. Without a display (or a GUI backend) it warns once and draws nothing."""

    def __init__(self, dt: float, max_fps: float = 25.0):
        import time

        self.dt, self.min_gap = dt, 1.0 / max_fps
        self.plt = interactive_plt()
        self.fig = None
        self.drawn = self.skipped = 0
        self._clock = time.perf_counter
        self._start = None  # (wall time, sim time) of the first frame
        self._last = -float("inf")
        if self.plt is None:
            import gymnasium as gym

            gym.logger.warn("render_mode='human' needs a display: no $DISPLAY or $WAYLAND_DISPLAY, or no GUI backend "
                            "of matplotlib could load (tkinter, Qt, GTK); no window is shown. Use "
                            "render_mode='rgb_array' for frames (gymnasium.wrappers.RecordVideo for a video).")

    def show(self, draw, sim_t: float) -> None:
        """``draw(fig) -> (frame, fig)`` draws a frame into ``fig``; ``sim_t`` [s] is the car's time."""
        if self.plt is None:
            return
        now = self._clock()
        if self._start is None:
            self._start = (now, sim_t)
        ahead = (sim_t - self._start[1]) - (now - self._start[0])
        if ahead > 0:  # faster than real time: wait for the clock
            import time

            time.sleep(ahead)
            now = self._clock()
        if now - self._last < self.min_gap:
            self.skipped += 1
            return
        if self.fig is None:
            self.plt.ion()
            self.fig = self.plt.figure(figsize=(8, 4), dpi=80)
            self.fig.canvas.manager.set_window_title("rhes-gym")
        _, self.fig = draw(self.fig)
        self.fig.canvas.flush_events()
        self.plt.show(block=False)
        self._last = self._clock()
        self.drawn += 1
        if ahead < -10 * self.min_gap:  # fallen behind (slow drawing): restart the clock from here
            self._start = (self._last, sim_t)

    def close(self) -> None:
        if self.fig is not None:
            self.plt.close(self.fig)
            self.fig = None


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
    return car_frame(x, t, env.road, env.speed, env.road_class, env._history, fig)


def car_frame(x, t, road, speed, road_class, history, fig=None):
    """One frame of a car: the quarter car on its road (left), live power and acceleration (right).

    Returns ``(rgb array, figure)``. The figure is reused between frames: its artists are built once and then
    only moved, which keeps a live window at tens of frames per second.
    """
    import numpy as np

    from . import model as M

    if fig is None:
        fig = _plt().figure(figsize=(8, 4), dpi=80)
    art = getattr(fig, "_rhes_artists", None)
    if art is None:
        art = _car_artists(fig)
    # road profile around the car, 2 m either side, drawn at 8x vertical exaggeration
    k = 8.0
    pos = road.x_start + speed * t
    xs = np.linspace(max(road.x_start, pos - 2.0), min(road.x_start + road.length, pos + 2.0), 200)
    zs = k * road.table_height(xs)
    art["road"].set_data(xs - pos, zs)
    art["ground"].set_verts([np.column_stack([np.r_[xs - pos, (xs - pos)[::-1]], np.r_[zs, np.full(zs.size, -1.5)]])])
    wheel = k * x[M.X_US] + 0.3
    body = k * x[M.X_S] + 1.4
    art["wheel"].set_center((0.0, wheel))
    art["body"].set_y(body)
    art["spring"].set_data([-0.2, -0.2], [wheel + 0.3, body])
    art["cylinder"].set_data([0.2, 0.2], [wheel + 0.3, body])
    art["title"].set_text(f"t = {t:5.2f} s, {speed:.1f} m/s, class {road_class}")
    hist = history or {"t": [], "power": [], "accel": []}
    ht = np.asarray(hist["t"][-500:])
    for key, ax in (("power", art["ax_p"]), ("accel", art["ax_a"])):
        art[key].set_data(ht, np.asarray(hist[key][-500:]))
        ax.relim()
        ax.autoscale_view()
    fig.canvas.draw()
    frame = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
    return frame, fig


def _car_artists(fig) -> dict:
    """The axes and artists of ``car_frame``, built once per figure."""
    import matplotlib.pyplot as plt

    fig.clf()
    ax_car = fig.add_axes([0.04, 0.1, 0.32, 0.85])
    ax_p = fig.add_axes([0.45, 0.57, 0.52, 0.38])
    ax_a = fig.add_axes([0.45, 0.12, 0.52, 0.38], sharex=ax_p)
    art = {"ax_p": ax_p, "ax_a": ax_a}
    (art["road"],) = ax_car.plot([], [], color="0.3")
    art["ground"] = ax_car.fill_between([0.0, 1.0], [0.0, 0.0], -1.5, color="0.85")
    art["wheel"] = ax_car.add_patch(plt.Circle((0.0, 0.0), 0.3, color="0.2"))
    art["body"] = ax_car.add_patch(plt.Rectangle((-0.8, 1.4), 1.6, 0.5, color="tab:blue"))
    (art["spring"],) = ax_car.plot([], [], color="tab:orange", lw=3, label="spring")
    (art["cylinder"],) = ax_car.plot([], [], color="tab:green", lw=6, label="RHES cylinder")
    ax_car.set_xlim(-2, 2)
    ax_car.set_ylim(-1.5, 2.5)
    ax_car.set_aspect("equal")
    ax_car.axis("off")
    art["title"] = ax_car.set_title("", fontsize=9)
    (art["power"],) = ax_p.plot([], [], color="tab:green", lw=0.8)
    ax_p.set_ylabel("power [W]", fontsize=8)
    (art["accel"],) = ax_a.plot([], [], color="tab:blue", lw=0.8)
    ax_a.set_ylabel("body accel [m/s$^2$]", fontsize=8)
    ax_a.set_xlabel("time [s]", fontsize=8)
    for ax in (ax_p, ax_a):
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
    fig._rhes_artists = art
    return art
