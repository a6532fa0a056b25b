"""The environment pages of the documentation, generated from the code (as Gymnasium and MO-Gymnasium generate
theirs): each registered id's spaces, observation index table, reward terms, cost, info keys, termination codes,
reset options, arguments and version history, read from ``layout``, the id's registration and ``RHESEnv``'s
signature and docstring. Nothing here builds an env (no compile).

    python -m rhes_gym.manual docs/envs          # writes docs/envs/<id>.md for every id of this package

``tests/test_docs.py`` fails when a committed page differs from what this writes, so a page cannot fall behind
an observation name or a registered setting.
"""

from __future__ import annotations

import inspect
import re
import sys
from pathlib import Path
from typing import NamedTuple

from . import layout as L
from .rewards import REWARD_TERMS, TRAVEL_SCALE

IDS = ("RHES-v0", "RHESSemiActive-v0")
SUMMARY = {
    "RHES-v0": "The paper's system (Zheng & Gao 2019, Table 3, 20 bar pre-charge) with the electrical load as the "
               "action. The physics leaves the load little authority over the ride here (docs/CONTROL.md): "
               "a controller trades power against comfort, and a learned one finds about what the best fixed load "
               "finds.",
    "RHESSemiActive-v0": "A 3 bar pre-charge and a bypass valve from the motor line to the return (an extension "
                         "beyond the paper), load and bypass as the action, a reward that weights ride comfort: "
                         "the configuration where feedback has authority (docs/CONTROL.md), and the one the "
                         "results are about.",
}
ACTION_MAP = {
    "load": "`R_L = R_min (R_max / R_min)^((a + 1) / 2)`: a log scale over `load_range`",
    "valve": "opening `((a + 1) / 2)^opening_exponent` in [0, 1] (3 ms first-order lag)",
    "bypass": "opening `((a + 1) / 2)^opening_exponent` in [0, 1] (3 ms first-order lag)",
}
TERM_TEXT = {
    "power": ("`P / P_road`: regenerated power net of valve actuation over the road's input power",
              "below 1 on average (the road's input bounds the harvest); a few per cent for a good controller"),
    "comfort": ("`-(a_rms / a_passive)^2`: the step's mean squared body acceleration over the passive damper's",
                "-1 per step on average for the passive damper on the same road (by its definition)"),
    "travel": (f"`-(X / {100 * TRAVEL_SCALE:g} cm)^2`: suspension travel at the step's end", "about -0.1 to -1"),
    "end_stop": ("`-end_stop_penalty` on a hard end-stop impact (the episode then terminates)", "0, or the penalty"),
}
RESET_TEXT = {
    "road_class": "an ISO class `A`-`H` or `\"mixed\"` for this episode's road",
    "speed": "the speed [m/s] of this episode",
    "road": "a `rhes_gym.Road` to drive (a measured profile included)",
    "normalisers": "the reward's normaliser pair of a measured road: an ISO class, or "
                   "`{\"road_power_w\": P, \"passive_accel_mps2\": a}`",
}


def _docstring_sections() -> dict:
    """The sections of ``RHESEnv``'s docstring by heading, their text dedented and joined into paragraphs."""
    from .env import RHESEnv

    doc = inspect.getdoc(RHESEnv)
    out, name = {}, None
    for line in doc.splitlines():
        m = re.match(r"## (.+)", line)
        if m:
            name = m.group(1).strip()
            out[name] = []
        elif name:
            out[name].append(line)
    return {k: "\n".join(v).strip() for k, v in out.items()}


def _md(text: str) -> str:
    """A docstring's reST literals as Markdown code."""
    return text.replace("``", "`")


def _registered(env_id: str) -> tuple[dict, int | None]:
    import gymnasium as gym

    import rhes_gym  # noqa: F401  (registers the ids)

    spec = gym.spec(env_id)
    return dict(spec.kwargs), spec.max_episode_steps


def _defaults() -> dict:
    from .env import RHESEnv

    return {n: p.default for n, p in inspect.signature(RHESEnv.__init__).parameters.items() if n != "self"}


class _Id(NamedTuple):
    """An id's registration read for its pages: registered kwargs, its TimeLimit, every argument's value (the
    registered ones over the defaults), the action's inputs and the observation's names."""

    env_id: str
    kwargs: dict
    max_steps: int | None
    value: dict
    inputs: tuple
    names: list


def _settings(env_id: str) -> _Id:
    from .env import parse_action_mode

    kwargs, max_steps = _registered(env_id)
    value = {**_defaults(), **kwargs}
    inputs = parse_action_mode(value["action_mode"])
    return _Id(env_id, kwargs, max_steps, value, inputs, L.observation_names(value["sensors"], inputs, (0.0, 0)))


