"""One evaluation routine for every controller: episodes on fixed roads, in parallel, typed records.

An ``Episode`` names the env (id and kwargs), the road (class, speed, seed) and the controller (a
``ControllerSpec``, which worker processes build themselves); ``run_episodes`` plays a list of them on
``n_workers`` processes and returns one ``EpisodeRecord`` per episode, in the order given.

Held-out roads are ``reset(seed=HELD_OUT_SEED + k)``; training roads (for the fixed-setting sweeps that pick
the best fixed setting and the per-class oracle) use ``TRAIN_SEED + k``; RL training draws its roads from
its own seeded generators, which never produce these seeds' roads.
"""

from __future__ import annotations

import dataclasses
import math
import multiprocessing as mp
import os
from dataclasses import dataclass, field

import gymnasium as gym
import numpy as np

from .controllers import ControllerSpec

HELD_OUT_SEED = 1_000_000
TRAIN_SEED = 2_000_000
REPLAY_OVERSAMPLE = 10  # the W_k replay samples the body acceleration this many times per control interval
TERMS = ("power", "comfort", "travel", "end_stop")


@dataclass(frozen=True)
class Episode:
    """One episode to play: env id and kwargs (sorted pairs), the controller, the road (class, speed, seed)."""

    env_id: str
    controller: ControllerSpec
    road_class: str
    speed: float | None
    seed: int
    env_kwargs: tuple = ()
    wk: bool = False  # also the ISO 2631-1 W_k-weighted RMS acceleration, from a 1 kHz replay
    trace: bool = False  # also return the replay's time series (implies the replay)


def env_kwargs(**kwargs) -> tuple:
    return tuple(sorted(kwargs.items()))


@dataclass
class EpisodeRecord:
    """What one episode measured: the sums of the reward terms (``terms``) and the episode's means."""

    env_id: str
    controller: str
    family: str
    algo: str | None
    road_class: str
    speed: float
    seed: int
    steps: int
    reward: float
    terms: dict  # sum over the episode of each reward term (TERMS)
    mean_power_w: float
    road_power_w: float
    rms_body_accel_mps2: float
    rms_tyre_load_n: float  # sampled at the step ends
    rms_travel_m: float  # sampled at the step ends
    end_stop_hits: int
    terminated: bool
    termination: str = ""
    env_kwargs: dict = field(default_factory=dict)
    wk_rms_body_accel_mps2: float | None = None
    replay_rms_body_accel_mps2: float | None = None
    trace: dict | None = None

    @property
    def ride_vs_passive(self) -> float:
        """The episode's RMS body acceleration over the passive damper's on its road (the reward's normaliser):
        the root of the mean of the comfort term's per-step (a / a_passive)^2."""
        return math.sqrt(max(0.0, -self.terms["comfort"]) / max(self.steps, 1))

    def reward_at(self, spec) -> float:
        """The episode's reward under another ``rewards.RewardSpec`` (weighted mode: linear in the sums)."""
        if spec.mode != "weighted":
            raise ValueError("only the weighted reward is linear in the terms; a constrained one cannot be re-scored "
                             "from an episode's sums")
        return spec.combine(self.terms)

    def to_dict(self) -> dict:
        out = dataclasses.asdict(self)
        return {k: v for k, v in out.items() if v is not None}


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
        env = _ENVS[key] = gym.make(env_id, **kw)
    return env


def build(spec: ControllerSpec, env):
    """The controller object ``spec`` describes, for ``env`` (a gym env)."""
    from . import baselines

    if spec.family == "passive":
        return baselines.FixedSetting(env)  # the action is ignored: the env runs its passive damper
    if spec.family == "rl":
        from .models import SB3Controller

        return SB3Controller(spec.kwargs()["path"], spec.kwargs().get("weight"))
    return getattr(baselines, spec.factory)(env, **spec.kwargs())


class _Sums:
    """Running sums of an episode's step infos."""

    def __init__(self):
        self.terms = dict.fromkeys(TERMS, 0.0)
        self.reward = self.energy = self.road_energy = self.acc2 = self.tyre2 = self.trav2 = 0.0
        self.hits = self.steps = 0
        self.in_contact = False

    def add(self, reward, info):
        self.reward += reward
        for k in TERMS:
            self.terms[k] += info["rewards"][k]
        self.energy += info["power_w"]
        self.road_energy += info["road_power_w"]
        self.acc2 += info["body_accel_rms_mps2"] ** 2  # exact: the step's integral of a^2
        self.tyre2 += info["dynamic_tyre_load_n"] ** 2
        self.trav2 += info["travel_m"] ** 2
        contact = info["penetration_m"] > 0.0
        self.hits += contact and not self.in_contact
        self.in_contact = contact
        self.steps += 1


