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


def env_page(env_id: str) -> str:
    """The Markdown page of ``env_id``."""
    from .env import parse_action_mode

    kwargs, max_steps = _registered(env_id)
    defaults = _defaults()
    value = {**defaults, **kwargs}
    inputs = parse_action_mode(value["action_mode"])
    names = L.observation_names(value["sensors"], inputs, (0.0, 0))
    sections = _docstring_sections()
    units = {f.name: f.unit for f in L.SENSOR_FIELDS}
    docs = {f.name: f.doc for f in L.SENSOR_FIELDS}
    lo, hi = value["load_range"]
    dt, length, warm = value["control_interval"], value["episode_length"], value["warmup_distance"]
    lines = [f"# {env_id}", "", SUMMARY[env_id], "",
             "| property | value |", "|---|---|",
             f"| Make | `gym.make(\"{env_id}\")`, `gym.make_vec(\"{env_id}\", num_envs=64)` (the batched engine) |",
             f"| Action space | `Box(-1.0, 1.0, ({len(inputs)},), float32)`: {', '.join(inputs)} |",
             f"| Observation space | `Box(-{L.OBS_CLIP:g}, {L.OBS_CLIP:g}, ({len(names)},), float32)` |",
             "| Registered settings | " + (", ".join(f"`{k}={v!r}`" for k, v in sorted(kwargs.items()))
                                          or "none: every argument at its default") + " |",
             f"| Episode | {length:g} m of road after a {warm:g} m warm-up, steps of {1e3 * dt:g} ms "
             f"({length / value['speed'] / dt:,.0f} steps at the default {value['speed']:g} m/s); "
             f"`max_episode_steps={max_steps}` is a safety cap only |",
             "", "## Description", "", _md(sections["Description"]), "",
             "## Action", "", f"`{value['action_mode']}`: one entry per input, in [-1, 1] (clipped outside it; NaN, "
             "inf and complex values are refused with a `ValueError`). The inputs it does not name are held at "
             f"their arguments (`load={value['load']:g}` ohm, `valve={value['valve']:g}`, "
             f"`bypass={value['bypass']:g}`).", "",
             "| index | input | maps to | unit |", "|---|---|---|---|"]
    acts = {f.name: f for f in L.ACTIONS}
    for k, name in enumerate(inputs):
        extra = f" ({lo:g}-{hi:g} ohm)" if name == "load" else ""
        lines.append(f"| {k} | {name} | {ACTION_MAP[name]}{extra} | {acts[name].unit} |")
    lines += ["", "## Observation", "",
              f"Each entry is a physical value over its scale (the value that maps to 1), clipped to "
              f"+-{L.OBS_CLIP:g}; `sensors=\"car\"` keeps what a car can measure ({', '.join(L.CAR_SENSORS)}), "
              "`preview`, `obs_noise` and `obs_delay` (below) add to it.", "",
              "| index | name | scale | unit | what |", "|---|---|---|---|---|"]
    for k, name in enumerate(names):
        if name in L.SENSOR_SCALE:
            scale = L.SENSOR_SCALE[name]
            shown = f"{scale / 1e5:g} bar" if units[name] == "Pa gauge" else f"{scale:g}"
            lines.append(f"| {k} | `{name}` | {shown} | {units[name]} | {docs[name]} |")
        elif name.startswith("last_"):
            lines.append(f"| {k} | `{name}` | 1 | - | the last action's {name[5:]} entry, as clipped |")
        else:
            lines.append(f"| {k} | `{name}` | {L.SPEED_SCALE:g} | m/s | driving speed |")
    weights = {"power": value["power_weight"], "comfort": value["comfort_weight"],
               "travel": value["travel_weight"], "end_stop": 1.0}
    lines += ["", "## Rewards", "",
              "`r = power_weight * power + comfort_weight * comfort + travel_weight * travel + end_stop` per step, "
              "each term in `info[\"rewards\"]`, so users can weigh them anew. `reward_mode=\"constrained\"` "
              "rewards power less a penalty on each step's ride beyond `comfort_limit`; it makes a policy timid "
              "(each 10 ms step is held to the limit, not the episode): a ride limit is better held with the cost "
              "below and an episode-level multiplier.", "",
              "| term | definition | magnitude | weight here |", "|---|---|---|---|"]
    for t in REWARD_TERMS:
        text, size = TERM_TEXT[t]
        w = f"{weights[t]:g}" if t != "end_stop" else f"penalty {value['end_stop_penalty']:g}"
        lines.append(f"| `{t}` | {text} | {size} | {w} |")
    lines += ["", "## Cost", "", _md(sections["Cost"]), "",
              "## Starting state", "", _md(sections["Starting State"]), "",
              "## Episode end", "", _md(sections["Episode End"]), "",
              "| code | `info[\"termination\"]` |", "|---|---|"]
    lines += [f"| {code} | {text} |" for code, text in sorted(L.TERMINATIONS.items())]
    lines += ["", "## Info", "",
              "Every step, in both the single and the batched env (there as arrays over the cars, with `_key` "
              "masks):", "", "| key | unit | what |", "|---|---|---|",
              "| `rewards` | - | the reward terms above (and `comfort_excess` in the constrained mode) |"]
    fields = {f.key: f for f in L.STEP_RESULTS if f.key}
    for key, _ in L.INFO_KEYS:
        lines.append(f"| `{key}` | {fields[key].unit} | {fields[key].doc} |")
    lines += ["| `road_class` | - | the class of the road where the car is (a mixed road's segment) |",
              "| `termination` | - | at a terminating step: what ended the episode (table above) |"]
    for key, _ in L.LEDGER_KEYS:
        lines.append(f"| `{key}` | {fields[key].unit} | at the episode's last step: {fields[key].doc[8:]} |")
    lines += ["", "At reset: `road_class`, `speed_mps`, `road_length_m`, and with `randomize` the drawn "
              "parameters under `randomized`.", "",
              "## Reset options", "", "`env.reset(seed=..., options={...})`; an unknown key is refused.", "",
              "| option | what |", "|---|---|"]
    from .env import RESET_OPTIONS

    lines += [f"| `{k}` | {RESET_TEXT[k]} |" for k in RESET_OPTIONS]
    lines += ["", "## Research features", "", _md(sections["Research features (each off by default)"]), "",
              "## Arguments", "", "Every argument is a keyword of `gym.make`; a value outside its range is refused "
              "with an error that names it.", "", "| argument | default | here |", "|---|---|---|"]
    for name, default in defaults.items():
        here = f"`{kwargs[name]!r}`" if name in kwargs else ""
        lines.append(f"| `{name}` | `{default!r}` | {here} |")
    lines += ["", _md(sections["Arguments"]), "", "## Version history", "", _md(sections["Version History"]), ""]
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
    from .env import parse_action_mode

    defaults = _defaults()
    lines = ["| id | action | observation | reward | episode | registered settings |", "|---|---|---|---|---|---|"]
    for env_id in IDS:
        kwargs, _ = _registered(env_id)
        v = {**defaults, **kwargs}
        inputs = parse_action_mode(v["action_mode"])
        n_obs = len(L.observation_names(v["sensors"], inputs, (0.0, 0)))
        reward = (f"power share + {v['comfort_weight']:g} x comfort" if v["power_weight"] == 1 else
                  f"{v['power_weight']:g} x power share + {v['comfort_weight']:g} x comfort")
        lines.append(f"| [`{env_id}`](docs/envs/{env_id}.md) | {' + '.join(inputs)} in [-1, 1] | {n_obs} entries | "
                     f"{reward} | {v['episode_length']:g} m at {v['speed']:g} m/s, {1e3 * v['control_interval']:g} ms "
                     f"steps | " + (", ".join(f"`{k}={val!r}`" for k, val in sorted(kwargs.items())) or "the paper's "
                                    "system (every default)") + " |")
    return "\n".join(lines)
