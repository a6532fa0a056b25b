"""Training SB3 PPO and SAC on the RHES envs (the logic behind ``train.py``).

Hyperparameters come from ``agents/hyperparams/{algo}.yml`` in rl-baselines3-zoo's format (one entry per env
id over a ``default`` anchor, YAML merge keys, only keys the zoo understands), with train.py's own settings in
its ``train_py`` entry, which the zoo ignores: the vector env (``vec_env``: ``batched``, the default, or SB3's
``dummy``/``subproc`` over single envs), the periodic evaluation (``eval_freq``, ``eval_roads``) and, for PPO,
``critic_warmup`` (env steps whose updates train the value function alone, ``critic_warmup_callback``). The
command line goes over both. A run is written in the zoo's layout (``agents/models.py``),
``<log_dir>/<algo>/<env_id>_<n>/``:

- ``best_model.zip`` (+ ``best_model.vecnormalize.pkl``): the policy with the best mean reward in the
  periodic evaluation on fixed roads (``agents.harness.TRAIN_SEED`` seeds, deterministic policy);
- ``<env_id>.zip`` (+ ``<env_id>/vecnormalize.pkl``): the policy at the end of training;
- ``<env_id>/args.yml``, ``<env_id>/config.yml``: the run's arguments and hyperparameters as the zoo writes
  them; ``<env_id>/run.yml``: the whole resolved configuration (env id and kwargs, algorithm, hyperparameters,
  seed, versions, wall time);
- ``evaluations.csv``: the periodic evaluations (with the wall time); ``tb/``: TensorBoard logs.

Observation normalisation (SB3's ``VecNormalize``, ``normalize: {norm_obs: true}``) is saved with every model;
the observations are already scaled by physical ranges, and the running normaliser still helps PPO, whose
pressure and current entries sit far below 1 on smooth roads.
"""

from __future__ import annotations

import copy
import csv
import math
import os
import pickle
import platform
import re
import time
from pathlib import Path

import numpy as np

HYPERPARAMS_DIR = Path(__file__).resolve().parent / "hyperparams"
from .controllers import ALGOS
from .policies import Composed, env_wrappers, wrap_env
from .hooks import TrainingHooks  # noqa: F401  (train()'s hooks; studies subclass it)
from .seeds import OFFSETS, cycled_roads
PROJECT_SECTION = "train_py"  # the entry of train.py's own settings in the hyperparameter files
PROJECT_KEYS = ("vec_env", "eval_freq", "eval_roads", "eval_roads_by_seed", "eval_classes", "critic_warmup",
                "ride_limit")
# keys of a hyperparameter entry that are not arguments of the SB3 algorithm (the zoo's and train.py's)
META_KEYS = ("n_envs", "n_timesteps", "policy", "normalize", "env_kwargs", "env_wrapper") + PROJECT_KEYS


def _entry(table: dict, env_id: str, path) -> dict:
    if env_id in table:
        return copy.deepcopy(table[env_id] or {})
    if "default" not in table:
        raise ValueError(f"{path} has no entry for {env_id!r} and no 'default' entry")
    return copy.deepcopy(table["default"] or {})


def load_hyperparams(algo: str, env_id: str, conf_file=None) -> dict:
    """The ``env_id`` entry of ``{algo}.yml`` (or of ``conf_file``; its ``default`` if it has none, as the zoo
    reads it) with train.py's settings from the ``train_py`` entry beside it."""
    import yaml

    if algo not in ALGOS:
        raise ValueError(f"algo = {algo!r} is not valid; choose one of {ALGOS}")
    path = Path(conf_file) if conf_file else HYPERPARAMS_DIR / f"{algo}.yml"
    if not path.is_file():
        raise FileNotFoundError(f"conf_file = {str(path)!r} does not exist")
    with open(path) as f:
        table = yaml.safe_load(f) or {}
    out = _entry({k: v for k, v in table.items() if k != PROJECT_SECTION}, env_id, path)
    out.update(_entry(table.get(PROJECT_SECTION) or {"default": {}}, env_id, f"{path}: {PROJECT_SECTION}"))
    return out


def zoo_hyperparams(hp: dict) -> dict:
    """The entries the zoo understands, sorted by key, as its ``config.yml`` holds them."""
    return {k: hp[k] for k in sorted(hp) if k not in PROJECT_KEYS}


def next_run_dir(log_dir, algo: str, env_id: str) -> Path:
    """``<log_dir>/<algo>/<env_id>_<n>`` with n one past the highest there (the zoo's numbering)."""
    base = Path(log_dir) / algo
    pattern = re.compile(re.escape(env_id) + r"_(\d+)$")
    ids = [int(m.group(1)) for d in base.glob(f"{env_id}_*") if (m := pattern.match(d.name))]
    return base / f"{env_id}_{max(ids, default=0) + 1}"


