"""One evaluation routine for every controller: episodes on fixed roads, in parallel, with per-episode metrics.

A controller is described by a ``Controller`` spec (a name, a kind and how to build it), so that worker
processes can build it themselves: baselines from ``agents.baselines``, the passive damper (the env run with
``damper="passive"``), and SB3 models saved by ``train.py`` (with their ``VecNormalize`` statistics). An
``Episode`` names the env (id and kwargs), the road (class, speed, seed) and the controller; ``run_episodes``
scores a list of them on ``n_workers`` processes and returns one record per episode, in the order given.

Held-out roads are ``reset(seed=HELD_OUT_SEED + k)``; training roads (for the fixed-setting sweeps that pick
the best fixed setting and the per-class oracle) use ``TRAIN_SEED + k``; RL training draws its roads from
its own seeded generators, which never produce these seeds' roads.
"""

from __future__ import annotations

import math
import multiprocessing as mp
import os
from dataclasses import dataclass

import gymnasium as gym
import numpy as np

HELD_OUT_SEED = 1_000_000
TRAIN_SEED = 2_000_000
KINDS = ("rl", "fixed", "oracle", "heuristic", "passive")


@dataclass(frozen=True)
class Controller:
    """What to build in the worker: ``factory`` is a baseline class name of ``agents.baselines``,
    ``"passive"`` or ``"sb3"`` (then ``kwargs`` has ``path``, the model's .zip)."""

    name: str
    kind: str
    factory: str
    kwargs: tuple = ()  # sorted (key, value) pairs, hashable

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"kind = {self.kind!r} is not valid; choose one of {KINDS}")

    @classmethod
    def make(cls, name: str, kind: str, factory: str, **kwargs) -> Controller:
        return cls(name, kind, factory, tuple(sorted(kwargs.items())))

    def settings(self) -> dict:
        return dict(self.kwargs)


@dataclass(frozen=True)
class Episode:
    env_id: str
    controller: Controller
    road_class: str
    speed: float
    seed: int
    env_kwargs: tuple = ()  # sorted (key, value) pairs
    wk: bool = False  # also the ISO 2631-1 W_k-weighted RMS acceleration, from a 1 kHz replay
    trace: bool = False  # also return the replay's time series (implies the replay)


def env_kwargs(**kwargs) -> tuple:
    return tuple(sorted(kwargs.items()))


# ------------------------------------------------------------------------------------------ in the worker
_ENVS: dict = {}
_CONTROLLERS: dict = {}


def _env(env_id: str, kwargs: tuple, passive: bool):
    key = (env_id, kwargs, passive)
    env = _ENVS.get(key)
    if env is None:
        import rhes_gym  # noqa: F401  (registers the ids)

        kw = dict(kwargs)
        if passive:
            kw["damper"] = "passive"
        env = gym.make(env_id, **kw)
        _ENVS[key] = env
    return env


class SB3Controller:
    """An SB3 model with its saved observation normaliser, behind the same ``predict`` as the baselines."""

    kind = "rl"

    def __init__(self, path: str):
        from stable_baselines3 import PPO, SAC

        path = os.fspath(path)
        if not os.path.exists(path):
            raise FileNotFoundError(f"model path = {path!r} does not exist")
        algo = _algo_of(path)
        self.model = {"ppo": PPO, "sac": SAC}[algo].load(path, device="cpu")
        # the observation normaliser train.py saved next to the model (SB3's VecNormalize, without its env)
        stats = (path[:-4] if path.endswith(".zip") else path) + ".vecnormalize.pkl"
        self._norm = None
        if os.path.exists(stats):
            import pickle

            with open(stats, "rb") as f:
                self._norm = pickle.load(f)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.asarray(observation, dtype=np.float32)
        if self._norm is not None:
            obs = self._norm.normalize_obs(obs)
        return self.model.predict(obs, state=state, episode_start=episode_start, deterministic=deterministic)


