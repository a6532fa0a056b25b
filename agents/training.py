"""Training SB3 PPO and SAC on the RHES envs (the logic behind ``train.py``).

Hyperparameters come from ``agents/hyperparams/{algo}.yml``, keyed by env id with a ``default`` entry (the
rl-baselines3-zoo convention): the env's entry is laid over ``default``, then the command line over both.
A run directory holds:

- ``best_model.zip`` (+ ``best_model.vecnormalize.pkl``): the policy with the best mean reward in the
  periodic evaluation on fixed roads (``agents.harness.TRAIN_SEED`` seeds, deterministic policy);
- ``final_model.zip`` (+ ``final_model.vecnormalize.pkl``): the policy at the end of training;
- ``config.yml``: the resolved configuration (env id and kwargs, algorithm, hyperparameters, seed, versions);
- ``evaluations.csv``: the periodic evaluations; ``tb/``: TensorBoard logs.

Observation normalisation (SB3's ``VecNormalize``, ``normalize: true``) is saved with every model; the
observations are already scaled by physical ranges, and the running normaliser still helps PPO, whose
pressure and current entries sit far below 1 on smooth roads.
"""

from __future__ import annotations

import copy
import csv
import math
import os
import pickle
import platform
import time
from pathlib import Path

import numpy as np

HYPERPARAMS_DIR = Path(__file__).resolve().parent / "hyperparams"
ALGOS = ("ppo", "sac")
# keys of a hyperparameter entry that are not arguments of the SB3 algorithm
META_KEYS = ("n_envs", "n_timesteps", "policy", "normalize", "eval_freq", "eval_roads", "vec_env")


def load_hyperparams(algo: str, env_id: str) -> dict:
    """The ``default`` entry of ``{algo}.yml`` with the ``env_id`` entry laid over it."""
    import yaml

    if algo not in ALGOS:
        raise ValueError(f"algo = {algo!r} is not valid; choose one of {ALGOS}")
    path = HYPERPARAMS_DIR / f"{algo}.yml"
    with open(path) as f:
        table = yaml.safe_load(f) or {}
    if "default" not in table:
        raise ValueError(f"{path} has no 'default' entry")
    out = copy.deepcopy(table["default"])
    for k, v in (table.get(env_id) or {}).items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = {**out[k], **v}
        else:
            out[k] = v
    return out