# Numeric hyperparameters and their valid ranges (an int flag for whole numbers): checked before a run starts,
# so a typo such as n_steps=-1 or learning_rate=abc is refused with its name instead of failing inside SB3.
NUMERIC = {
    "n_envs": (1, 1024, True), "n_timesteps": (1, 1e10, True), "n_steps": (2, 1e7, True),
    "batch_size": (1, 1e7, True), "n_epochs": (1, 1000, True), "gamma": (0.0, 1.0, False),
    "gae_lambda": (0.0, 1.0, False), "learning_rate": (1e-9, 1.0, False), "clip_range": (1e-6, 10.0, False),
    "ent_coef": (0.0, 10.0, False), "vf_coef": (0.0, 10.0, False), "max_grad_norm": (1e-6, 1e6, False),
    "buffer_size": (1, 1e9, True), "learning_starts": (0, 1e9, True), "train_freq": (1, 1e6, True),
    "gradient_steps": (-1, 1e6, True), "tau": (0.0, 1.0, False), "eval_freq": (1, 1e10, True),
    "eval_roads": (1, OFFSETS["training_eval"][1], True),  # the roads of its seed block (agents.seeds)
    "critic_warmup": (0, 1e10, True),
}


def check_hyperparams(hp: dict) -> None:
    """Refuse a numeric hyperparameter of the wrong type or outside its range, naming it."""
    from rhes_gym import validation as V

    for key, (lo, hi, whole) in NUMERIC.items():
        if key in hp:
            (V.integer if whole else V.number)(key, hp[key], lo, hi)


def check_env_id(env_id: str) -> None:
    """A clear error for an env id that is not registered (``rhes_gym`` registers its ids on import)."""
    import gymnasium as gym

    import rhes_gym  # noqa: F401

    if env_id not in gym.registry:
        ours = sorted(k for k in gym.registry if k.startswith("RHES"))
        raise ValueError(f"env = {env_id!r} is not a registered env id; this project registers {', '.join(ours)}")


def eval_roads(env, n: int, classes=None, seed: int | None = None) -> list[tuple[str, int]]:
    """Fixed evaluation roads for training: (class, seed) pairs cycling over ``classes`` (default: the env's).
    With a training ``seed`` (``eval_roads_by_seed``), that seed's own ``n`` roads of the block (seed 0's are the
    shared ones), so the draw of the evaluation roads enters the spread over training seeds."""
    classes = env.unwrapped.road_classes if classes is None else classes
    if seed is None:
        return cycled_roads("training_eval", classes, n)
    block = OFFSETS["training_eval"][1]
    if (seed + 1) * n > block:
        raise ValueError(f"eval_roads_by_seed: seed = {seed} with eval_roads = {n} needs roads up to "
                         f"{(seed + 1) * n - 1} of the evaluation block's {block}; valid seeds [0, {block // n - 1}]")
    return cycled_roads("training_eval", classes, n, start=seed * n)


class _Normalised:
    """A model being trained, behind ``predict`` with the training normaliser's current statistics."""

    def __init__(self, model, norm):
        self.model, self.norm = model, norm

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        if self.norm is not None:
            obs = self.norm.normalize_obs(obs)
        return self.model.predict(obs, state=state, episode_start=episode_start, deterministic=deterministic)


def batched_eval_env(env_id: str, env_kwargs: dict, wrappers, n: int):
    """The periodic evaluation's batched env, one car per road, with the compositions of the action
    wrappers; None where the roads are played one by one on the single env instead (the reference solver, a
    render mode, a wrapper with no ``controller`` form). Car i is bitwise the single env of its seed."""
    if env_kwargs.get("solver", "fast") != "fast" or env_kwargs.get("render_mode") is not None:
        return None
    if not all(hasattr(cls, "controller") for cls, _ in wrappers):
        return None
    import gymnasium as gym

    venv = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point", **env_kwargs).unwrapped
    return venv, [cls.controller(venv.proto, **kw).compose for cls, kw in wrappers]


