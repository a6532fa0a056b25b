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

from .seeds import HELD_OUT_SEED, TRAIN_SEED  # noqa: F401  (re-exported: the studies read them here too)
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
    from rhes_gym import baselines

    if spec.family == "passive":
        return baselines.FixedSetting(env)  # the action is ignored: the env runs its passive damper
    if spec.family == "rl":
        from .models import SB3Controller

        return SB3Controller(spec.kwargs()["path"], spec.kwargs().get("limit"), env)
    return getattr(baselines, spec.factory)(env, **spec.kwargs())


def _road_options(road_class: str, speed: float | None) -> dict:
    """The reset options of a road: its class, and its speed unless drawn from the env's range (None)."""
    return {"road_class": road_class} if speed is None else {"road_class": road_class, "speed": speed}


def play(env, ctrl, road_class: str, speed: float | None, seed: int, spec: ControllerSpec | None = None,
         env_id: str = "", keep_commands: bool = False) -> tuple[EpisodeRecord, list]:
    """One deterministic episode of ``ctrl`` (anything with SB3's ``predict``) on ``env`` (a gym env) on the
    road of (class, speed, seed); ``speed=None`` draws it from the env's range. Returns its record, named
    after ``spec`` when given, and (if asked) the per-step commands (ohm, -, -)."""
    obs, info = env.reset(seed=seed, options=_road_options(road_class, speed))
    sums, commands = EpisodeSums(1), []
    start, done = True, False
    while not done:
        action, _ = ctrl.predict(obs, episode_start=np.array([start]), deterministic=True)
        start = False
        obs, reward, term, trunc, info = env.step(action)
        sums.add_single(reward, term, trunc, info)
        if keep_commands:
            commands.append((info["load_ohm"], info["valve"], info["bypass"]))
        done = term or trunc
    return sums.record(0, env_id, spec, road_class, env.unwrapped.speed, seed), commands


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


# ------------------------------------------------------------------------------- many roads in one batch
BATCH_CARS = 64  # the most episodes of one controller played together in one batched env


def batchable(ep: Episode) -> bool:
    """Whether ``ep`` can be played as a car of the batched env (``rhes_gym.vector``): the fast solver, no
    time trace (the trace's per-sample outputs come from ``simulate``)."""
    kw = dict(ep.env_kwargs)
    return not ep.trace and kw.get("solver", "fast") == "fast" and kw.get("render_mode") is None


def _venv(env_id: str, kwargs: tuple, passive: bool, n: int, threads: int | None):
    key = ("vector", env_id, kwargs, passive, n, threads)
    venv = _ENVS.get(key)
    if venv is None:
        import rhes_gym  # noqa: F401  (registers the ids)

        kw = dict(kwargs)
        if passive:
            kw["damper"] = "passive"
        venv = _ENVS[key] = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point",
                                         num_threads=threads, **kw).unwrapped
    return venv


def run_batch(eps: list[Episode], threads: int | None = 1) -> list[EpisodeRecord]:
    """Play episodes of one controller and env on one batched env, car i on ``eps[i]``'s road:
    the same records as ``run_episode`` gives one by one (car i is bitwise the single env of its seed; an
    SB3 policy's batched forward pass may differ from its one-row pass in the last bits)."""
    if len(eps) == 1 and not batchable(eps[0]):
        return [run_episode(eps[0])]
    e0 = eps[0]
    passive = e0.controller.family == "passive"
    venv = _venv(e0.env_id, e0.env_kwargs, passive, len(eps), threads)
    key = (e0.controller, e0.env_id, e0.env_kwargs)
    ctrl = _CONTROLLERS.get(key)
    if ctrl is None:
        ctrl = _CONTROLLERS[key] = build(e0.controller, venv.proto)
    recs, episodes, actions, steps = play_batch(venv, ctrl, eps, keep_actions=e0.wk)
    if e0.wk:
        wk, rms = _replay_batch(venv.proto, episodes, actions, steps, passive)
        for i, rec in enumerate(recs):
            rec.wk_rms_body_accel_mps2, rec.replay_rms_body_accel_mps2 = float(wk[i]), float(rms[i])
    return recs


def play_batch(venv, ctrl, eps: list[Episode], keep_actions: bool = False):
    """Deterministic episodes of ``ctrl`` (anything with SB3's ``predict`` on a batch of observations) on
    ``venv`` (``rhes_gym.vector``'s env with one car per episode), car i on ``eps[i]``'s road: each car's record
    over its first episode, the episodes as the cars drew them (speed, road), the actions (steps x cars x
    action entries, if ``keep_actions``) and each car's number of scored steps."""
    obs = _reset_roads(venv, eps)
    episodes = [venv.episode(i) for i in range(len(eps))]  # each car's first (an ended car starts another)
    sums = EpisodeSums(len(eps))
    actions, start = [], np.ones(len(eps), dtype=bool)
    while sums.alive.any():
        action, _ = ctrl.predict(obs, episode_start=start, deterministic=True)
        start[:] = False
        action = np.asarray(action, dtype=np.float64).reshape(len(eps), -1)
        if keep_actions:
            actions.append(action)
        obs, reward, term, trunc, info = venv.step(action)
        sums.add(reward, term, trunc, info)
    recs = [sums.record(i, e.env_id, e.controller, e.road_class, episodes[i].speed, e.seed) for i, e in enumerate(eps)]
    for rec, e in zip(recs, eps):
        rec.env_kwargs = dict(e.env_kwargs)
    return recs, episodes, np.array(actions), sums.steps


