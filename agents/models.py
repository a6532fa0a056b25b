"""Trained models on disk: which algorithm, which env and settings, which observation normaliser.

Runs and shipped models are laid out as rl-baselines3-zoo lays them out, so that ``rl_zoo3.enjoy`` plays them
and this project reads the zoo's own runs::

    <folder>/<algo>/<env_id>_<n>/
        <env_id>.zip                    the model (a run's final one; a shipped model's chosen one)
        best_model.zip                  a run's best on its periodic evaluation
        best_model.vecnormalize.pkl     its observation normaliser (train.py)
        <env_id>/vecnormalize.pkl       the observation normaliser of <env_id>.zip
        <env_id>/args.yml               algo, env, env_kwargs, seed (the zoo's run arguments)
        <env_id>/config.yml             the hyperparameters, as the zoo saves them
        <env_id>/run.yml                train.py's resolved run: versions, wall time, evaluation roads
        <env_id>/record.yml             a shipped model's recorded episode (tests/test_agents.py replays it)

The shipped controllers are ``agents/pretrained/<algo>/<env_id>_1/``. Nothing is guessed from file or folder
names: the algorithm comes from the policy class recorded in the zip itself.
"""

from __future__ import annotations

import functools
import json
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .controllers import ALGOS, ControllerSpec
from .policies import compose_actions

PRETRAINED = Path(__file__).resolve().parent / "pretrained"
# A policy's recorded episode replays bitwise only where torch picks the same CPU kernels: its matrix products are
# summed in another order on another instruction set (AVX2, AVX-512), the actions move by float32 ulps and the
# switching valves amplify that. Measured on 2026-12-17: the 50 shipped records, made on an earlier host whose CPU
# they did not name, replayed on an AMD EPYC (AVX2) at relative differences 2e-8 to 5.1e-3 (median 2.8e-6); the
# simulator itself replays bitwise there (a fixed setting's 20 held-out class C roads: the recorded mean power to
# the last digit).
CROSS_HOST_REL = 2e-2  # [-] the replay tolerance on a host the record was not made on (4 times that maximum)


def policy_host() -> str:
    """What decides how a policy's forward pass rounds on this machine: the architecture, torch's version and
    the CPU kernels it dispatches to (``torch.backends.cpu.get_cpu_capability``), e.g. ``x86_64 torch 2.13.0+cpu
    AVX2``. A record carries the host it was played on (``record.yml``'s ``host`` and ``replays``)."""
    import platform

    import torch

    return f"{platform.machine()} torch {torch.__version__} {torch.backends.cpu.get_cpu_capability()}"


def recorded_rewards(record: dict) -> dict:
    """A record's episode rewards by the host that played them (``None``: a record from before records named
    their host)."""
    return {record.get("host"): record["episode_reward"], **(record.get("replays") or {})}


def _read_yaml(path: Path) -> dict:
    """A YAML mapping. The zoo writes its args.yml and config.yml as python OrderedDicts; the safe loader here
    reads that one tag (as a plain dict) and refuses every other python tag."""
    import yaml

    class Loader(yaml.SafeLoader):
        pass

    def ordered(loader, node):
        return {k: v for k, v in loader.construct_sequence(node.value[0], deep=True)} if node.value else {}

    Loader.add_constructor("tag:yaml.org,2002:python/object/apply:collections.OrderedDict", ordered)
    with open(path) as f:
        return yaml.load(f, Loader=Loader) or {}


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
    """A model's files and what its run recorded: ``config`` is its ``args.yml`` with ``run.yml`` over it,
    ``hyperparams`` its ``config.yml`` (the zoo's; empty if there are none)."""

    zip: Path
    normaliser: Path | None
    config: dict = field(default_factory=dict)
    hyperparams: dict = field(default_factory=dict)

    @functools.cached_property
    def algo(self) -> str:
        """From the policy class the zip itself records (a SAC file renamed like a PPO one is still SAC)."""
        return algo_of_zip(self.zip)

    @property
    def env_id(self) -> str | None:
        return self.config.get("env")

    @property
    def env_kwargs(self) -> dict:
        return dict(self.config.get("env_kwargs") or {})

    @property
    def params_dir(self) -> Path | None:
        """The ``<env_id>/`` folder beside the zip (args, config, normaliser), if there is one."""
        found = _params_dir(self.zip)
        return found

    def spec(self, label: str | None = None, limit: float | None = None) -> ControllerSpec:
        """The model as a controller; ``limit``: the ride limit a limit-conditioned unit is asked (else ignored)."""
        return ControllerSpec.sb3(str(self.zip.resolve()), self.algo, label, limit if self.conditioned else None)

    @property
    def conditioned(self) -> bool:
        """Whether the model is a limit-conditioned unit (``agents.conditioned``: its limit an input; its wrapper
        takes ``limits``, as ``SB3Controller`` reads it)."""
        from .policies import env_wrappers

        return any("limits" in kw for _, kw in env_wrappers(self.hyperparams))


def _params_dir(zip_path: Path) -> Path | None:
    """``<dir>/<stem>/`` for ``<dir>/<stem>.zip`` (the zoo's), else the one subfolder of ``<dir>`` with an
    ``args.yml`` (``best_model.zip`` beside ``<env_id>/``)."""
    own = zip_path.with_suffix("")
    if (own / "args.yml").is_file():
        return own
    found = [d.parent for d in zip_path.parent.glob("*/args.yml")]
    return found[0] if len(found) == 1 else None