def evaluate_on_roads(model, norm, env, roads, wrap=None, batched=None, by_road: bool = False) -> dict:
    """Deterministic episodes of ``model`` on fixed roads: mean reward, power [W], RMS accel [m/s^2], ride
    over the passive damper's; ``wrap(ctrl)`` may wrap the controller (a study's ``TrainingHooks.controller``).
    With ``batched`` (``batched_eval_env``'s) the roads are played together, one car each, instead of one by
    one on ``env``: the same episodes, the policy's forward pass on a batch (its figures may move in the last
    bits) and faster (8 roads of classes A-D and mixed, a 64 x 64 SAC policy on the residual wrapper: 2.0 s
    against 7.9 s, measured on 2026-12-17 on the 2-core machine). ``by_road``: also each road's RMS body
    acceleration [m/s^2], in ``roads``' order (``rms_by_road_mps2``, a tuple: not an evaluations.csv column)."""
    from .harness import Episode, play, play_batch

    ctrl = _Normalised(model, norm)
    ctrl = wrap(ctrl) if wrap is not None else ctrl
    if batched is not None:
        venv, composes = batched
        eps = [Episode(env.spec.id if env.spec else "", None, road_class, None, seed) for road_class, seed in roads]
        recs = play_batch(venv, Composed(ctrl, composes), eps)[0]
    else:
        recs = [play(env, ctrl, road_class, None, seed)[0] for road_class, seed in roads]
    rewards = [r.reward for r in recs]
    extra = {"rms_by_road_mps2": tuple(float(r.rms_body_accel_mps2) for r in recs)} if by_road else {}
    return {**extra, "mean_reward": float(np.mean(rewards)), "std_reward": float(np.std(rewards)),
            "mean_power_w": float(np.mean([r.mean_power_w for r in recs])),
            "rms_body_accel_mps2": float(np.mean([r.rms_body_accel_mps2 for r in recs])),
            "ride_vs_passive": float(np.mean([r.ride_vs_passive for r in recs])),
            # the roughest class's mean ride: a ride limit meant for each class holds on every class only if
            # it holds here (the front study's per-class multipliers ranked their checkpoints by it)
            "ride_worst_class": float(max(np.mean([r.ride_vs_passive for r in recs if r.road_class == c])
                                          for c in {r.road_class for r in recs}))}


def save_model(model, norm, path: Path) -> None:
    """``path``.zip and, with a normaliser, ``path``.vecnormalize.pkl (SB3's VecNormalize without its env)."""
    model.save(str(path))
    if norm is not None:
        with open(f"{path}.vecnormalize.pkl", "wb") as f:
            pickle.dump(norm, f)


def critic_warmup_callback(steps: int):
    """A PPO callback that freezes the policy (its actor network, action head and log std) for the updates of
    the first ``steps`` env steps, so they train the value function alone; the burn-in of residual policy
    learning (Silver et al. 2018, arXiv:1812.06298): a policy that starts at a good base controller meets a
    critic that knows nothing, and its first advantages are noise that could move it off the base. The actor's
    parameters take no gradient while frozen (Adam skips them), so it is the base controller, exactly. (On the
    front study's residuals it did not keep them on their base once it ended; the learning rate did: README.)"""
    from stable_baselines3.common.callbacks import BaseCallback

    if not (isinstance(steps, int) and steps >= 0):
        raise ValueError(f"critic_warmup = {steps!r} is outside its valid range [0, inf) [env steps]")

    class CriticWarmup(BaseCallback):
        def __init__(self):
            super().__init__()
            self.frozen = False

        def _actor(self):
            p = self.model.policy
            if not (hasattr(p, "mlp_extractor") and hasattr(p, "action_net")):
                raise ValueError(f"critic_warmup: {type(p).__name__} is not an actor-critic policy (PPO's)")
            if p.share_features_extractor and any(True for _ in p.features_extractor.parameters()):
                raise ValueError("critic_warmup: the policy shares a trainable feature extractor with the critic")
            log_std = getattr(p, "log_std", None)  # a Gaussian policy's state-independent log std
            return [*p.mlp_extractor.policy_net.parameters(), *p.action_net.parameters(),
                    *([log_std] if log_std is not None else [])]

        def _set(self, frozen: bool):
            for q in self._actor():
                q.requires_grad_(not frozen)
            self.frozen = frozen

        def _on_training_start(self):
            if steps > 0:
                self._set(True)

        def _on_rollout_end(self):  # before the update of this rollout
            if self.frozen and self.num_timesteps >= steps:
                self._set(False)

        def _on_step(self):
            return True

    return CriticWarmup()