def _head(s: _Id) -> list[str]:
    v, dt, length = s.value, s.value["control_interval"], s.value["episode_length"]
    return [f"# {s.env_id}", "", SUMMARY[s.env_id], "",
            "| property | value |", "|---|---|",
            f"| Make | `gym.make(\"{s.env_id}\")`, `gym.make_vec(\"{s.env_id}\", num_envs=64)` (the batched engine) |",
            f"| Action space | `Box(-1.0, 1.0, ({len(s.inputs)},), float32)`: {', '.join(s.inputs)} |",
            f"| Observation space | `Box(-{L.OBS_CLIP:g}, {L.OBS_CLIP:g}, ({len(s.names)},), float32)` |",
            "| Registered settings | " + (", ".join(f"`{k}={x!r}`" for k, x in sorted(s.kwargs.items()))
                                         or "none: every argument at its default") + " |",
            f"| Episode | {length:g} m of road after a {v['warmup_distance']:g} m warm-up, steps of {1e3 * dt:g} ms "
            f"({length / v['speed'] / dt:,.0f} steps at the default {v['speed']:g} m/s); "
            f"`max_episode_steps={s.max_steps}` is a safety cap only |"]


def _action(s: _Id) -> list[str]:
    v = s.value
    lo, hi = v["load_range"]
    lines = ["## Action", "", f"`{v['action_mode']}`: one entry per input, in [-1, 1] (clipped outside it; NaN, "
             "inf and complex values are refused with a `ValueError`). The inputs it does not name are held at "
             f"their arguments (`load={v['load']:g}` ohm, `valve={v['valve']:g}`, `bypass={v['bypass']:g}`).", "",
             "| index | input | maps to | unit |", "|---|---|---|---|"]
    acts = {f.name: f for f in L.ACTIONS}
    for k, name in enumerate(s.inputs):
        extra = f" ({lo:g}-{hi:g} ohm)" if name == "load" else ""
        lines.append(f"| {k} | {name} | {ACTION_MAP[name]}{extra} | {acts[name].unit} |")
    return lines


def _observation(s: _Id) -> list[str]:
    fields = {f.name: f for f in L.SENSOR_FIELDS}
    lines = ["## Observation", "",
             f"Each entry is a physical value over its scale (the value that maps to 1), clipped to "
             f"+-{L.OBS_CLIP:g}; `sensors=\"car\"` keeps what a car can measure ({', '.join(L.CAR_SENSORS)}), "
             "`preview`, `obs_noise` and `obs_delay` (below) add to it.", "",
             "| index | name | scale | unit | what |", "|---|---|---|---|---|"]
    for k, name in enumerate(s.names):
        if name in L.SENSOR_SCALE:
            scale, unit = L.SENSOR_SCALE[name], fields[name].unit
            shown = f"{scale / 1e5:g} bar" if unit == "Pa gauge" else f"{scale:g}"
            lines.append(f"| {k} | `{name}` | {shown} | {unit} | {fields[name].doc} |")
        elif name.startswith("last_"):
            lines.append(f"| {k} | `{name}` | 1 | - | the last action's {name[5:]} entry, as clipped |")
        else:
            lines.append(f"| {k} | `{name}` | {L.SPEED_SCALE:g} | m/s | driving speed |")
    return lines


def _rewards(s: _Id) -> list[str]:
    v = s.value
    weights = {"power": f"{v['power_weight']:g}", "comfort": f"{v['comfort_weight']:g}",
               "travel": f"{v['travel_weight']:g}", "end_stop": f"penalty {v['end_stop_penalty']:g}"}
    lines = ["## Rewards", "",
             "`r = power_weight * power + comfort_weight * comfort + travel_weight * travel + end_stop` per step, "
             "each term in `info[\"rewards\"]`, so users can weigh them anew. `reward_mode=\"constrained\"` "
             "rewards power less a penalty on each step's ride beyond `comfort_limit`; it makes a policy timid "
             "(each 10 ms step is held to the limit, not the episode): a ride limit is better held with the cost "
             "below and an episode-level multiplier.", "",
             "| term | definition | magnitude | weight here |", "|---|---|---|---|"]
    lines += [f"| `{t}` | {TERM_TEXT[t][0]} | {TERM_TEXT[t][1]} | {weights[t]} |" for t in REWARD_TERMS]
    return lines