def model_files(path) -> ModelFiles:
    """The files of the model at ``path``: a .zip, or a run folder (its ``best_model.zip`` if it has one, else
    its ``<env_id>.zip``), with a clear error if it is missing or not a model."""
    p = Path(path)
    if p.is_dir():
        zips = [p / "best_model.zip"] if (p / "best_model.zip").is_file() else sorted(p.glob("*.zip"))
        if len(zips) != 1:
            raise FileNotFoundError(f"model path = {str(path)!r} is a folder without one model in it "
                                    f"(found {[z.name for z in zips]})")
        p = zips[0]
    if not p.is_file():
        raise FileNotFoundError(f"model path = {str(path)!r} does not exist")
    params = _params_dir(p)
    beside = Path(f"{p.with_suffix('')}.vecnormalize.pkl")
    if beside.is_file():
        norm = beside
    elif params is not None and params == p.with_suffix("") and (params / "vecnormalize.pkl").is_file():
        norm = params / "vecnormalize.pkl"
    else:
        norm = None
    config, hyperparams = {}, {}
    if params is not None:
        for name in ("args.yml", "run.yml"):
            if (params / name).is_file():
                config.update(_read_yaml(params / name))
        if (params / "config.yml").is_file():
            hyperparams = _read_yaml(params / "config.yml")
    return ModelFiles(p, norm, config, hyperparams)


def shipped_models(env_id: str, root: Path = PRETRAINED) -> list[ModelFiles]:
    """The shipped controllers of an env id: ``<root>/<algo>/<env_id>_<n>/<env_id>.zip``."""
    return [model_files(p) for algo in ALGOS for p in sorted(root.glob(f"{algo}/{env_id}_*/{env_id}.zip"))]


def check_model(path, env) -> ModelFiles:
    """The files of the model at ``path`` after loading it and comparing its spaces with ``env``'s (a gym env),
    so that a broken file or a model of another env fails at once with a clear error, not in a worker."""
    files = model_files(path)
    try:
        ctrl = SB3Controller(path, env=env)
    except Exception as exc:  # any file at all can be handed in: say what failed, whatever it was
        raise ValueError(f"model {str(path)!r} cannot be loaded by stable-baselines3 ({type(exc).__name__}: {exc})") from None
    n_obs = (env.observation_space.shape[0] + ctrl.extra_inputs,)  # a conditioned unit reads its limit too
    for what, mine, theirs in (("observation", ctrl.model.observation_space.shape, n_obs),
                               ("action", ctrl.model.action_space.shape, env.action_space.shape)):
        if mine != theirs:
            raise ValueError(f"model {str(path)!r} takes {what}s of shape {mine}, the env {env.spec.id if env.spec else ''} "
                             f"gives {theirs}: it was trained on another env or action mode")
    return files


class SB3Controller:
    """An SB3 model with its saved observation normaliser, behind the same ``predict`` as the baselines. A
    model trained inside an action wrapper (its ``config.yml``'s ``env_wrapper``, such as
    ``agents.residual.ResidualRule``) acts through it: ``env`` (the env it drives) is then needed. ``limit``:
    the ride limit a limit-conditioned unit (``agents.conditioned``) is asked; without it, its ``config.yml``'s."""

    family = "rl"

    def __init__(self, path, limit: float | None = None, env=None):
        from stable_baselines3 import PPO, SAC

        from .policies import env_wrappers

        files = model_files(path)
        self.files = files
        self._compose = []  # innermost first: the agent's action passes the outermost wrapper first
        self._augment = []  # observation entries a wrapper appends (a limit-conditioned unit's limit)
        self.extra_inputs = 0
        for cls, kwargs in env_wrappers(files.hyperparams):
            if not hasattr(cls, "controller"):
                raise ValueError(f"model {str(path)!r} was trained inside env_wrapper {cls.__name__}, which has no "
                                 "controller form for evaluation")
            if env is None:
                raise ValueError(f"model {str(path)!r} acts through {cls.__name__}: SB3Controller needs env=")
            if limit is not None and "limits" in kwargs:  # a limit-conditioned unit asked this limit
                kwargs = {**kwargs, "limit": float(limit)}
            form = cls.controller(getattr(env, "unwrapped", env), **kwargs)
            self._compose.append(form.compose)
            if hasattr(form, "augment"):
                self._augment.append(form.augment)
                self.extra_inputs += form.extra_inputs
        if limit is not None and not self._augment:
            raise ValueError(f"model {str(path)!r} is not limit-conditioned: it takes no limit= "
                             f"(it was given {limit!r})")
        self.model = {"ppo": PPO, "sac": SAC}[files.algo].load(str(files.zip), device="cpu")
        self._norm = None
        if files.normaliser is not None:  # SB3's VecNormalize as train.py saved it, without its env
            import pickle

            with open(files.normaliser, "rb") as f:
                self._norm = pickle.load(f)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = raw = np.asarray(observation, dtype=np.float32)
        for augment in self._augment:  # one observation or a batch
            obs = augment(obs)
        if self._norm is not None:
            obs = self._norm.normalize_obs(obs)
        action, state = self.model.predict(obs, state=state, episode_start=episode_start, deterministic=deterministic)
        return compose_actions(self._compose, raw, action), state


