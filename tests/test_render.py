"""Rendering: frames of one car, render_fps at the control rate, a live window under a display (Xvfb), and one
clear warning without one."""

import os
import shutil
import subprocess
import sys
import textwrap
import time
import warnings
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import rhes_gym  # noqa: F401

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("interval, fps", [(0.01, 100), (0.02, 50), (0.004, 250)])
def test_render_fps_is_the_control_rate_so_videos_play_in_real_time(interval, fps):
    env = gym.make("RHES-v0", control_interval=interval, render_mode="rgb_array")
    assert env.metadata["render_fps"] == fps and env.unwrapped.metadata["render_fps"] == fps
    envs = gym.make_vec("RHES-v0", num_envs=2, control_interval=interval, render_mode="rgb_array")
    assert envs.metadata["render_fps"] == fps


def test_rgb_array_frames():
    env = gym.make("RHESSemiActive-v0", render_mode="rgb_array")
    env.reset(seed=0)
    frames = [env.render()]
    for _ in range(3):
        env.step(env.action_space.sample())
        frames.append(env.render())
    assert all(f.dtype == np.uint8 and f.shape == frames[0].shape and f.shape[2] == 3 for f in frames)
    assert not np.array_equal(frames[0], frames[-1])  # the car moved, the traces grew
    env.close()


def test_human_without_a_display_warns_once_and_draws_nothing(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    monkeypatch.setattr(sys, "platform", "linux")
    env = gym.make("RHES-v0", render_mode="human", episode_length=5.0).unwrapped
    env.reset(seed=0)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        for _ in range(20):
            env.step(env.action_space.sample())
    ours = [w for w in caught if "needs a display" in str(w.message)]
    assert len(ours) == 1 and env._live.fig is None and env._live.drawn == 0
    env.close()


@pytest.fixture(scope="module")
def xvfb_display():
    if not shutil.which("Xvfb"):
        pytest.skip("Xvfb is not installed here (.ci/run installs it with apt-get where it can)")
    for n in range(90, 100):
        if not os.path.exists(f"/tmp/.X11-unix/X{n}") and not os.path.exists(f"/tmp/.X{n}-lock"):
            break
    proc = subprocess.Popen(["Xvfb", f":{n}", "-screen", "0", "1024x768x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for _ in range(50):
        if os.path.exists(f"/tmp/.X11-unix/X{n}"):
            break
        time.sleep(0.1)
    else:
        proc.kill()
        pytest.skip(f"Xvfb did not start on display :{n}")
    yield f":{n}"
    proc.terminate()
    proc.wait(timeout=10)


def test_human_draws_a_live_window_in_real_time_skipping_frames(xvfb_display):
    code = textwrap.dedent("""
        import time, gymnasium as gym, matplotlib, rhes_gym
        env = gym.make("RHES-v0", render_mode="human", episode_length=20.0)
        env.reset(seed=0)
        t0 = time.perf_counter()
        for _ in range(200):
            env.step(env.action_space.sample())
        wall = time.perf_counter() - t0
        live = env.unwrapped._live
        window = live.fig.canvas.manager.window
        print(matplotlib.get_backend(), live.drawn, live.skipped, round(wall, 3), bool(window.winfo_exists()))
        env.close()
    """)
    env = {**os.environ, "DISPLAY": xvfb_display, "PYTHONPATH": str(ROOT), "MPLBACKEND": ""}
    env.pop("MPLBACKEND")
    proc = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    backend, drawn, skipped, wall, exists = proc.stdout.split()
    assert backend.lower() == "tkagg" and exists == "True"
    drawn, skipped, wall = int(drawn), int(skipped), float(wall)
    # every step either drew or skipped; 100 Hz steps, at most 25 frames a second drawn (how many a loaded
    # machine manages varies: the first frame builds the figure, which can take a large part of a second)
    assert drawn + skipped == 200 and drawn >= 2, proc.stdout
    assert drawn <= 25.0 * wall + 1, proc.stdout
    assert wall >= 1.9, proc.stdout  # 200 steps of 10 ms: paced to the clock, not run ahead
