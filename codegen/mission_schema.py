"""Strict schema of a mission / vehicle TOML file (codegen/missions/*.toml).

The accepted keys are exactly those of codegen/missions/reference.toml. Unknown keys, wrong types,
wrong array lengths and out-of-range values are errors naming the full dotted key path.
"""

import difflib
import math
import re
import tomllib


class MissionError(Exception):
    """One or more schema violations; str() is one line per violation."""

    def __init__(self, messages):
        super().__init__("\n".join(messages))
        self.messages = list(messages)


# ---------------------------------------------------------------------------------------------
# Value kinds


def _describe(value):
    if isinstance(value, bool):
        return "boolean %s" % ("true" if value else "false")
    if isinstance(value, int):
        return "integer %d" % value
    if isinstance(value, float):
        return "float %r" % value
    if isinstance(value, str):
        return "string %s" % _quote(value)
    if isinstance(value, list):
        return "array of length %d" % len(value)
    if isinstance(value, dict):
        return "table"
    return type(value).__name__


def _quote(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


class Number:
    """A finite real number (TOML float or integer), with optional bounds."""

    def __init__(self, gt=None, ge=None, lt=None, le=None):
        self.gt, self.ge, self.lt, self.le = gt, ge, lt, le

    def check(self, path, value, errors):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            errors.append("key '%s' must be a number, got %s" % (path, _describe(value)))
            return None
        value = float(value)
        if not math.isfinite(value):
            errors.append("key '%s' must be finite, got %r" % (path, value))
            return None
        for bound, ok, text in (
            (self.gt, lambda v, b: v > b, ">"),
            (self.ge, lambda v, b: v >= b, ">="),
            (self.lt, lambda v, b: v < b, "<"),
            (self.le, lambda v, b: v <= b, "<="),
        ):
            if bound is not None and not ok(value, bound):
                errors.append("key '%s' must be %s %r, got %r" % (path, text, bound, value))
                return None
        return value


class Integer:
    """A TOML integer (not a float, not a boolean) with a lower bound."""

    def __init__(self, ge):
        self.ge = ge

    def check(self, path, value, errors):
        if isinstance(value, bool) or not isinstance(value, int):
            errors.append("key '%s' must be an integer, got %s" % (path, _describe(value)))
            return None
        if value < self.ge:
            errors.append("key '%s' must be >= %d, got %d" % (path, self.ge, value))
            return None
        return value


class Identifier:
    """A non-empty string of letters, digits, '_' and '-' (it becomes a C++ string literal)."""

    PATTERN = re.compile(r"^[A-Za-z0-9_-]{1,64}$")

    def check(self, path, value, errors):
        if not isinstance(value, str):
            errors.append("key '%s' must be a string, got %s" % (path, _describe(value)))
            return None
        if not self.PATTERN.match(value):
            errors.append(
                "key '%s' must be 1..64 characters of [A-Za-z0-9_-], got %s" % (path, _quote(value))
            )
            return None
        return value


class Vector:
    """A TOML array of exactly `length` numbers."""

    def __init__(self, length, element):
        self.length, self.element = length, element

    def check(self, path, value, errors):
        if not isinstance(value, list):
            errors.append(
                "key '%s' must be an array of %d numbers, got %s"
                % (path, self.length, _describe(value))
            )
            return None
        if len(value) != self.length:
            errors.append(
                "key '%s' must have exactly %d elements, got %d" % (path, self.length, len(value))
            )
            return None
        out = []
        for i, item in enumerate(value):
            checked = self.element.check("%s[%d]" % (path, i), item, errors)
            if checked is None:
                return None
            out.append(checked)
        return out


class Table:
    """A TOML table with a fixed set of keys; `optional` names the keys that may be absent."""

    def __init__(self, fields, optional=()):
        self.fields = fields
        self.optional = set(optional)

    def check(self, path, value, errors):
        if not isinstance(value, dict):
            errors.append("key '%s' must be a table, got %s" % (path, _describe(value)))
            return None
        out = {}
        for key in value:
            if key not in self.fields:
                full = "%s.%s" % (path, key) if path else key
                hint = difflib.get_close_matches(key, list(self.fields), n=1)
                errors.append(
                    "unknown key '%s'%s" % (full, " (did you mean '%s'?)" % hint[0] if hint else "")
                )
        for key, kind in self.fields.items():
            full = "%s.%s" % (path, key) if path else key
            if key not in value:
                if key not in self.optional:
                    errors.append("missing required key '%s'" % full)
                continue
            checked = kind.check(full, value[key], errors)
            if checked is not None:
                out[key] = checked
        return out


# ---------------------------------------------------------------------------------------------
# The schema

NONNEG = Number(ge=0.0)
POSITIVE = Number(gt=0.0)

FORMULATION_CONSTRAINT_KEYS = (
    "y_ref",
    "ground_floor",
    "alpha_max",
    "sink_rate_gain",
    "sink_rate_min",
    "glide_slope",
    "glide_offset",
    "lateral_speed_gain",
    "lateral_speed_min",
    "lateral_speed_onset",
    "braking_gain",
    "braking_min",
    "braking_upper_gain",
    "braking_upper_min",
    "braking_soft_l1",
    "braking_soft_l2",
    "soft_l1",
    "soft_l2",
    "thrust_floor",
    "input_rate_weight",
    "fuel_weight",
)

FORMULATION = Table(
    {
        "horizon": Integer(ge=1),  # N, compile-time
        "interval": POSITIVE,  # [s] h
        "substeps": Integer(ge=1),  # RK4 substeps per interval, compile-time
        "Q": Vector(6, NONNEG),
        "R": Vector(2, NONNEG),
        "Qf": Vector(6, NONNEG),
        "Rf": Vector(2, NONNEG),
        "y_ref": Number(),  # [m]
        "ground_floor": Number(),  # [m]
        "alpha_max": Number(gt=0.0, le=math.pi),  # [rad]
        "sink_rate_gain": NONNEG,  # [1/s]
        "sink_rate_min": NONNEG,  # [m/s]
        "glide_slope": NONNEG,  # [-]
        "glide_offset": NONNEG,  # [m]
        "lateral_speed_gain": NONNEG,  # [1/s]
        "lateral_speed_min": NONNEG,  # [m/s]
        "lateral_speed_onset": NONNEG,  # [s]
        "braking_gain": NONNEG,  # [1/s]
        "braking_min": NONNEG,  # [m/s]
        "braking_upper_gain": NONNEG,  # [1/s]
        "braking_upper_min": NONNEG,  # [m/s]
        "braking_soft_l1": NONNEG,
        "braking_soft_l2": NONNEG,
        "soft_l1": NONNEG,
        "soft_l2": NONNEG,
        "thrust_floor": NONNEG,  # [N]
        "input_rate_weight": Vector(2, NONNEG),  # [1/(N/s)^2, 1/(rad/s)^2]
        "fuel_weight": NONNEG,  # [1/(N s)]
    },
    optional=FORMULATION_CONSTRAINT_KEYS,
)

FORMULATION_NAMES = ("paper", "landing")

MISSION = Table(
    {
        "name": Identifier(),
        "vehicle": Table(
            {
                "mass": POSITIVE,  # [kg]
                "length": POSITIVE,  # [m]
                "width": NONNEG,  # [m]
                "gravity": POSITIVE,  # [m/s^2]
                "thrust_min": NONNEG,  # [N]
                "thrust_max": POSITIVE,  # [N]
                "nozzle_max": Number(gt=0.0, lt=math.pi / 2),  # [rad]
            }
        ),
        "initial": Table({"state": Vector(6, Number())}),
        "target": Table({"x": Number()}),
        "touchdown": Table(
            {
                "x_err": POSITIVE,  # [m]
                "vx": POSITIVE,  # [m/s]
                "vy": POSITIVE,  # [m/s]
                "alpha": POSITIVE,  # [rad]
                "alpha_rate": POSITIVE,  # [rad/s]
                "t_max": POSITIVE,  # [s]
            }
        ),
        "plant": Table({"mass": POSITIVE, "length": POSITIVE}, optional=("mass", "length")),
        "formulation": Table({name: FORMULATION for name in FORMULATION_NAMES}),
    },
    optional=("plant",),
)

DEFAULT_SOFT_WEIGHT = 1e3


def _formulation_defaults(form):
    """Fills the optional constraint keys: absent => disabled, y_ref = 0, soft weights 1e3."""
    out = dict(form)
    out["y_ref"] = form.get("y_ref", 0.0)
    out["ground_floor_enabled"] = "ground_floor" in form
    out["ground_floor"] = form.get("ground_floor", 0.0)
    out["alpha_bound_enabled"] = "alpha_max" in form
    out["alpha_max"] = form.get("alpha_max", 0.0)
    out["sink_rate_enabled"] = "sink_rate_gain" in form or "sink_rate_min" in form
    out["sink_rate_gain"] = form.get("sink_rate_gain", 0.0)
    out["sink_rate_min"] = form.get("sink_rate_min", 0.0)
    out["glide_slope"] = form.get("glide_slope", 0.0)
    out["glide_offset"] = form.get("glide_offset", 0.0)
    out["lateral_speed_gain"] = form.get("lateral_speed_gain", 0.0)
    out["lateral_speed_min"] = form.get("lateral_speed_min", 0.0)
    out["lateral_speed_onset"] = form.get("lateral_speed_onset", 0.0)
    out["braking_gain"] = form.get("braking_gain", 0.0)
    out["braking_min"] = form.get("braking_min", 0.0)
    out["braking_upper_gain"] = form.get("braking_upper_gain", 0.0)
    out["braking_upper_min"] = form.get("braking_upper_min", 0.0)
    out["soft_l1"] = form.get("soft_l1", DEFAULT_SOFT_WEIGHT)
    out["soft_l2"] = form.get("soft_l2", DEFAULT_SOFT_WEIGHT)
    out["thrust_floor"] = form.get("thrust_floor", 0.0)
    out["input_rate_weight"] = form.get("input_rate_weight", [0.0, 0.0])
    out["fuel_weight"] = form.get("fuel_weight", 0.0)
    out["braking_soft_l1"] = form.get("braking_soft_l1", out["soft_l1"])
    out["braking_soft_l2"] = form.get("braking_soft_l2", out["soft_l2"])
    return out


def parse_mission(label, data):
    """Validates raw TOML bytes; returns the mission as nested dicts with every default filled.

    `label` prefixes every error message (normally the path as the user gave it).
    Raises MissionError.
    """
    try:
        raw = tomllib.loads(data.decode("utf-8"))
    except UnicodeDecodeError as err:
        raise MissionError(["%s: not valid UTF-8 (%s)" % (label, err)]) from None
    except tomllib.TOMLDecodeError as err:
        raise MissionError(["%s: TOML syntax error: %s" % (label, err)]) from None

    errors = []
    mission = MISSION.check("", raw, errors)
    if not errors:
        vehicle = mission["vehicle"]
        if vehicle["thrust_max"] <= vehicle["thrust_min"]:
            errors.append(
                "key 'vehicle.thrust_max' must be > vehicle.thrust_min (%r), got %r"
                % (vehicle["thrust_min"], vehicle["thrust_max"])
            )
        for name, form in mission["formulation"].items():
            floor = form.get("thrust_floor", 0.0)
            if floor >= vehicle["thrust_max"]:
                errors.append(
                    "key 'formulation.%s.thrust_floor' must be < vehicle.thrust_max (%r), got %r"
                    % (name, vehicle["thrust_max"], floor)
                )
    if errors:
        raise MissionError(["%s: %s" % (label, e) for e in errors])

    plant = mission.get("plant", {})
    mission["plant"] = {
        "mass": plant.get("mass", mission["vehicle"]["mass"]),
        "length": plant.get("length", mission["vehicle"]["length"]),
    }
    mission["formulation"] = {
        name: _formulation_defaults(form) for name, form in mission["formulation"].items()
    }
    return mission