def _algo_of(path: str) -> str:
    """The algorithm of a model saved by train.py, from its config.yml (or the file name)."""
    cfg = os.path.join(os.path.dirname(path), "config.yml")
    if os.path.exists(cfg):
        import yaml

        with open(cfg) as f:
            algo = (yaml.safe_load(f) or {}).get("algo")
        if algo in ("ppo", "sac"):
            return algo
    name = os.path.basename(path).lower()
    for algo in ("ppo", "sac"):
        if algo in name or algo in os.path.dirname(path).lower():
            return algo
    raise ValueError(f"cannot tell the algorithm of model {path!r}: no config.yml with 'algo: ppo|sac' next to it")


def build(controller: Controller, env):
    """The controller object for ``env`` (a gym env)."""
    from . import baselines

    kw = controller.settings()
    if controller.factory == "passive":
        return baselines.FixedSetting(env)  # the action is ignored: the env runs its passive damper
    if controller.factory == "sb3":
        return SB3Controller(kw["path"])
    cls = getattr(baselines, controller.factory, None)
    if cls is None:
        raise ValueError(f"controller factory = {controller.factory!r} is not a baseline of agents.baselines")
    return cls(env, **kw)


def play(env, ctrl, road_class: str, speed: float | None, seed: int, keep_commands: bool = False) -> dict:
    """One deterministic episode of ``ctrl`` (anything with SB3's ``predict``) on ``env`` (a gym env) on
    the road of (class, speed, seed); ``speed=None`` draws it from the env's range. Returns the sums of the
    reward terms and the means of the physical quantities (and the per-step commands if asked)."""
    options = {"road_class": road_class} if speed is None else {"road_class": road_class, "speed": speed}
    obs, info = env.reset(seed=seed, options=options)
    sums = dict.fromkeys(("reward", "power", "comfort", "end_stop"), 0.0)
    energy = road_energy = acc2 = tyre2 = trav2 = 0.0
    hits = steps = 0
    in_contact = False
    commands = []
    start = True
    done = False
    while not done:
        action, _ = ctrl.predict(obs, episode_start=np.array([start]), deterministic=True)
        start = False
        obs, reward, term, trunc, info = env.step(action)
        r = info["rewards"]
        sums["reward"] += reward
        for k in ("power", "comfort", "end_stop"):
            sums[k] += r[k]
        energy += info["power_w"]
        road_energy += info["road_power_w"]
        acc2 += info["body_accel_rms_mps2"] ** 2  # exact: the step's integral of a^2
        # tyre load and travel are sampled at the 10 ms step ends (their RMS over 1000 samples)
        tyre2 += info["dynamic_tyre_load_n"] ** 2
        trav2 += info["travel_m"] ** 2
        contact = info["penetration_m"] > 0.0
        hits += contact and not in_contact
        in_contact = contact
        steps += 1
        if keep_commands:
            commands.append((info["load_ohm"], info["valve"], info["bypass"]))
        done = term or trunc
    out = {
        "road_class": road_class, "speed": env.unwrapped.speed, "seed": seed, "steps": steps,
        "reward": sums["reward"], "power_term": sums["power"], "comfort_term": sums["comfort"],
        "end_stop_term": sums["end_stop"],
        "mean_power_w": energy / steps, "road_power_w": road_energy / steps,
        "rms_body_accel_mps2": math.sqrt(acc2 / steps), "rms_tyre_load_n": math.sqrt(tyre2 / steps),
        "rms_travel_m": math.sqrt(trav2 / steps), "end_stop_hits": int(hits),
        "terminated": bool(term), "termination": info.get("termination", ""),
    }
    if keep_commands:
        out["commands"] = commands
    return out


def run_episode(ep: Episode) -> dict:
    """Run one episode (``play``) in this process, building and caching its env and controller."""
    passive = ep.controller.factory == "passive"
    env = _env(ep.env_id, ep.env_kwargs, passive)
    key = (ep.controller, ep.env_id, ep.env_kwargs)
    ctrl = _CONTROLLERS.get(key)
    if ctrl is None:
        ctrl = _CONTROLLERS[key] = build(ep.controller, env)
    replay = ep.wk or ep.trace
    res = play(env, ctrl, ep.road_class, ep.speed, ep.seed, keep_commands=replay)
    commands = res.pop("commands", None)
    out = {"env_id": ep.env_id, "controller": ep.controller.name, "kind": ep.controller.kind, **res}
    if replay:
        out.update(_replay(env.unwrapped, commands, passive, ep.trace))
    return out