def _reset_roads(venv, eps: list[Episode]) -> np.ndarray:
    """Car i on ``eps[i]``'s road: every car reset from its episode's seed, the cars of each further road class
    (or speed) again with theirs (Gymnasium's partial reset, ``options["reset_mask"]``)."""
    seeds = [e.seed for e in eps]
    kinds = [(e.road_class, e.speed) for e in eps]
    order = sorted(set(kinds), key=lambda k: -kinds.count(k))  # the largest group in the full reset
    obs, _ = venv.reset(seed=seeds, options=_road_options(*order[0]))
    for kind in order[1:]:
        mask = np.array([k == kind for k in kinds])
        obs, _ = venv.reset(seed=seeds, options={"reset_mask": mask, **_road_options(*kind)})
    return obs


class EpisodeSums:
    """Running sums of the step infos of ``n`` cars over each car's first episode (the single env is one car):
    the reward and its terms, power, road power, and the squares behind the RMS values."""

    def __init__(self, n: int):
        self.alive = np.ones(n, dtype=bool)
        self.terms = {k: np.zeros(n) for k in TERMS}
        self.reward, self.energy, self.road_energy = np.zeros(n), np.zeros(n), np.zeros(n)
        self.acc2, self.tyre2, self.trav2 = np.zeros(n), np.zeros(n), np.zeros(n)
        self.hits, self.steps = np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.int64)
        self.in_contact = np.zeros(n, dtype=bool)
        self.terminated = np.zeros(n, dtype=bool)
        self.termination = [""] * n

    def add(self, reward, term, trunc, info):
        """One step of every car: arrays over the cars, and infos as a vector env gives them."""
        a = self.alive  # every live car stepped (a car is reset only after its episode ended)
        self.reward[a] += reward[a]
        for k in TERMS:
            self.terms[k][a] += info["rewards"][k][a]
        self.energy[a] += info["power_w"][a]
        self.road_energy[a] += info["road_power_w"][a]
        self.acc2[a] += info["body_accel_rms_mps2"][a] ** 2  # exact: the step's integral of a^2
        self.tyre2[a] += info["dynamic_tyre_load_n"][a] ** 2
        self.trav2[a] += info["travel_m"][a] ** 2
        contact = info["penetration_m"] > 0.0
        self.hits[a] += (contact & ~self.in_contact)[a]
        self.in_contact = contact
        self.steps[a] += 1
        ended = a & (term | trunc)
        for i in np.flatnonzero(ended & term):
            self.terminated[i] = True
            self.termination[i] = info["termination"][i] or ""
        self.alive = a & ~ended

    def add_single(self, reward: float, term: bool, trunc: bool, info: dict) -> None:
        """One step of a single env (its scalar reward and its info dict) as the step of a batch of one."""
        one = {k: np.array([info[k]]) for k in _SUMMED}
        one["rewards"] = {k: np.array([info["rewards"][k]]) for k in TERMS}
        one["termination"] = [info.get("termination", "")]
        self.add(np.array([reward]), np.array([term]), np.array([trunc]), one)

    def record(self, i: int, env_id: str, spec: ControllerSpec | None, road_class: str, speed: float,
               seed: int) -> EpisodeRecord:
        """Car i's record from its sums."""
        n = int(self.steps[i])
        return EpisodeRecord(
            env_id=env_id, controller=spec.name if spec else "", family=spec.family if spec else "rl",
            algo=spec.algo if spec else None, road_class=road_class, speed=float(speed), seed=seed, steps=n,
            reward=float(self.reward[i]), terms={k: float(v[i]) for k, v in self.terms.items()},
            mean_power_w=float(self.energy[i] / n), road_power_w=float(self.road_energy[i] / n),
            rms_body_accel_mps2=math.sqrt(self.acc2[i] / n), rms_tyre_load_n=math.sqrt(self.tyre2[i] / n),
            rms_travel_m=math.sqrt(self.trav2[i] / n), end_stop_hits=int(self.hits[i]),
            terminated=bool(self.terminated[i]), termination=self.termination[i],
        )


_SUMMED = ("power_w", "road_power_w", "body_accel_rms_mps2", "dynamic_tyre_load_n", "travel_m", "penetration_m")


