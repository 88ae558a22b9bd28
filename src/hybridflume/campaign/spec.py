"""The campaign file: a base case, what varies, and which results to collect.

A campaign file is TOML::

    case = "dike.toml"                   # the base case, relative to this file
    ensemble = "wavemaker.seed"          # the key the report averages over (default: a *.seed)

    [vary]                               # every combination of these (a product)
    "wavemaker.seed" = { range = [1, 9] }          # 1, 2, ..., 8 (Python's range)
    "numerics.dp" = [0.02, 0.03]
    "structures.dike.crest" = { linspace = [0.0, 0.1, 3] }

    [[vary_together]]                    # zipped: the i-th values go together
    "wavemaker.hm0" = [0.10, 0.12]
    "wavemaker.tp" = [2.0, 2.2]

    [analysis]                           # the options of `hybridflume analyse`
    start = 10.0

    [collect]                            # result name = its path in analysis/summary.json
    q = "overtopping.over.mean_q_l_per_s_per_m"

A key is a dotted path into the case: tables by name, arrays of tables by index or by the
`name` of their element (`structures.dike.crest`, `source_generation.0.alpha`). A member whose
case does not validate is kept with the validation message, so that the others still run.
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import re
import tomllib
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import Field, ValidationError, field_validator, model_validator

from ..case.schema import (
    Case,
    CaseError,
    _Strict,
    format_errors,
    read_case_file,
    validate_case,
)
from ..io.rundir import resolved_case_text

Value = Any  # what the case key takes: a number, a switch, a name, a list of points...
Values = list[Value] | dict[str, list[float]]


def _expand(key: str, values: Values) -> list:
    """A key's values: a list as given, {range = [start, stop(, step)]} (integers, stop
    excluded) or {linspace = [start, stop, num]} (stop included)."""
    if isinstance(values, list):
        if not values:
            raise ValueError(f"{key} = []: give at least one value")
        return values
    if set(values) == {"range"} and 2 <= len(values["range"]) <= 3 and all(
            float(v).is_integer() for v in values["range"]):
        out = list(range(*(int(v) for v in values["range"])))
        if not out:
            raise ValueError(f"{key} = {values}: the range is empty (stop must exceed start)")
        return out
    if set(values) == {"linspace"} and len(values["linspace"]) == 3 and \
            float(values["linspace"][2]).is_integer() and values["linspace"][2] >= 1:
        start, stop, num = values["linspace"]
        return [float(v) for v in np.linspace(start, stop, int(num))]
    raise ValueError(f"{key} = {values}: give a list of values, {{range = [start, stop]}} or "
                     "{linspace = [start, stop, num]}")


class Campaign(_Strict):
    """What a campaign file holds (see the module docstring)."""

    case: str = Field(description="the base case file, relative to the campaign file")
    ensemble: str | None = Field(None, description="the varied key the report averages over; "
                                 "default the varied key ending in '.seed'")
    vary: dict[str, Values] = Field(default_factory=dict,
                                    description="keys varied as a product of their values")
    vary_together: list[dict[str, Values]] = Field(
        default_factory=list, description="groups of keys whose i-th values go together")
    analysis: dict[str, float | str | list[str]] = Field(
        default_factory=dict, description="options of `hybridflume analyse`")
    collect: dict[str, str] = Field(default_factory=dict,
                                    description="result name = path in analysis/summary.json")

    @field_validator("collect")
    @classmethod
    def _result_names(cls, collect):
        for name, where in collect.items():
            if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", name):
                raise ValueError(f"collect: result name {name!r}: use letters, digits and _ "
                                 "(it names a column of the results table)")
            if not where or "" in where.split("."):
                raise ValueError(f"collect.{name} = {where!r}: give a dotted path in the "
                                 "analysis summary, e.g. 'elevation.wg1.spectral_hm0'")
        return collect

    @field_validator("analysis")
    @classmethod
    def _known_options(cls, options):
        known = {"start", "end", "reflection_gauges", "toe_gauge", "force_threshold"}
        unknown = sorted(set(options) - known)
        if unknown:
            raise ValueError(f"analysis.{unknown[0]}: no such option of analyse; the options "
                             f"are {', '.join(sorted(known))}")
        return options

    @model_validator(mode="after")
    def _factors(self):
        problems = []
        groups = [self.vary, *self.vary_together]
        for group in groups:
            for key, values in group.items():
                try:
                    _expand(key, values)
                except ValueError as err:
                    problems.append(str(err))
        for i, group in enumerate(self.vary_together):
            lengths = {key: len(_expand(key, v)) for key, v in group.items()}
            if len(set(lengths.values())) > 1:
                problems.append(f"vary_together[{i}]: its lists differ in length ({lengths}); "
                                "zipped values need one length")
        keys = [key for group in groups for key in group]
        twice = sorted({k for k in keys if keys.count(k) > 1})
        if twice:
            problems.append(f"{twice[0]} is varied twice; vary each key in one place")
        if self.ensemble is not None and self.ensemble not in keys:
            problems.append(f"ensemble = {self.ensemble!r} is not a varied key; name one of "
                            f"{keys}")
        if not problems:
            return self
        raise ValueError("\n".join(problems))

    def factors(self) -> list[dict[str, list]]:
        """Each factor of the product: one key of `vary`, or one zipped group."""
        return [{key: _expand(key, values)} for key, values in self.vary.items()] + [
            {key: _expand(key, values) for key, values in group.items()}
            for group in self.vary_together]

    def ensemble_key(self) -> str | None:
        if self.ensemble is not None:
            return self.ensemble
        seeds = [k for f in self.factors() for k in f if k.endswith(".seed")]
        return seeds[0] if len(seeds) == 1 else None


@dataclass
class Member:
    """One run of the campaign: its parameters, its case (None when invalid) and its key."""

    index: int
    parameters: dict[str, Value]
    case: Case | None
    error: str | None
    key: str  # stable name of its directory: a hash of the resolved case

    @property
    def label(self) -> str:
        return ", ".join(f"{k} = {v}" for k, v in self.parameters.items())


def set_dotted(data: dict, key: str, value) -> None:
    """data[a][b]... = value for the key 'a.b...', where an array of tables is indexed by
    position or by the `name` of its element."""
    parts = key.split(".")
    node = data
    for depth, part in enumerate(parts):
        where = ".".join(parts[:depth]) or "the case"
        if isinstance(node, list):
            names = [e.get("name") if isinstance(e, dict) else None for e in node]
            if part.isdigit() and int(part) < len(node):
                part = int(part)
            elif part in names:
                part = names.index(part)
            else:
                raise CaseError(f"{key}: {where} has no element {part!r} (indices 0-"
                                f"{len(node) - 1}, names {[n for n in names if n]})")
        elif not isinstance(node, dict):
            raise CaseError(f"{key}: {where} is a value, not a table")
        if depth == len(parts) - 1:
            node[part] = value
        else:
            node = node.setdefault(part, {}) if isinstance(node, dict) else node[part]


def _member_case(base: dict, parameters: dict) -> tuple[Case | None, str | None]:
    data = copy.deepcopy(base)
    for key, value in parameters.items():
        set_dotted(data, key, value)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the base case's check prints its warnings once
            return validate_case(data), None
    except CaseError as err:
        return None, str(err)


def _key(case: Case | None, parameters: dict) -> str:
    text = resolved_case_text(case) if case is not None else repr(sorted(parameters.items()))
    return hashlib.sha256(text.encode()).hexdigest()[:12]


def load_campaign(path: str | Path) -> tuple[Campaign, list[Member]]:
    """The campaign in the file and its members, in the order of the product (the first
    factor varies slowest). Raises CaseError naming the field for an invalid file."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise CaseError(f"campaign file {path} not found") from None
    except tomllib.TOMLDecodeError as err:
        raise CaseError(f"{path}: not valid TOML ({err}); fix the syntax there") from None
    try:
        campaign = Campaign.model_validate(data)
    except ValidationError as err:
        raise CaseError(format_errors(err, Campaign)) from None
    base_data = read_case_file((path.parent / campaign.case).resolve())
    validate_case(copy.deepcopy(base_data))  # an invalid base case stops the campaign, named
    for factor in campaign.factors():  # a key that fits no member stops it too
        for key, values in factor.items():
            set_dotted(copy.deepcopy(base_data), key, values[0])
    members = []
    for index, combination in enumerate(itertools.product(
            *[list(zip(*f.values(), strict=True)) for f in campaign.factors()])):
        parameters = {key: value for factor, values in zip(campaign.factors(), combination,
                                                           strict=True)
                      for key, value in zip(factor, values, strict=True)}
        case, error = _member_case(base_data, parameters)
        members.append(Member(index, parameters, case, error, _key(case, parameters)))
    keys = [m.key for m in members]
    for m in members:
        if keys.count(m.key) > 1:
            twin = next(o for o in members if o.key == m.key and o is not m)
            raise CaseError(f"members {twin.index} ({twin.label}) and {m.index} ({m.label}) are "
                            "the same case: the varied keys change nothing the run reads; vary "
                            "other keys or drop the values that repeat")
    return campaign, members