def play(env, ctrl, road_class: str, speed: float | None, seed: int, spec: ControllerSpec | None = None,
         env_id: str = "", keep_commands: bool = False) -> tuple[EpisodeRecord, list]:
    """One deterministic episode of ``ctrl`` (anything with SB3's ``predict``) on ``env`` (a gym env) on the
    road of (class, speed, seed); ``speed=None`` draws it from the env's range. Returns its record, named
    after ``spec`` when given, and (if asked) the per-step commands (ohm, -, -)."""
    options = {"road_class": road_class} if speed is None else {"road_class": road_class, "speed": speed}
    obs, info = env.reset(seed=seed, options=options)
    sums, commands = _Sums(), []
    start, done = True, False
    while not done:
        action, _ = ctrl.predict(obs, episode_start=np.array([start]), deterministic=True)
        start = False
        obs, reward, term, trunc, info = env.step(action)
        sums.add(reward, info)
        if keep_commands:
            commands.append((info["load_ohm"], info["valve"], info["bypass"]))
        done = term or trunc
    n = sums.steps
    rec = EpisodeRecord(
        env_id=env_id, controller=spec.name if spec else "", family=spec.family if spec else "rl",
        algo=spec.algo if spec else None, road_class=road_class, speed=env.unwrapped.speed, seed=seed, steps=n,
        reward=sums.reward, terms=dict(sums.terms), mean_power_w=sums.energy / n, road_power_w=sums.road_energy / n,
        rms_body_accel_mps2=math.sqrt(sums.acc2 / n), rms_tyre_load_n=math.sqrt(sums.tyre2 / n),
        rms_travel_m=math.sqrt(sums.trav2 / n), end_stop_hits=int(sums.hits), terminated=bool(term),
        termination=info.get("termination", ""),
    )
    return rec, commands


def run_episode(ep: Episode) -> EpisodeRecord:
    """Play one episode in this process, building and caching its env and controller."""
    passive = ep.controller.family == "passive"
    env = _env(ep.env_id, ep.env_kwargs, passive)
    key = (ep.controller, ep.env_id, ep.env_kwargs)
    ctrl = _CONTROLLERS.get(key)
    if ctrl is None:
        ctrl = _CONTROLLERS[key] = build(ep.controller, env)
    replay = ep.wk or ep.trace
    rec, commands = play(env, ctrl, ep.road_class, ep.speed, ep.seed, ep.controller, ep.env_id, replay)
    rec.env_kwargs = dict(ep.env_kwargs)
    if replay:
        rec.wk_rms_body_accel_mps2, rec.replay_rms_body_accel_mps2, rec.trace = _replay(env.unwrapped, commands,
                                                                                        passive, ep.trace)
    return rec


def _replay(env, commands, passive: bool, keep_trace: bool):
    """Re-simulate the episode open loop, sampled REPLAY_OVERSAMPLE times per control interval (the fast
    solver, the same road, the env's warm-up at the held inputs, then the commands) for what the env's steps
    cannot give: the W_k-weighted RMS acceleration (W_k reaches 100 Hz) and time traces."""
    from scipy import signal

    from rhes_gym import simulate
    from rhes_gym.comfort import wk_sos

    dt = env.dt
    n_w, _ = env.warmup_schedule()
    held = (env.load, env.valve, env.bypass)
    cmds = np.array([held] * n_w + commands, dtype=float)

    def schedule(j):
        return lambda t: float(cmds[min(int(t / dt + 1e-6), len(cmds) - 1), j])

    traj = simulate(env.params, env.road, env.speed, load=schedule(0), valve=schedule(1), bypass=schedule(2),
                    duration=len(cmds) * dt, damper="passive" if passive else "rhes", solver="fast",
                    control_interval=dt, sample_interval=dt / REPLAY_OVERSAMPLE, rtol=env.rtol)
    d = traj.data
    wk = signal.sosfilt(wk_sos(REPLAY_OVERSAMPLE / dt), d["a_s"])
    scored = d["t"] >= n_w * dt - 1e-9
    trace = None
    if keep_trace:
        trace = {k: d[k][scored].tolist() for k in ("t", "a_s", "power", "load", "bypass", "travel")}
    return float(np.sqrt(np.mean(wk[scored] ** 2))), float(np.sqrt(np.mean(d["a_s"][scored] ** 2))), trace


def _worker_init():
    # one BLAS / torch thread per worker: the workers are the parallelism
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    try:
        import torch

        torch.set_num_threads(1)
    except ImportError:  # the baselines do not need torch
        pass


def run_episodes(episodes: list[Episode], n_workers: int | None = None, progress: bool = True,
                 desc: str = "episodes") -> list[EpisodeRecord]:
    """Play every episode (on ``n_workers`` processes, default all cores); the records in order."""
    from tqdm.auto import tqdm

    n_workers = n_workers or os.cpu_count() or 1
    bar = tqdm(total=len(episodes), desc=desc, unit="ep", disable=not progress)
    out = []
    if n_workers == 1 or len(episodes) < 2:
        for ep in episodes:
            out.append(run_episode(ep))
            bar.update()
    else:
        # chunks keep the episodes of one controller together, so each worker reuses what it built
        chunk = max(1, min(8, len(episodes) // (8 * n_workers)))
        with mp.get_context("spawn").Pool(n_workers, initializer=_worker_init) as pool:
            for rec in pool.imap(run_episode, episodes, chunksize=chunk):
                out.append(rec)
                bar.update()
    bar.close()
    return out