def _replay(env, commands, passive: bool, keep_trace: bool) -> dict:
    """Re-simulate the episode open loop at 1 kHz output (the fast solver, the same road and commands, the
    warm-up at the held inputs) for what the env's 10 ms steps cannot give: the W_k-weighted RMS
    acceleration (W_k reaches 100 Hz) and time traces."""
    from scipy import signal

    from rhes_gym import simulate
    from rhes_gym.comfort import wk_sos

    dt, t_w = env.dt, env.warmup_distance / env.speed
    held = (env.load, env.valve, env.bypass)
    n_w = max(1, int(round(t_w / dt))) if t_w > 0 else 0
    cmds = np.array([held] * n_w + commands, dtype=float)

    def schedule(j):
        return lambda t: float(cmds[min(int(t / dt + 1e-6), len(cmds) - 1), j])

    duration = len(cmds) * dt
    traj = simulate(env.params, env.road, env.speed, load=schedule(0), valve=schedule(1), bypass=schedule(2),
                    duration=duration, damper="passive" if passive else "rhes", solver="fast",
                    control_interval=dt, sample_interval=dt / 10, rtol=env.rtol)
    d = traj.data
    fs = 10.0 / dt
    wk = signal.sosfilt(wk_sos(fs), d["a_s"])
    scored = d["t"] >= n_w * dt - 1e-9
    out = {"wk_rms_body_accel_mps2": float(np.sqrt(np.mean(wk[scored] ** 2))),
           "replay_rms_body_accel_mps2": float(np.sqrt(np.mean(d["a_s"][scored] ** 2)))}
    if keep_trace:
        out["trace"] = {k: d[k][scored].tolist() for k in ("t", "a_s", "power", "load", "bypass", "travel")}
    return out


def _worker_init():
    # one BLAS / torch thread per worker: the workers are the parallelism
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    try:
        import torch

        torch.set_num_threads(1)
    except ImportError:  # the baselines do not need torch
        pass


def run_episodes(episodes: list[Episode], n_workers: int | None = None, progress: bool = True,
                 desc: str = "episodes") -> list[dict]:
    """Run every episode (on ``n_workers`` processes, default all cores) and return the records in order."""
    from tqdm.auto import tqdm

    n_workers = n_workers or os.cpu_count() or 1
    bar = tqdm(total=len(episodes), desc=desc, unit="ep", disable=not progress)
    if n_workers == 1 or len(episodes) < 2:
        out = []
        for ep in episodes:
            out.append(run_episode(ep))
            bar.update()
        bar.close()
        return out
    # group episodes of one controller into chunks so each worker reuses the controllers it built
    with mp.get_context("spawn").Pool(n_workers, initializer=_worker_init) as pool:
        out = []
        for rec in pool.imap(run_episode, episodes, chunksize=max(1, min(8, len(episodes) // (8 * n_workers)))):
            out.append(rec)
            bar.update()
    bar.close()
    return out


# ------------------------------------------------------------------------------------------------ statistics
def ci95(values) -> float:
    """95 % confidence half-width of the mean (Student t), 0 for fewer than two values."""
    v = np.asarray(values, dtype=float)
    if v.size < 2:
        return 0.0
    from scipy import stats

    return float(stats.t.ppf(0.975, v.size - 1) * v.std(ddof=1) / math.sqrt(v.size))


def reward_at(rec: dict, comfort_weight: float, power_weight: float = 1.0) -> float:
    """The episode's reward re-weighted (the weighted reward mode; the travel term is not recorded)."""
    return power_weight * rec["power_term"] + comfort_weight * rec["comfort_term"] + rec["end_stop_term"]