def _multi_objective(s: _Id) -> list[str]:
    from .multi_objective import OBJECTIVES

    v = s.value
    return ["## Multi-objective form", "",
            f"`mo-{s.env_id}` is this env with MO-Gymnasium's vector reward (`mo_gymnasium.make(\"mo-{s.env_id}\")`, "
            "the `[mo]` extra; `rhes_gym.multi_objective`): `reward_space` a `Box` of the objectives "
            f"{', '.join(f'`{o}`' for o in OBJECTIVES)}: the power term, minus the ride cost (`-info[\"cost\"]`) and "
            "the travel and end-stop penalty as this env weighs them. `LinearReward` at `env.unwrapped.reward_weights` "
            f"= ({v['power_weight']:g}, {v['comfort_weight']:g}, 1) gives back this env's reward on every step, an "
            "end-stop impact's too. Only the weighted reward has this form."]


def _info() -> list[str]:
    from .env import RESET_OPTIONS

    fields = {f.key: f for f in L.STEP_RESULTS if f.key}
    lines = ["## Info", "",
             "Every step, in both the single and the batched env (there as arrays over the cars, with `_key` "
             "masks):", "", "| key | unit | what |", "|---|---|---|",
             "| `rewards` | - | the reward terms above (and `comfort_excess` in the constrained mode) |"]
    lines += [f"| `{key}` | {fields[key].unit} | {fields[key].doc} |" for key, _ in L.INFO_KEYS]
    lines += ["| `road_class` | - | the class of the road where the car is (a mixed road's segment) |",
              "| `termination` | - | at a terminating step: what ended the episode (table above) |"]
    lines += [f"| `{key}` | {fields[key].unit} | at the episode's last step: {fields[key].doc[8:]} |"
              for key, _ in L.LEDGER_KEYS]
    lines += ["", "At reset: `road_class`, `speed_mps`, `road_length_m`, and with `randomize` the drawn "
              "parameters under `randomized`.", "",
              "## Reset options", "", "`env.reset(seed=..., options={...})`; an unknown key is refused.", "",
              "| option | what |", "|---|---|"]
    return lines + [f"| `{k}` | {RESET_TEXT[k]} |" for k in RESET_OPTIONS]


def _arguments(s: _Id) -> list[str]:
    lines = ["## Arguments", "", "Every argument is a keyword of `gym.make`; a value outside its range is refused "
             "with an error that names it.", "", "| argument | default | here |", "|---|---|---|"]
    for name, default in _defaults().items():
        here = f"`{s.kwargs[name]!r}`" if name in s.kwargs else ""
        lines.append(f"| `{name}` | `{default!r}` | {here} |")
    return lines


def env_page(env_id: str) -> str:
    """The Markdown page of ``env_id``: its table of properties, then Gymnasium's sections, each table from the
    code and each text from ``RHESEnv``'s docstring."""
    s, doc = _settings(env_id), _docstring_sections()
    lines = (_head(s) + ["", "## Description", "", _md(doc["Description"]), ""] + _action(s) + [""]
             + _observation(s) + [""] + _rewards(s)
             + ["", "## Cost", "", _md(doc["Cost"]), ""] + _multi_objective(s) + ["", "## Starting state", "", _md(doc["Starting State"]), "",
                "## Episode end", "", _md(doc["Episode End"]), "", "| code | `info[\"termination\"]` |", "|---|---|"]
             + [f"| {code} | {text} |" for code, text in sorted(L.TERMINATIONS.items())] + [""] + _info()
             + ["", "## Research features", "", _md(doc["Research features (each off by default)"]), ""]
             + _arguments(s)
             + ["", _md(doc["Arguments"]), "", "## Version history", "", _md(doc["Version History"]), ""])
    return "\n".join(lines)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python -m rhes_gym.manual OUT_DIR", file=sys.stderr)
        return 2
    out = Path(argv[0])
    out.mkdir(parents=True, exist_ok=True)
    for env_id in IDS:
        path = out / f"{env_id}.md"
        path.write_text(env_page(env_id))
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())


def ids_table() -> str:
    """The README's table of the ids: action, observation size, reward, episode and registered settings."""
    lines = ["| id | action | observation | reward | episode | registered settings |", "|---|---|---|---|---|---|"]
    for env_id in IDS:
        s = _settings(env_id)
        v = s.value
        reward = (f"power share + {v['comfort_weight']:g} x comfort" if v["power_weight"] == 1 else
                  f"{v['power_weight']:g} x power share + {v['comfort_weight']:g} x comfort")
        lines.append(f"| [`{env_id}`](docs/envs/{env_id}.md) | {' + '.join(s.inputs)} in [-1, 1] | {len(s.names)} "
                     f"entries | {reward} | {v['episode_length']:g} m at {v['speed']:g} m/s, "
                     f"{1e3 * v['control_interval']:g} ms steps | "
                     + (", ".join(f"`{k}={x!r}`" for k, x in sorted(s.kwargs.items()))
                        or "the paper's system (every default)") + " |")
    return "\n".join(lines)
