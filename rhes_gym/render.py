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
    plt = _plt()
    if not isinstance(trajectories, (list, tuple)):
        trajectories = [trajectories]
    labels = labels or [None] * len(trajectories)
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    for tr, lab in zip(trajectories, labels):
        d = tr.data
        axes[0].plot(d["t"], d["w"] * 1e3, lw=0.8, label=lab)
        axes[1].plot(d["t"], d["x_s"] * 1e3, lw=0.8, label=(f"{lab}: " if lab else "") + "body $x_s$")
        axes[1].plot(d["t"], d["x_us"] * 1e3, lw=0.6, alpha=0.7, label=(f"{lab}: " if lab else "") + "wheel $x_{us}$")
        axes[2].plot(d["t"], d["damping_force"] / 1e3, lw=0.6, label=lab)
        axes[3].plot(d["t"], d["power"], lw=0.6, label=lab)
    axes[0].set_ylabel("road $w$ [mm]")
    axes[1].set_ylabel("displacement [mm]")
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