# Numeric hyperparameters and their valid ranges (an int flag for whole numbers): checked before a run starts,
# so a typo such as n_steps=-1 or learning_rate=abc is refused with its name instead of failing inside SB3.
NUMERIC = {
    "n_envs": (1, 1024, True), "n_timesteps": (1, 1e10, True), "n_steps": (2, 1e7, True),
    "batch_size": (1, 1e7, True), "n_epochs": (1, 1000, True), "gamma": (0.0, 1.0, False),
    "gae_lambda": (0.0, 1.0, False), "learning_rate": (1e-9, 1.0, False), "clip_range": (1e-6, 10.0, False),
    "ent_coef": (0.0, 10.0, False), "vf_coef": (0.0, 10.0, False), "max_grad_norm": (1e-6, 1e6, False),
    "buffer_size": (1, 1e9, True), "learning_starts": (0, 1e9, True), "train_freq": (1, 1e6, True),
    "gradient_steps": (-1, 1e6, True), "tau": (0.0, 1.0, False), "eval_freq": (1, 1e10, True),
    "eval_roads": (1, 1e4, True),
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


def eval_roads(env, n: int) -> list[tuple[str, int]]:
    """Fixed evaluation roads for training: (class, seed) pairs cycling over the env's classes."""
    from .harness import TRAIN_SEED

    classes = list(env.unwrapped.road_classes)
    return [(classes[k % len(classes)], TRAIN_SEED + 500 + k) for k in range(n)]


class _Normalised:
    """A model being trained, behind ``predict`` with the training normaliser's current statistics."""

    def __init__(self, model, norm):
        self.model, self.norm = model, norm

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        if self.norm is not None:
            obs = self.norm.normalize_obs(obs)
        return self.model.predict(obs, state=state, episode_start=episode_start, deterministic=deterministic)


def evaluate_on_roads(model, norm, env, roads) -> dict:
    """Deterministic episodes of ``model`` on fixed roads: mean reward, power [W], RMS accel [m/s^2]."""
    from .harness import play

    ctrl = _Normalised(model, norm)
    recs = [play(env, ctrl, road_class, None, seed)[0] for road_class, seed in roads]
    rewards = [r.reward for r in recs]
    return {"mean_reward": float(np.mean(rewards)), "std_reward": float(np.std(rewards)),
            "mean_power_w": float(np.mean([r.mean_power_w for r in recs])),
            "rms_body_accel_mps2": float(np.mean([r.rms_body_accel_mps2 for r in recs]))}


def save_model(model, norm, path: Path) -> None:
    """``path``.zip and, with a normaliser, ``path``.vecnormalize.pkl (SB3's VecNormalize without its env)."""
    model.save(str(path))
    if norm is not None:
        with open(f"{path}.vecnormalize.pkl", "wb") as f:
            pickle.dump(norm, f)


def _callbacks(total, eval_env, roads, eval_freq, run_dir, progress):
    from stable_baselines3.common.callbacks import BaseCallback
    from tqdm.auto import tqdm

    class TrainingCallback(BaseCallback):
        """Progress bar, periodic evaluation on fixed roads keeping the best model, and episode logs."""

        def __init__(self):
            super().__init__()
            self.best = -math.inf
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
            return True

        def _evaluate(self):
            norm = self.model.get_vec_normalize_env()
            res = evaluate_on_roads(self.model, norm, eval_env, roads)
            res["timesteps"] = self.num_timesteps
            res["wall_s"] = time.time() - self.t0
            self.rows.append(res)
            for k in ("mean_reward", "mean_power_w", "rms_body_accel_mps2"):
                self.logger.record(f"eval/{k}", res[k])
            self.logger.dump(self.num_timesteps)
            if res["mean_reward"] > self.best:
                self.best = res["mean_reward"]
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
          hyperparams: dict | None = None, progress: bool = True, run_name: str | None = None) -> Path:
    """Train ``algo`` on ``env_id``; return the run directory (see the module docstring)."""
    import gymnasium as gym
    import torch
    import yaml
    from stable_baselines3 import PPO, SAC
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecNormalize

    import rhes_gym

    check_env_id(env_id)
    hp = load_hyperparams(algo, env_id)
    hp.update(hyperparams or {})
    check_hyperparams(hp)
    n_envs = int(n_envs if n_envs is not None else hp.get("n_envs", 1))
    timesteps = int(timesteps if timesteps is not None else hp.get("n_timesteps", 100_000))
    for name, v, lo in (("timesteps", timesteps, 1), ("n_envs", n_envs, 1), ("seed", seed, 0)):
        if v < lo:
            raise ValueError(f"{name} = {v!r} is outside its valid range [{lo}, inf)")
    env_kwargs = dict(env_kwargs or {})
    gym.make(env_id, **env_kwargs).close()  # bad env kwargs fail here, before anything is written
    run_dir = Path(log_dir) / (run_name or f"{env_id}_{algo}_s{seed}")

    torch.set_num_threads(1)  # small MLPs: threads cost more than they give; the cores run envs
    vec_cls = SubprocVecEnv if hp.get("vec_env") == "subproc" and n_envs > 1 else DummyVecEnv
    venv = make_vec_env(env_id, n_envs=n_envs, seed=seed, env_kwargs=env_kwargs, vec_env_cls=vec_cls)
    normalize = hp.get("normalize", False)
    if normalize:
        norm_kw = normalize if isinstance(normalize, dict) else {}
        venv = VecNormalize(venv, **{"norm_obs": True, "norm_reward": False, **norm_kw})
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
        model = cls(hp.get("policy", "MlpPolicy"), venv, seed=seed, device="cpu", verbose=0,
                    tensorboard_log=str(run_dir / "tb"), **algo_kwargs)
    except (AssertionError, TypeError, ValueError) as exc:  # SB3's own checks of its arguments
        venv.close()
        raise ValueError(f"stable-baselines3 refused the {algo.upper()} hyperparameters {algo_kwargs}: {exc}") from None
    run_dir.mkdir(parents=True, exist_ok=True)  # only now: bad hyperparameters have failed above

    eval_env = gym.make(env_id, **env_kwargs)
    roads = eval_roads(eval_env, int(hp.get("eval_roads", 8)))
    eval_freq = int(hp.get("eval_freq", max(timesteps // 10, 1)))
    config = {
        "env_id": env_id, "algo": algo, "seed": seed, "timesteps": timesteps, "n_envs": n_envs,
        "env_kwargs": env_kwargs, "hyperparams": hp, "eval_roads": [list(r) for r in roads],
        "eval_freq": eval_freq,
        "versions": {"rhes_gym": rhes_gym.__version__, "python": platform.python_version(),
                     "torch": str(torch.__version__), "stable_baselines3": _version("stable_baselines3")},
    }
    with open(run_dir / "config.yml", "w") as f:
        yaml.safe_dump(config, f, sort_keys=False)
    cb = _callbacks(timesteps, eval_env, roads, eval_freq, run_dir, progress)
    t0 = time.time()
    model.learn(total_timesteps=timesteps, callback=cb, tb_log_name=algo)
    save_model(model, model.get_vec_normalize_env(), run_dir / "final_model")
    config["wall_time_s"] = round(time.time() - t0, 1)
    config["best_eval_reward"] = cb.best
    with open(run_dir / "config.yml", "w") as f:
        yaml.safe_dump(config, f, sort_keys=False)
    venv.close()
    eval_env.close()
    return run_dir


def _version(module: str) -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(module.replace("_", "-"))
    except PackageNotFoundError:
        return "unknown"
