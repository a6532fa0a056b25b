"""Trained models on disk: which algorithm, which env and settings, which observation normaliser.

A model is a stable-baselines3 ``.zip``. Beside it, ``train.py`` writes the observation normaliser
(``<stem>.vecnormalize.pkl``) and the run's ``config.yml`` (algo, env id and env kwargs). Nothing is guessed
from file or folder names: the algorithm comes from the config, or else from the policy class recorded in
the zip itself.
"""

from __future__ import annotations

import functools
import json
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .controllers import ALGOS, ControllerSpec

PRETRAINED = Path(__file__).resolve().parent / "pretrained"


def _read_yaml(path: Path) -> dict:
    import yaml

    with open(path) as f:
        return yaml.safe_load(f) or {}


def algo_of_zip(path: Path) -> str:
    """The algorithm of an SB3 zip, from the policy class its ``data`` member records."""
    try:
        with zipfile.ZipFile(path) as z:
            data = json.loads(z.read("data"))
    except (zipfile.BadZipFile, KeyError, json.JSONDecodeError, UnicodeDecodeError, OSError) as exc:
        raise ValueError(f"model {str(path)!r} is not a stable-baselines3 model file ({exc})") from None
    module = str((data.get("policy_class") or {}).get("__module__", ""))
    for algo in ALGOS:
        if f"stable_baselines3.{algo}." in module:
            return algo
    if module == "stable_baselines3.common.policies":  # ActorCriticPolicy: PPO's (A2C is not used here)
        return "ppo"
    raise ValueError(f"model {str(path)!r} has policy class {module!r}; this project trains PPO and SAC")


@dataclass(frozen=True)
class ModelFiles:
    """A model's files and what its run recorded: ``config`` is the run's config.yml (empty if none)."""

    zip: Path
    normaliser: Path | None
    config: dict = field(default_factory=dict)

    @functools.cached_property
    def algo(self) -> str:
        """From the policy class the zip itself records (a SAC file renamed like a PPO one is still SAC)."""
        return algo_of_zip(self.zip)

    @property
    def env_id(self) -> str | None:
        return self.config.get("env_id")

    @property
    def env_kwargs(self) -> dict:
        return dict(self.config.get("env_kwargs") or {})

    def spec(self, label: str | None = None) -> ControllerSpec:
        return ControllerSpec.sb3(str(self.zip.resolve()), self.algo, label)


def model_files(path) -> ModelFiles:
    """The files of the model at ``path`` (a .zip), with a clear error if it is missing or not a model."""
    p = Path(path)
    if not p.is_file():
        raise FileNotFoundError(f"model path = {str(path)!r} does not exist")
    stem = p.with_suffix("") if p.suffix == ".zip" else p
    norm = Path(f"{stem}.vecnormalize.pkl")
    cfg = p.parent / "config.yml"
    return ModelFiles(p, norm if norm.is_file() else None, _read_yaml(cfg) if cfg.is_file() else {})


def shipped_models(env_id: str, root: Path = PRETRAINED) -> list[ModelFiles]:
    """The shipped controllers of an env id: ``agents/pretrained/<env_id>/<algo>/model.zip``."""
    base = root / env_id
    return [model_files(p) for p in sorted(base.glob("*/model.zip"))] if base.exists() else []


def check_model(path, env) -> ModelFiles:
    """The files of the model at ``path`` after loading it and comparing its spaces with ``env``'s (a gym env),
    so that a broken file or a model of another env fails at once with a clear error, not in a worker."""
    files = model_files(path)
    try:
        ctrl = SB3Controller(path)
    except Exception as exc:  # any file at all can be handed in: say what failed, whatever it was
        raise ValueError(f"model {str(path)!r} cannot be loaded by stable-baselines3 ({type(exc).__name__}: {exc})") from None
    for what, mine, theirs in (("observation", ctrl.model.observation_space, env.observation_space),
                               ("action", ctrl.model.action_space, env.action_space)):
        if mine.shape != theirs.shape:
            raise ValueError(f"model {str(path)!r} takes {what}s of shape {mine.shape}, the env {env.spec.id if env.spec else ''} "
                             f"gives {theirs.shape}: it was trained on another env or action mode")
    return files


class SB3Controller:
    """An SB3 model with its saved observation normaliser, behind the same ``predict`` as the baselines."""

    family = "rl"

    def __init__(self, path):
        from stable_baselines3 import PPO, SAC

        files = model_files(path)
        self.files = files
        self.model = {"ppo": PPO, "sac": SAC}[files.algo].load(str(files.zip), device="cpu")
        self._norm = None
        if files.normaliser is not None:  # SB3's VecNormalize as train.py saved it, without its env
            import pickle

            with open(files.normaliser, "rb") as f:
                self._norm = pickle.load(f)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.asarray(observation, dtype=np.float32)
        if self._norm is not None:
            obs = self._norm.normalize_obs(obs)
        return self.model.predict(obs, state=state, episode_start=episode_start, deterministic=deterministic)