def _replay_batch(proto, episodes, actions: np.ndarray, steps: np.ndarray, passive: bool):
    """``_replay`` for a batch, on the compiled engine: each car re-driven open loop on its road from rest
    through its warm-up at the held inputs, then its actions (``actions[k, i]``: car i's at step k), in
    sub-steps of 1 / REPLAY_OVERSAMPLE of the interval, its body acceleration read at every sub-step's end.
    Returns each car's W_k-weighted and plain RMS body acceleration [m/s^2] over its scored steps."""
    from scipy import signal

    from rhes_gym.comfort import wk_sos

    n = len(episodes)
    sub = REPLAY_OVERSAMPLE
    # the replay observes one raw sensor, unclipped: the body acceleration [m/s^2]
    config = dataclasses.replace(proto.engine_config(), sensors=("body_accel",), sensor_scales=(1.0,),
                                 obs_clip=np.inf)
    cars = proto.make_cars(n, parallel=True, config=config)
    for i, ep in enumerate(episodes):
        proto.place_car(cars, i, ep)
    held = np.repeat(proto.action_of(proto.load, proto.valve, proto.bypass)[None, :], n, axis=0)
    out_wk, out_rms = np.zeros(n), np.zeros(n)
    # cars of one warm-up schedule together (one speed per batch but for random-speed episodes)
    schedules = [proto.warmup_schedule(ep.speed) for ep in episodes]
    for sched in sorted(set(schedules)):
        group = np.array([i for i, s in enumerate(schedules) if s == sched], dtype=np.int64)
        n_w, t_w = sched
        cars.start(group, np.zeros(group.size, dtype=np.int64), np.zeros(group.size))
        k_end = int(steps[group].max())
        a_s = np.zeros((sub * (n_w + k_end) + 1, group.size))
        a_s[0] = cars.OBS[group, 0]
        row = 1
        cars.set_interval(t_w / (sub * n_w) if n_w else 0.0)
        for _ in range(sub * n_w):
            cars.step(group, held)
            a_s[row] = cars.OBS[group, 0]
            row += 1
        cars.set_interval(proto.dt / sub)
        for k in range(k_end):
            for _ in range(sub):
                cars.step(group, actions[k])
                a_s[row] = cars.OBS[group, 0]
                row += 1
        first = sub * n_w  # the first observation's sample
        lasts = first + sub * steps[group] + 1  # each car's samples end with its episode
        valid = np.arange(a_s.shape[0])[:, None] < lasts[None, :]
        if not np.isfinite(a_s[valid]).all():
            j = int(np.argmin(np.where(valid, np.isfinite(a_s), True).all(axis=0)))
            raise FloatingPointError(f"the W_k replay of car {group[j]} ({episodes[group[j]].road_class} road) left "
                                     "the model's validity; replay it alone with harness.run_episode")
        a_s[~valid] = 0.0  # after a car's episode: not scored, kept out of the filter
        wk = signal.sosfilt(wk_sos(sub / proto.dt), a_s, axis=0)
        for j, i in enumerate(group):
            last = int(lasts[j])
            out_wk[i] = np.sqrt(np.mean(wk[first:last, j] ** 2))
            out_rms[i] = np.sqrt(np.mean(a_s[first:last, j] ** 2))
    return out_wk, out_rms


def _worker_init():
    # one BLAS / torch thread per worker: the workers are the parallelism
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    try:
        import torch

        torch.set_num_threads(1)
    except ImportError:  # the baselines do not need torch
        pass


def batches(episodes: list[Episode]) -> list[list[int]]:
    """The episodes' indices in batches: those of one controller and env (and W_k or not) together, at most
    BATCH_CARS a batch; an episode that cannot be batched alone."""
    groups: dict = {}
    out = []
    for k, ep in enumerate(episodes):
        if not batchable(ep):
            out.append([k])
            continue
        key = (ep.env_id, ep.controller, ep.env_kwargs, ep.wk)
        groups.setdefault(key, []).append(k)
    for ks in groups.values():
        out += [ks[j : j + BATCH_CARS] for j in range(0, len(ks), BATCH_CARS)]
    return sorted(out)


def _run_batch_worker(eps):
    return run_batch(eps, threads=1)  # the workers are the parallelism


def run_episodes(episodes: list[Episode], n_workers: int | None = None, progress: bool = True,
                 desc: str = "episodes") -> list[EpisodeRecord]:
    """Play every episode (on ``n_workers`` processes, default all cores), the roads of one controller
    together on the batched env (``run_batch``); the records in the order given."""
    from tqdm.auto import tqdm

    n_workers = n_workers or os.cpu_count() or 1
    # the policies' batches (a forward pass a step besides the cars) first, so no worker ends long after the other
    jobs = sorted(batches(episodes), key=lambda ks: episodes[ks[0]].controller.family != "rl")
    bar = tqdm(total=len(episodes), desc=desc, unit="ep", disable=not progress)
    out: list = [None] * len(episodes)

    def collect(ks, recs):
        for k, rec in zip(ks, recs):
            out[k] = rec
        bar.update(len(ks))

    if n_workers == 1 or len(jobs) < 2:
        for ks in jobs:
            collect(ks, run_batch([episodes[k] for k in ks], threads=None))
    else:
        with mp.get_context("spawn").Pool(n_workers, initializer=_worker_init) as pool:
            work = [[episodes[k] for k in ks] for ks in jobs]
            for ks, recs in zip(jobs, pool.imap(_run_batch_worker, work)):
                collect(ks, recs)
    bar.close()
    return out