def _callbacks(total, eval_env, roads, eval_freq, run_dir, progress, max_minutes=None, hooks=None, batched=None):
    from stable_baselines3.common.callbacks import BaseCallback
    from tqdm.auto import tqdm

    class TrainingCallback(BaseCallback):
        """Progress bar, periodic evaluation on fixed roads keeping the best model, and episode logs."""

        def __init__(self):
            super().__init__()
            self.best = -math.inf
            self.best_row = None  # the evaluation whose model is best_model.zip
            self.next_eval = eval_freq
            self.rows = []
            self.bar = None
            self.ep_power: list = []

        def _on_training_start(self):
            self.bar = tqdm(total=total, desc="train", unit="step", disable=not progress, smoothing=0.05)

        def _on_step(self):
            self.bar.update(self.training_env.num_envs)
            for info in self.locals.get("infos", []):
                if "power_w" in info:
                    self.ep_power.append(info["power_w"])
            if len(self.ep_power) >= 1000:
                self.logger.record("rollout/power_w", float(np.mean(self.ep_power)))
                self.ep_power = []
            if self.num_timesteps >= self.next_eval:
                self.next_eval += eval_freq
                self._evaluate()
            if max_minutes is not None and time.time() - self.t0 > 60.0 * max_minutes:
                self.bar.write(f"train: stopped at {self.num_timesteps} steps, the wall-time limit of {max_minutes} min")
                return False
            return True

        def _evaluate(self):
            norm = self.model.get_vec_normalize_env()
            def run(wrap, composes):
                if composes is not None and batched is None:
                    raise ValueError("this recipe's evaluation needs the batched engine (solver 'fast', no render)")
                played = batched if composes is None else (batched[0], composes)
                return evaluate_on_roads(self.model, norm, eval_env, roads, wrap, played,
                                         by_road=hooks is not None and hooks.by_road)

            res = hooks.evaluate(run) if hooks is not None else run(None, None)
            res["timesteps"] = self.num_timesteps
            res["wall_s"] = time.time() - self.t0
            if hooks is not None:
                hooks.on_evaluation(res)
            res.pop("rms_by_road_mps2", None)  # the hooks' alone: evaluations.csv keeps one value a column
            res["score"] = float(hooks.score(res)) if hooks is not None else res["mean_reward"]
            self.rows.append(res)
            for k in ("mean_reward", "mean_power_w", "rms_body_accel_mps2"):
                self.logger.record(f"eval/{k}", res[k])
            self.logger.dump(self.num_timesteps)
            if res["score"] > self.best:
                self.best, self.best_row = res["score"], res
                save_model(self.model, norm, run_dir / "best_model")
            self.bar.set_postfix(eval=f"{res['mean_reward']:.1f}", best=f"{self.best:.1f}")
            with open(run_dir / "evaluations.csv", "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=list(self.rows[0]))
                w.writeheader()
                w.writerows(self.rows)

        def _on_training_end(self):
            if not self.rows or self.rows[-1]["timesteps"] != self.num_timesteps:
                self._evaluate()
            self.bar.close()

    cb = TrainingCallback()
    cb.t0 = time.time()
    return cb


def train(env_id: str = "RHESSemiActive-v0", algo: str = "ppo", timesteps: int | None = None, seed: int = 0,
          n_envs: int | None = None, log_dir: str | os.PathLike = "runs", env_kwargs: dict | None = None,
          hyperparams: dict | None = None, progress: bool = True, run_name: str | None = None,
          conf_file=None, max_minutes: float | None = None, hooks=None, ride_limit=None) -> Path:
    """Train ``algo`` on ``env_id``; return the run directory (see the module docstring). Env kwargs given here
    override the hyperparameter file's ``env_kwargs``; ``max_minutes`` stops training after that much wall
    time (the last evaluation and the final model are kept as for a full run). ``hooks`` (for studies) is a
    ``TrainingHooks``. ``ride_limit`` L trains with the ride-limit recipe (``agents.ride_limit``): its
    hyperparameter file ``hyperparams/ride_limit/<algo>.yml`` unless ``conf_file``, a residual on the best
    baseline riding at or below L on base roads, the PID Lagrangian, the best model the most power within L.
    Several limits (a list) train one limit-conditioned policy for all of them (``agents.conditioned``), with
    the recipe's steps, evaluation interval and critic warm-up times their number unless ``timesteps`` or
    ``hyperparams`` set them, so each limit has the steps and evaluations of a unit of its own."""
    import gymnasium as gym

    import rhes_gym

    limits = None
    if ride_limit is not None:
        limits = _ride_limits(ride_limit)
        if hooks is not None:
            raise ValueError("ride_limit and hooks: the ride-limit recipe is its own hooks; give one of them")
        conf_file = conf_file or HYPERPARAMS_DIR / "ride_limit" / f"{algo}.yml"
    hp = _resolved_hyperparams(env_id, algo, conf_file, hyperparams, n_envs, timesteps, seed, max_minutes)
    if limits is not None and len(limits) > 1:
        _scale_for_limits(hp, len(limits), given=set(hyperparams or {}) | ({"n_timesteps"} if timesteps else set()))
    n_envs, timesteps = hp["n_envs"], hp["n_timesteps"]
    env_kwargs = {**(hp.get("env_kwargs") or {}), **(env_kwargs or {})}
    probe = gym.make(env_id, **env_kwargs)  # bad env kwargs fail here, before anything is written
    classes = list(hp.get("eval_classes") or probe.unwrapped.road_classes)
    by_seed = hp.get("eval_roads_by_seed", False)
    if not isinstance(by_seed, bool):
        from rhes_gym import validation as V

        raise V.type_error("eval_roads_by_seed", by_seed, "true or false")
    roads = eval_roads(probe, int(hp.get("eval_roads", 8)), classes, seed if by_seed else None)
    ride_record = None
    if ride_limit is not None:
        hooks, ride_record = _ride_limit_hooks(env_id, algo, limits, env_kwargs, hp, classes, roads,
                                               probe.unwrapped, progress)
    probe.close()
    run_dir = Path(log_dir) / algo / run_name if run_name else next_run_dir(log_dir, algo, env_id)

    import torch  # only now: every setting above is checked without waiting seconds for torch to load

    torch.set_num_threads(1)  # small MLPs: threads cost more than they give; the cores run envs
    wrappers = env_wrappers(hp)
    hooks = hooks or TrainingHooks()
    venv = _training_venv(env_id, n_envs, seed, env_kwargs, hp, wrappers, hooks, run_dir)
    model = _build_model(algo, hp, venv, seed, run_dir, hooks.algo_kwargs(run_dir))
    params_dir = run_dir / env_id
    params_dir.mkdir(parents=True, exist_ok=True)  # only now: bad hyperparameters have failed above

    eval_env = wrap_env(gym.make(env_id, **env_kwargs), wrappers)
    eval_freq = int(hp.get("eval_freq", max(timesteps // 10, 1)))
    args = {"algo": algo, "env": env_id, "env_kwargs": env_kwargs, "seed": seed, "n_timesteps": timesteps,
            "gym_packages": ["rhes_gym"], "log_folder": str(Path(log_dir)), "trained_by": "train.py"}
    config = {
        "env_id": env_id, "algo": algo, "seed": seed, "conf_file": str(conf_file) if conf_file else None,
        "timesteps": timesteps, "n_envs": n_envs, "env_kwargs": env_kwargs, "hyperparams": hp,
        "eval_roads": [list(r) for r in roads], "eval_freq": eval_freq,
        **({"ride_limit": ride_record} if ride_record is not None else {}),
        "versions": {"rhes_gym": rhes_gym.__version__, "python": platform.python_version(),
                     "torch": str(torch.__version__), "stable_baselines3": _version("stable_baselines3")},
    }
    _write_yaml(params_dir / "args.yml", args)
    _write_yaml(params_dir / "config.yml", zoo_hyperparams(hp))
    _write_yaml(params_dir / "run.yml", config)
    batched = batched_eval_env(env_id, env_kwargs, wrappers, len(roads))
    cb = _callbacks(timesteps, eval_env, roads, eval_freq, run_dir, progress, max_minutes, hooks, batched)
    extra_cbs = list(hooks.callbacks(run_dir))
    if hp.get("critic_warmup"):
        extra_cbs.append(critic_warmup_callback(int(hp["critic_warmup"])))
    t0 = time.time()
    model.learn(total_timesteps=timesteps, callback=[cb, *extra_cbs] if extra_cbs else cb, tb_log_name=algo)
    if ride_record is not None and cb.best_row is not None:
        _check_ride_kept(ride_record, cb.best_row, run_dir, int(hp.get("critic_warmup") or 0))
    _save_run(model, cb, config, run_dir / env_id, time.time() - t0)
    venv.close()
    eval_env.close()
    if batched is not None:
        batched[0].close()
    return run_dir


def _training_venv(env_id, n_envs, seed, env_kwargs, hp, wrappers, hooks, run_dir):
    """The training env: ``n_envs`` cars (``make_training_env``), the hooks' wrapper, and SB3's VecNormalize
    where the hyperparameters ask for it (observations only unless they say otherwise)."""
    from stable_baselines3.common.vec_env import VecNormalize

    venv = make_training_env(env_id, n_envs, seed, env_kwargs, hp.get("vec_env", "batched"), wrappers)
    venv = hooks.wrap_venv(venv, run_dir)
    normalize = hp.get("normalize", False)
    if normalize:
        norm_kw = normalize if isinstance(normalize, dict) else {}
        venv = VecNormalize(venv, **{"norm_obs": True, "norm_reward": False, **norm_kw})
    return venv


def _check_ride_kept(record: dict, best: dict, run_dir: Path, warmup: int = 0) -> None:
    """Into run.yml's ride_limit record: the best model's evaluated ride, whether it is within the limit and
    whether it is a checkpoint of the critic's ``warmup`` [env steps]; a warning where no periodic evaluation was
    within (the best model is then the least excess, not a unit of that ride), and one where the best is a
    warm-up checkpoint (the policy is then its base with the untrained residual: nothing was learned)."""
    import warnings

    step = int(best["timesteps"])
    record["best_timesteps"] = step
    record["best_in_warmup"] = bool(warmup and step <= warmup)
    if record["best_in_warmup"]:
        base = record.get("base", record.get("bases", "(given)"))
        warnings.warn(f"{run_dir}: its best model is a checkpoint of the critic's warm-up (step {step:,} of "
                      f"critic_warmup = {warmup:,}), its base {base!r} with the untrained residual: no later "
                      "periodic evaluation harvested more within the ride limit, so the unit learned nothing "
                      "(with margin_se > 0, a smaller margin leaves it more ride)", RuntimeWarning, stacklevel=3)
    if "limits" in record:  # a conditioned run: each limit's columns (agents.conditioned.ConditionedHooks)
        from .conditioned import limit_key

        keys = [limit_key(v) for v in record["limits"]]
        record["best_ride"] = [float(best[f"ride@{k}"]) for k in keys]
        outside = [v for k, v in zip(keys, record["limits"]) if best[f"ride_bound@{k}"] > v]
        record["best_within_limit"] = not outside
        if outside:
            warnings.warn(f"{run_dir}: no periodic evaluation rode within every ride limit; its best model rides "
                          f"above {', '.join(f'{v:g}' for v in outside)} on the evaluation roads (the least total "
                          "excess): train longer", RuntimeWarning, stacklevel=3)
        return
    ride, bound, limit = best["ride_vs_passive_runs"], best["ride_bound"], record["limit"]
    record["best_ride"] = float(ride)
    record["best_within_limit"] = bool(bound <= limit)
    if not record["best_within_limit"]:
        margin = f", {bound:.3f} with its margin" if bound != ride else ""
        warnings.warn(f"{run_dir}: no periodic evaluation rode within ride_limit = {limit:g} (its best model rides "
                      f"{ride:.3f} on the evaluation roads{margin}, the least excess); its base "
                      f"{record.get('base', '(given)')!r} could not be trained down to it: train longer, or set "
                      "base_slack: 0 in the ride_limit entry for a base within the limit itself", RuntimeWarning,
                      stacklevel=3)


def _save_run(model, cb, config: dict, params_dir: Path, wall_s: float) -> None:
    """After training: the final model (``<run>/<env_id>.zip``), its VecNormalize statistics, and run.yml
    completed with the wall time, the steps trained and the best evaluation."""
    norm = model.get_vec_normalize_env()
    model.save(str(params_dir))
    if norm is not None:
        with open(params_dir / "vecnormalize.pkl", "wb") as f:
            pickle.dump(norm, f)
    config["wall_time_s"] = round(wall_s, 1)
    config["trained_timesteps"] = int(model.num_timesteps)
    best = cb.best_row if cb.best_row is not None else {"mean_reward": cb.best}
    config["best_eval_reward"] = best["mean_reward"]
    config["best_eval_score"] = cb.best
    _write_yaml(params_dir / "run.yml", config)


# A number as Python writes it. YAML 1.1 (PyYAML) reads "1e-3" and "3E5" as strings, since its floats need a
# dot ("1.0e-3"); on the command line a user writes them as Python does.
_NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")


def key_values(items, flag: str) -> dict:
    """``["KEY=VALUE", ...]`` of a command-line flag as a dict, each VALUE parsed as YAML (with ``1e-3`` a number,
    as Python reads it, where YAML 1.1 would leave a string); a clear error naming ``flag`` for an item without
    ``=``."""
    import yaml

    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise ValueError(f"{flag} {item!r} must be KEY=VALUE")
        parsed = yaml.safe_load(value)
        if isinstance(parsed, str) and _NUMBER.fullmatch(parsed.strip()):
            parsed = float(parsed)
        out[key] = parsed
    return out


def _ride_limits(ride_limit) -> list[float]:
    """``train(ride_limit=...)`` as checked limits: one (a number, or a list of one) or several, sorted."""
    from .conditioned import check_limits
    from .multiplier import check_limit

    given = list(ride_limit) if isinstance(ride_limit, (list, tuple)) else [ride_limit]
    return check_limits(given) if len(given) > 1 else [check_limit(given[0])]


def _scale_for_limits(hp: dict, n_limits: int, given: set) -> None:
    """A conditioned run's steps, evaluation interval and critic warm-up, each ``n_limits`` times the recipe's
    (each limit those of a unit of its own), where the caller has not set them (``given``)."""
    for key in ("n_timesteps", "eval_freq", "critic_warmup"):
        if hp.get(key) and key not in given:
            hp[key] *= n_limits


def _ride_limit_hooks(env_id, algo, limits, env_kwargs, hp, classes, roads, env, progress):
    """The ride-limit recipe's hooks for one limit (``agents.ride_limit``) or several (one limit-conditioned
    policy, ``agents.conditioned``), with the base rule picked at each limit written into ``hp`` as the
    env_wrapper (unless the hyperparameters name one, for one limit), and the record of the choice for run.yml."""
    from .conditioned import conditioned_wrapper
    from .ride_limit import (RideLimitHooks, base_entry, base_table, base_wrapper, passive_accels_on, pick_base,
                             recipe_settings)

    made = [recipe_settings(limit, hp.get("ride_limit")) for limit in limits]
    settings, multipliers = made[0][0], [m for _, m in made]
    if env.reward_spec.mode != "weighted":
        raise ValueError(f"reward_mode = {env.reward_spec.mode!r}: the ride limit replaces the env's comfort weight "
                         "in its weighted reward; use reward_mode='weighted'")
    several = len(limits) > 1
    record = {"limits": list(limits)} if several else {"limit": limits[0]}
    record["settings"] = settings
    scale = float(settings["scale"])
    if several and hp.get("env_wrapper"):
        raise ValueError("env_wrapper: a run for several ride limits picks one base a limit itself; "
                         "give no env_wrapper")
    bases = None  # one a limit (several limits: always picked here)
    if not hp.get("env_wrapper"):
        table = base_table(env_id, env_kwargs, classes, int(settings["base_roads"]), env.action_inputs,
                           workers=None, progress=progress)
        specs = [pick_base(table, limit, float(settings["base_slack"])) for limit in limits]
        bases = [base_entry(s) for s in specs]
        hp["env_wrapper"] = [conditioned_wrapper(bases, limits, scale) if several else base_wrapper(specs[0], scale)]
        names = [s.name for s in specs]
        record.update({"bases": names} if several else {"base": names[0]})
        record["base_candidates"] = [{k: v for k, v in t.items() if k != "spec"} for t in table]
        if progress:
            for limit, spec in zip(limits, specs):
                chosen = next(t for t in table if t["rule"] == spec.name)
                print(f"ride limit {limit:g}: base {spec.name} ({chosen['power_w']:.2f} W at ride "
                      f"{chosen['ride']:.3f} on {settings['base_roads']} base roads of {', '.join(classes)})")
    passive = passive_accels_on(env_id, env_kwargs, roads)
    record["passive_accel_mps2"] = float(np.mean(passive))
    reference = env.mean_normalisers()  # the training reward's one pair for every road (RideConstraint)
    record["reward_reference"] = {"road_power_w": reference.road_power, "passive_accel_mps2": reference.passive_accel}
    w, margin, pw = env.reward_spec.comfort_weight, float(settings["margin_se"]), env.reward_spec.power_weight
    if not several:
        return RideLimitHooks(algo, multipliers[0], w, passive, margin, reference, pw), record
    from .conditioned import ConditionedHooks

    return ConditionedHooks(algo, multipliers, w, passive, env, limits, bases, scale, margin, reference, pw,
                            bool(settings["balance_limits"]), float(hp.get("gamma", 0.99))), record


def _resolved_hyperparams(env_id: str, algo: str, conf_file, hyperparams, n_envs, timesteps, seed: int,
                          max_minutes) -> dict:
    """train()'s hyperparameters: the file's entry with ``hyperparams`` over it and ``n_envs`` / ``n_timesteps``
    resolved from the arguments, every one checked before anything is built or written."""
    check_env_id(env_id)
    hp = load_hyperparams(algo, env_id, conf_file)
    hp.update(hyperparams or {})
    check_hyperparams(hp)
    if hp.get("critic_warmup") and algo != "ppo":
        raise ValueError(f"critic_warmup = {hp['critic_warmup']!r}: only PPO takes it (an on-policy actor-critic; "
                         "SAC's learning_starts is its own burn-in)")
    n_envs = int(n_envs if n_envs is not None else hp.get("n_envs", 1))
    timesteps = int(timesteps if timesteps is not None else hp.get("n_timesteps", 100_000))
    for name, v, lo in (("timesteps", timesteps, 1), ("n_envs", n_envs, 1), ("seed", seed, 0)):
        if v < lo:
            raise ValueError(f"{name} = {v!r} is outside its valid range [{lo}, inf)")
    hp["n_envs"], hp["n_timesteps"] = n_envs, timesteps
    if max_minutes is not None and not max_minutes > 0:
        raise ValueError(f"max_minutes = {max_minutes!r} is outside its valid range (0, inf) [min]")
    return hp


def _build_model(algo: str, hp: dict, venv, seed: int, run_dir: Path, extra: dict):
    """The SB3 model of ``hp`` (YAML names of activations resolved) on ``venv``; SB3's refusals as ValueError."""
    import torch
    from stable_baselines3 import PPO, SAC

    algo_kwargs = copy.deepcopy({k: v for k, v in hp.items() if k not in META_KEYS})  # SB3 edits policy_kwargs
    pk = dict(algo_kwargs.get("policy_kwargs") or {})
    if isinstance(pk.get("activation_fn"), str):  # YAML names the activation: relu, tanh, elu
        names = {"relu": torch.nn.ReLU, "tanh": torch.nn.Tanh, "elu": torch.nn.ELU}
        if pk["activation_fn"] not in names:
            raise ValueError(f"policy_kwargs.activation_fn = {pk['activation_fn']!r} is not valid; choose one of {sorted(names)}")
        pk["activation_fn"] = names[pk["activation_fn"]]
        algo_kwargs["policy_kwargs"] = pk
    cls = {"ppo": PPO, "sac": SAC}[algo]
    try:
        return cls(hp.get("policy", "MlpPolicy"), venv, seed=seed, device="cpu", verbose=0,
                   tensorboard_log=str(run_dir / "tb"), **algo_kwargs, **extra)
    except (AssertionError, TypeError, ValueError) as exc:  # SB3's own checks of its arguments
        venv.close()
        raise ValueError(f"stable-baselines3 refused the {algo.upper()} hyperparameters {algo_kwargs}: {exc}") from None


def _write_yaml(path: Path, data: dict) -> None:
    import yaml

    path.write_text(yaml.safe_dump(data, sort_keys=False))


VEC_ENVS = ("batched", "dummy", "subproc")


def make_training_env(env_id: str, n_envs: int, seed: int, env_kwargs: dict, kind: str = "batched",
                      wrappers=()):
    """The SB3 ``VecEnv`` of ``n_envs`` cars seeded ``seed + i``: ``batched`` is ``rhes_gym.vector``'s one
    compiled call for all cars (``as_sb3``); ``dummy`` and ``subproc`` are SB3's own vector envs over single
    envs (the set-up before the batched engine, kept for comparison: car i's episodes are the same in all three).
    ``wrappers`` (``env_wrappers``) wrap each single env; on the batched env, through each wrapper class's
    ``vec_env_wrapper(venv, env, **kwargs)`` (a wrapper without one is refused: use vec_env dummy)."""
    import gymnasium as gym
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecMonitor

    from rhes_gym.vector import as_sb3

    if kind not in VEC_ENVS:
        raise ValueError(f"vec_env = {kind!r} is not valid; choose one of {VEC_ENVS}")
    if kind == "batched":
        for cls, _ in wrappers:
            if not hasattr(cls, "vec_env_wrapper"):
                raise ValueError(f"env_wrapper {cls.__module__}.{cls.__name__} has no vec_env_wrapper for the "
                                 "batched env; set vec_env: dummy (or subproc) to train with it")
        venv = as_sb3(gym.make_vec(env_id, num_envs=n_envs, **env_kwargs))
        if wrappers:
            layout = gym.make(env_id, **env_kwargs).unwrapped  # the rule's observation and action layout
            for cls, kwargs in wrappers:
                venv = cls.vec_env_wrapper(venv, layout, **kwargs)
        venv = VecMonitor(venv)
        venv.seed(seed)
        return venv
    cls = SubprocVecEnv if kind == "subproc" and n_envs > 1 else DummyVecEnv
    return make_vec_env(env_id, n_envs=n_envs, seed=seed, env_kwargs=env_kwargs, vec_env_cls=cls,
                        wrapper_class=(lambda env: wrap_env(env, wrappers)) if wrappers else None)


def _version(module: str) -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(module.replace("_", "-"))
    except PackageNotFoundError:
        return "unknown"
