"""Studies at scale: a task grid × a population, run locally on threads or on a Dask cluster, written
incrementally so that an interrupted study resumes where it stopped.

A study is declared in Python (:class:`Study`) or in a TOML file (:func:`load`)::

    [study]
    kind = "posture"            # or "reach"
    seed = 0                    # the population's draws and the posture multistart
    starts = 20                 # posture: multistart starts per task (default: adaptive, the global answer)
    outputs = ["angles", "moments"]   # optional column groups (default: all)

    [tasks]                     # every combination of the axes' values
    hand_height = [0.5, 1.0, 1.5]       # m (posture)
    load = [50.0]                       # N per hand (posture)
    load_direction_deg = [0, 90, 180]   # the load's direction, counter-clockwise from forward (posture)

    [population]
    table = "deleva"            # de Leva by sex, or a table name
    n = 5                       # per sex, drawn with the study's seed
    [population.male]
    stature = {mean = 1.756, sd = 0.067}    # m
    mass = {mean = 78.5, sd = 11.0}         # kg
    correlation = 0.5                       # stature-mass, optional

or explicit subjects: ``[[population.subjects]]`` tables with ``id``, ``sex``, ``stature`` (m), ``mass``
(kg), or real ones: ``sample = "ansur2"`` with ``n`` per sex (``sexes = ["male", "female"]``), drawn
without replacement from the ANSUR II survey's subjects (their stature and mass). Reach tasks:
``distance`` (m from the hip joint, horizontal) or ``distance_arm`` (× arm length), ``height`` (m above
the hip joint) and ``azimuth_deg`` (from straight ahead toward the reaching side).

:func:`run` (and ``manikin study run config.toml``) returns a pandas DataFrame, one row per subject × task,
and writes it as it goes to an output directory (Parquet parts, CSV where pyarrow is absent): a run that is
interrupted and started again computes only what is missing. ``scheduler="dask"`` runs the same chunks on a
``dask.distributed`` cluster with the same results, bit for bit.
"""

from __future__ import annotations

import contextvars
import dataclasses
import functools
import itertools
import math
import os
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

import numpy as np

from . import _core, anthropometry
from . import ergonomics as me
from . import posture as mp
from . import reach as mr
from ._validation import choice, integer
from .ergonomics import NIOSH_ACTION_LIMIT
from .plot import _pyplot
from .plot import posture as draw
from .posture.predict import _prepare

__all__ = [
    "ConfigError", "ConfigTypeError", "OutputError", "Population", "SURVEYS", "Study", "Subject", "assessment_summary",
    "distribution", "heatmap", "load", "postures", "run",
]

_POSTURE_AXES = {"hand_height", "load", "load_direction_deg", "hand_distance"}
_REACH_AXES = {"distance", "distance_arm", "height", "azimuth_deg"}
_OUTPUTS = {"posture": ("angles", "moments", "balance", "points", "assessment", "solver"),
            "reach": ("angles", "points", "trunk", "path", "solver")}
_DEFAULT_OUTPUTS = {"posture": ("angles", "moments", "balance", "assessment", "solver"),
                    "reach": ("angles", "points", "trunk", "solver")}
_STUDY_KEYS = {"kind", "seed", "starts", "outputs", "chunk_size", "name", "hand", "trunk", "steps", "max_rows"}
# Options a study sets itself, with the reason.
_STUDY_OWNS = {"seed": "use the study's seed", "threads": "pass threads to run()", "body": "bodies come from "
               "the population", "target": "targets come from the task grid", "warm_start": "chunks are solved "
               "independently", "assessment": "each subject is assessed as one of their sex"}
# Limits (documented in docs/reliability.md): a study file's size, a chunk's tasks, the default rows.
_MAX_CONFIG_BYTES = 1 << 20
_MAX_CHUNK = 100_000
_DEFAULT_MAX_ROWS = 10_000_000
# A subject's stature (m) and mass (kg) must lie here: wide enough for any adult, narrow enough to catch a
# value in the wrong unit (mm, g) before any work.
_PLAUSIBLE = {"stature": (0.5, 3.0), "mass": (10.0, 500.0)}
_POP_KEYS = {"table", "n", "subjects", "male", "female", "sample", "sexes"}
_SEX_KEYS = {"stature", "mass", "correlation"}


# The TOML text and path a Study is being built from (for line numbers in its errors), set by load().
_CONFIG = contextvars.ContextVar("manikin_study_config", default=None)


class ConfigError(ValueError):
    """A malformed study: the message names the key and, for a file, its line."""


class ConfigTypeError(ConfigError, TypeError):
    """A study key of the wrong type (a ConfigError, and a TypeError as for every wrong type in manikin)."""


@dataclass(frozen=True)
class Subject:
    """One worker: ``stature`` m, ``mass`` kg, ``sex`` ("male"/"female"), and the table to scale."""

    id: str
    sex: str
    stature: float
    mass: float
    table: str


@dataclass(frozen=True)
class Population:
    """Explicit ``subjects``, or ``n`` per sex drawn from ``distributions``: sex → {"stature": (mean, sd),
    "mass": (mean, sd), "correlation": ρ} (m, kg), normal, draws beyond 3 SD redrawn, or ``n`` per sex of
    ``sexes`` drawn without replacement from the real subjects of a survey (``sample="ansur2"``: ANSUR II,
    Gordon et al. 2014, their measured stature and mass). ``table``: "deleva" (de Leva's table of the
    subject's sex) or a table name."""

    subjects: tuple = ()
    n: int = 0
    distributions: Mapping = field(default_factory=dict)
    table: str = "deleva"
    sample: str = ""
    sexes: tuple = ("male", "female")

    def draw(self, seed: int) -> list:
        """The subjects (explicit ones as given; sampled ones reproducible for a seed)."""
        if self.subjects:
            return list(self.subjects)
        rng = np.random.default_rng(seed)
        out = []
        if self.sample:
            survey = _survey_subjects(self.sample)
            for sex in sorted(self.sexes):
                rows = survey[survey.sex == sex]
                picked = np.sort(rng.choice(len(rows), size=self.n, replace=False))
                table = f"deleva_{sex}" if self.table == "deleva" else self.table
                out += [Subject(f"{self.sample}-{r.subject_id}", sex, float(r.stature), float(r.mass), table)
                        for r in rows.iloc[picked].itertuples()]
            return out
        for sex in sorted(self.distributions):
            d = self.distributions[sex]
            (ms, ss), (mm, sm) = d["stature"], d["mass"]
            rho = float(d.get("correlation", 0.0))
            rows = []
            while len(rows) < self.n:
                # Correlated normals from two standard ones (no matrix factorisation: the same bits on
                # every platform for a seed).
                z0, z1 = rng.standard_normal(2)
                s, m = ms + ss * z0, mm + sm * (rho * z0 + math.sqrt(1 - rho * rho) * z1)
                if abs(s - ms) <= 3 * ss and abs(m - mm) <= 3 * sm and s > 0 and m > 0:
                    rows.append((s, m))
            table = f"deleva_{sex}" if self.table == "deleva" else self.table
            out += [Subject(f"{sex}-{i:03d}", sex, float(s), float(m), table) for i, (s, m) in enumerate(rows)]
        return out


#: The surveys whose subjects a population can sample: name → the package's table (subject_id, sex, stature m,
#: mass kg, age; scripts/derive_ansur2_subjects.py).
SURVEYS = {"ansur2": "ansur2_subjects.csv"}


@functools.cache
def _survey_subjects(name: str):
    from importlib import resources

    import pandas as pd

    with (resources.files("manikin") / "data" / "population" / SURVEYS[name]).open("r", encoding="utf-8") as f:
        return pd.read_csv(f, dtype={"subject_id": str})


@dataclass(frozen=True)
class Study:
    """A task grid (axis → values; every combination) over a population. ``kind``: "posture" or "reach";
    ``options``: keyword arguments for :func:`manikin.posture.predict` (e.g. ``starts``) or
    :func:`manikin.reach.predict` (``hand``, ``trunk``, ``steps``, ...; all honoured, unknown ones refused;
    ``seed`` and ``threads`` are the study's; without ``constraints`` each posture subject is predicted with
    their sex's body volume and ranges of motion, and always assessed as one of their sex); ``outputs``:
    column groups. ``max_rows``: the most subject ×
    task rows the study may have (10⁷ by default; raise it for a larger study). Everything is validated
    when the study is made, every task as :class:`manikin.posture.Task` does, before any work."""

    kind: str
    tasks: Mapping
    population: Population
    seed: int = 0
    options: Mapping = field(default_factory=dict)
    outputs: Optional[Sequence[str]] = None
    chunk_size: int = 64
    name: str = "study"
    max_rows: int = _DEFAULT_MAX_ROWS

    def __post_init__(self):
        _validate(self, _CONFIG.get() or {})

    def task_table(self):
        """The task grid as a DataFrame, one row per task (``task`` index first)."""
        import pandas as pd

        axes = list(self.tasks)
        rows = list(itertools.product(*(self.tasks[a] for a in axes)))
        df = pd.DataFrame(rows, columns=axes)
        df.insert(0, "task", np.arange(len(df)))
        return df


# ---- configuration ---------------------------------------------------------------------------------------
def _line(text: Optional[str], key: str, section: Optional[str] = None) -> str:
    """' (line N)' of ``key`` in the TOML text (in ``section`` when given), or ''."""
    if not text:
        return ""
    lines = text.splitlines()
    current = None
    for i, raw in enumerate(lines, 1):
        s = raw.strip()
        m = re.match(r"^\[\[?\s*([^\]]+?)\s*\]\]?", s)
        if m:
            current = m.group(1)
            if section is None and current.split(".")[-1] == key:
                return f" (line {i})"
            continue
        if re.match(rf"^{re.escape(key)}\s*=", s) and (section is None or current == section):
            return f" (line {i})"
    return ""


def _fail(msg, text, key, section=None, path=None, error=ConfigError):
    where = f"{path}{_line(text, key, section)}: " if path else ""
    raise error(f"{where}{msg}")


def _real(value, label, text, section, path, positive=False, line_key=None):
    key = line_key or label.split(".")[-1]  # the key as written on its line
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        _fail(f"{label} must be a number, not {type(value).__name__} ({value!r})", text, key, section, path,
              ConfigTypeError)
    try:
        v = float(value)
    except OverflowError:
        v = math.inf
    if not math.isfinite(v) or (positive and v <= 0):
        _fail(f"{label} is {value!r}; it must be {'> 0' if positive else 'finite'}", text, key, section, path)
    return v


def _int(value, label, lo, hi, text, section, path, line_key=None):
    key = line_key or label.split(".")[-1]
    if isinstance(value, bool) or not isinstance(value, int):
        _fail(f"{label} is {value!r}; expected an integer in [{lo}, {hi}]", text, key, section, path, ConfigTypeError)
    if not lo <= value <= hi:
        shown = repr(value) if not isinstance(value, int) or abs(value) < 10**30 else "a huge integer"
        _fail(f"{label} is {shown}; expected an integer in [{lo}, {hi}]", text, key, section, path)
    return value


def _text(value, label, text, section, path, line_key=None):
    if not isinstance(value, str):
        _fail(f"{label} must be a string, not {type(value).__name__} ({value!r})", text,
              line_key or label.split(".")[-1], section, path, ConfigTypeError)
    return value


def _subject_count(pop) -> int:
    if pop.subjects:
        return len(pop.subjects)
    return pop.n * (len(pop.sexes) if pop.sample else len(pop.distributions))


def _validate(study: Study, ctx):
    """Every check a study needs, before any work: types, sizes, the tasks as the public API checks them
    and the options of :func:`manikin.posture.predict` / :func:`manikin.reach.predict`."""
    text, path = ctx.get("text"), ctx.get("path")
    kind = _text(study.kind, "kind", text, "study", path)
    if kind not in _OUTPUTS:
        _fail(f"kind is {kind!r}; expected 'posture' or 'reach'", text, "kind", "study", path)
    _text(study.name, "name", text, "study", path)
    max_rows = _int(study.max_rows, "max_rows", 1, 2**40, text, "study", path)
    allowed = _POSTURE_AXES if kind == "posture" else _REACH_AXES
    if not isinstance(study.tasks, Mapping):
        _fail(f"tasks must be a mapping of axis to values, not {type(study.tasks).__name__}", text, "tasks", None,
              path, ConfigTypeError)
    if not study.tasks:
        _fail("tasks is empty; give at least one axis with values", text, "tasks", None, path)
    size = 1
    for axis, values in study.tasks.items():
        if not isinstance(axis, str) or axis not in allowed:
            _fail(f"tasks has the unknown axis {axis!r}; a {kind} study takes {sorted(allowed)}", text, str(axis),
                  "tasks", path)
        if not isinstance(values, (list, tuple)) or len(values) == 0:
            _fail(f"tasks.{axis} must be a non-empty list of values", text, axis, "tasks", path)
        size *= len(values)
        if size > max_rows:
            _fail(f"the task grid has more than {max_rows} tasks (max_rows; raise it to run a larger study)", text,
                  axis, "tasks", path)
        for v in values:
            _real(v, f"tasks.{axis}", text, "tasks", path)
    if kind == "posture" and "hand_height" not in study.tasks:
        _fail("a posture study needs tasks.hand_height", text, "tasks", None, path)
    if kind == "reach":
        if ("distance" in study.tasks) == ("distance_arm" in study.tasks):
            _fail("a reach study needs exactly one of tasks.distance and tasks.distance_arm", text, "tasks", None,
                  path)
        if "height" not in study.tasks:
            _fail("a reach study needs tasks.height (m above the hip joint)", text, "tasks", None, path)
    _int(study.seed, "seed", 0, 2**63 - 1, text, "study", path)
    _int(study.chunk_size, "chunk_size", 1, _MAX_CHUNK, text, "study", path)
    if study.outputs is not None:
        if not isinstance(study.outputs, (list, tuple)):
            _fail(f"outputs must be a list of names, not {type(study.outputs).__name__}", text, "outputs", "study",
                  path, ConfigTypeError)
        for o in study.outputs:
            if not isinstance(o, str) or o not in _OUTPUTS[kind]:
                _fail(f"outputs has {o!r}; a {kind} study offers {list(_OUTPUTS[kind])}", text, "outputs", "study",
                      path)
    pop = study.population
    if not isinstance(pop, Population):
        raise ConfigTypeError(f"population must be a manikin.study.Population, not {type(pop).__name__}")
    _text(pop.table, "population.table", text, "population", path, line_key="table")
    if pop.table != "deleva":
        if pop.table not in anthropometry.names():
            _fail(f"population.table is {pop.table!r}; expected 'deleva' or one of {anthropometry.names()}", text,
                  "table", "population", path)
    _int(pop.n, "population.n", 0, max_rows, text, "population", path, line_key="n")
    if not isinstance(pop.subjects, (list, tuple)) or not isinstance(pop.distributions, Mapping):
        raise ConfigTypeError("population.subjects must be a sequence and population.distributions a mapping")
    if pop.sample:
        if pop.sample not in SURVEYS:
            _fail(f"population.sample is {pop.sample!r}; expected one of {sorted(SURVEYS)}", text, "sample", "population",
                  path)
        if pop.subjects or pop.distributions:
            _fail("population.sample draws the survey's subjects: give it without subjects or distributions", text,
                  "sample", "population", path)
        if (not isinstance(pop.sexes, (list, tuple)) or not pop.sexes or len(set(pop.sexes)) != len(pop.sexes)
                or not set(pop.sexes) <= {"male", "female"}):
            _fail(f"population.sexes is {pop.sexes!r}; expected a list of 'male' and/or 'female'", text, "sexes",
                  "population", path)
        survey = _survey_subjects(pop.sample)
        for sex in pop.sexes:
            available = int((survey.sex == sex).sum())
            if not 1 <= pop.n <= available:
                _fail(f"population.n is {pop.n}; the {pop.sample} survey has {available} {sex} subjects (draw 1 to "
                      f"{available})", text, "n", "population", path)
    elif not pop.subjects and (pop.n < 1 or not pop.distributions):
        _fail("the population is empty: give subjects, n >= 1 and a distribution per sex, or a sample", text,
              "population", None, path)
    ids = set()
    for s in pop.subjects:
        if not isinstance(s, Subject):
            raise ConfigTypeError(f"population.subjects holds {type(s).__name__}; expected manikin.study.Subject")
        if not isinstance(s.id, str) or not s.id or s.id in ids:
            _fail(f"subject id {s.id!r} must be a non-empty string, unique in the study", text, "id", None, path)
        ids.add(s.id)
        if s.sex not in ("male", "female"):
            _fail(f"subject {s.id!r} has sex {s.sex!r}; expected 'male' or 'female'", text, "sex", None, path)
        for key in ("stature", "mass"):
            v = getattr(s, key)
            lo, hi = _PLAUSIBLE[key]
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not (lo <= v <= hi):
                _fail(f"subject {s.id!r} has {key} {v!r}; it must be a number in [{lo}, {hi}] "
                      f"({'m' if key == 'stature' else 'kg'})", text, key, None, path)
        _text(s.table, f"subject {s.id!r} table", text, None, path, line_key="table")
    for sex, d in pop.distributions.items():
        section = f"population.{sex}"
        if sex not in ("male", "female"):
            _fail(f"population has the unknown sex {sex!r}; expected 'male' or 'female'", text, str(sex), None, path)
        if not isinstance(d, Mapping):
            _fail(f"{section} must be a table, not {type(d).__name__}", text, sex, None, path)
        for key in ("stature", "mass"):
            if key not in d:
                _fail(f"{section}.{key} is missing", text, sex, None, path)
            if not isinstance(d[key], (list, tuple)) or len(d[key]) != 2:
                _fail(f"{section}.{key} must be (mean, sd)", text, key, section, path)
            mean, sd = d[key]
            mean = _real(mean, f"{section}.{key}.mean", text, section, path, positive=True, line_key=key)
            sd = _real(sd, f"{section}.{key}.sd", text, section, path, line_key=key)
            lo, hi = _PLAUSIBLE[key]
            if not lo <= mean <= hi:
                _fail(f"{section}.{key}.mean is {mean}; it must be in [{lo}, {hi}] ({'m' if key == 'stature' else 'kg'})",
                      text, key, section, path)
            # Draws are truncated at 3 SD: with sd <= mean / 3 every draw is positive.
            if not 0 <= sd <= mean / 3:
                _fail(f"{section}.{key}.sd is {sd}; it must be in [0, mean / 3] (draws are truncated at 3 SD)", text,
                      key, section, path)
        rho = _real(d.get("correlation", 0.0), f"{section}.correlation", text, section, path)
        if not -1 < rho < 1:
            _fail(f"{section}.correlation is {rho}; it must be in (-1, 1)", text, "correlation", section, path)
    rows = _subject_count(pop) * size
    if rows > max_rows:
        _fail(f"the study has {rows} rows (subjects × tasks); at most max_rows = {max_rows} (raise it to run a "
              "larger study)", text, "population", None, path)
    _check_tasks(study, text, path)
    _check_options(study, text, path)


def _check_options(study, text, path):
    """The options are keyword arguments of the public predict function (all honoured), less those the
    study sets itself."""
    import inspect

    if not isinstance(study.options, Mapping):
        _fail(f"options must be a mapping, not {type(study.options).__name__}", text, "options", None, path,
              ConfigTypeError)
    for key in study.options:
        if key in _STUDY_OWNS:
            _fail(f"options.{key} is set by the study itself ({_STUDY_OWNS[key]})", text, str(key), None, path)
    if study.kind == "posture":
        allowed = set(inspect.signature(_prepare).parameters) - {"body"}  # the study's subjects are the bodies
        unknown = sorted(str(k) for k in study.options if k not in allowed)
        if unknown:
            _fail(f"options has the unknown keys {unknown}; a posture study takes {sorted(allowed)}", text,
                  unknown[0], None, path)
        try:  # the Python edge's checks, then the native problem's on the first task of the grid

            body = mp.WorkerBody.from_anthropometry()
            options, _, _ = _prepare(body=body, **_posture_options(study))
            first = next(study.task_table().itertuples())
            _core.PostureProblem(body._native(), _posture_task(first)._native(), options)
        except (ValueError, TypeError) as exc:
            _fail(f"options: {exc}", text, "options", None, path)
    else:
        allowed = set(inspect.signature(mr.predict).parameters) - {"body", "target", "threads"}
        unknown = sorted(str(k) for k in study.options if k not in allowed)
        if unknown:
            _fail(f"options has the unknown keys {unknown}; a reach study takes {sorted(allowed)}", text,
                  unknown[0], None, path)
        try:  # one reach of the default body checks every value as the public API does
            mr.predict(mr.ReachBody.from_anthropometry(), (0.2, 0.5, 0.3), **study.options)
        except (ValueError, TypeError) as exc:
            _fail(f"options: {exc}", text, "options", None, path)


def _posture_options(study):
    return {**study.options, "seed": study.seed}


def _posture_task(row):
    """A grid row as a public :class:`manikin.posture.Task` (its validation included)."""

    f = float(getattr(row, "load", 0.0))
    a = math.radians(float(getattr(row, "load_direction_deg", 0.0)))
    hd = getattr(row, "hand_distance", None)
    hd = None if hd is None or (isinstance(hd, float) and math.isnan(hd)) else float(hd)
    return mp.Task(float(row.hand_height), (f * math.cos(a), f * math.sin(a)), hand_distance=hd)


def _check_tasks(study, text, path):
    if study.kind != "posture":
        return
    for row in study.task_table().itertuples():
        try:
            _posture_task(row)
        except (ValueError, TypeError) as exc:
            _fail(f"task {row.task} of the grid: {exc}", text, "tasks", None, path)


def _check_bodies(study, subjects):
    """Every subject's body is built once before any work, so that a table that cannot be scaled to a
    subject is a ConfigError naming the subject, not a failure midway."""

    for s in subjects:
        try:
            if study.kind == "posture":
                mp.WorkerBody.from_anthropometry(s.table, mass=s.mass, stature=s.stature, foot="scaled")._native()
            else:
                mr.ReachBody.from_anthropometry(s.table, stature=s.stature)._native(study.options.get("trunk",
                                                                                                   "two-segment"))
        except (ValueError, TypeError) as exc:
            raise ConfigError(f"subject {s.id!r} ({s.table}, {s.stature} m, {s.mass} kg): {exc}") from None


def _read_config(path: Path) -> str:
    """The text of a TOML file: a regular file of at most 1 MiB, UTF-8 (a byte-order mark allowed)."""
    import stat

    try:
        st = path.stat()
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read the study file ({exc.strerror})") from None
    if not stat.S_ISREG(st.st_mode):
        raise ConfigError(f"{path}: not a regular file")
    with open(path, "rb") as fh:
        data = fh.read(_MAX_CONFIG_BYTES + 1)
    if len(data) > _MAX_CONFIG_BYTES:
        raise ConfigError(f"{path}: larger than {_MAX_CONFIG_BYTES} bytes; a study file is a few lines")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ConfigError(f"{path}: not UTF-8 text ({exc.reason} at byte {exc.start})") from None


def load(path) -> Study:
    """A :class:`Study` from a TOML file. Every error names the key and the file's line, before any work."""
    try:
        import tomllib
    except ImportError:  # Python < 3.11
        import tomli as tomllib
    path = Path(path)
    text = _read_config(path)
    try:
        cfg = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{path}: not valid TOML: {exc}") from None
    for key in cfg:
        if key not in ("study", "tasks", "population", "options"):
            _fail(f"unknown section [{key}]; expected [study], [tasks], [population] and [options]", text, key, None,
                  path)
    for key in ("study", "tasks", "population", "options"):
        if key in cfg and not isinstance(cfg[key], dict):
            _fail(f"{key} must be a table ([{key}]), not {type(cfg[key]).__name__}", text, key, None, path)
    st = cfg.get("study", {})
    for key in st:
        if key not in _STUDY_KEYS:
            _fail(f"study has the unknown key {key!r}; expected one of {sorted(_STUDY_KEYS)}", text, key, "study",
                  path)
    pop = cfg.get("population")
    if pop is None:
        _fail("the [population] section is missing", text, "population", None, path)
    for key in pop:
        if key not in _POP_KEYS:
            _fail(f"population has the unknown key {key!r}; expected one of {sorted(_POP_KEYS)}", text, key,
                  "population", path)
    table = _text(pop.get("table", "deleva"), "population.table", text, "population", path, line_key="table")
    subjects = []
    listed = pop.get("subjects", [])
    if not isinstance(listed, list):
        _fail("population.subjects must be an array of tables ([[population.subjects]])", text, "subjects", None,
              path)
    for i, s in enumerate(listed):
        if not isinstance(s, dict):
            _fail(f"population.subjects[{i}] must be a table", text, "subjects", None, path)
        for key in s:
            if key not in ("id", "sex", "stature", "mass"):
                _fail(f"population.subjects[{i}] has the unknown key {key!r}", text, key, "population.subjects", path)
        for key in ("sex", "stature", "mass"):
            if key not in s:
                _fail(f"population.subjects[{i}] has no {key}", text, "subjects", None, path)
        sex = _text(s["sex"], f"population.subjects[{i}].sex", text, "population.subjects", path, line_key="sex")
        sid = s.get("id", f"subject-{i:03d}")
        if not isinstance(sid, str):
            _fail(f"population.subjects[{i}].id must be a string, not {type(sid).__name__} ({sid!r}); quote it",
                  text, "id", "population.subjects", path)
        subjects.append(Subject(sid, sex, s["stature"], s["mass"], f"deleva_{sex}" if table == "deleva" else table))
    dists = {}
    for sex in ("male", "female"):
        if sex in pop:
            d = pop[sex]
            if not isinstance(d, dict):
                _fail(f"population.{sex} must be a table", text, sex, None, path)
            for key in d:
                if key not in _SEX_KEYS:
                    _fail(f"population.{sex} has the unknown key {key!r}; expected {sorted(_SEX_KEYS)}", text, key,
                          f"population.{sex}", path)
            entry = {}
            for key in ("stature", "mass"):
                v = d.get(key)
                if not isinstance(v, dict) or set(v) != {"mean", "sd"}:
                    _fail(f"population.{sex}.{key} must be {{mean = ..., sd = ...}}", text, key, f"population.{sex}",
                          path)
                entry[key] = (v["mean"], v["sd"])
            if "correlation" in d:
                entry["correlation"] = d["correlation"]
            dists[sex] = entry
    n = pop.get("n", 0)
    if isinstance(n, bool) or not isinstance(n, int) or n < 0:
        _fail(f"population.n is {n!r}; expected an integer >= 0", text, "n", "population", path)
    sample = _text(pop.get("sample", ""), "population.sample", text, "population", path, line_key="sample") \
        if "sample" in pop else ""
    sexes = pop.get("sexes", ["male", "female"])
    if not isinstance(sexes, list) or not all(isinstance(x, str) for x in sexes):
        _fail(f"population.sexes must be a list of strings, not {sexes!r}", text, "sexes", "population", path)
    sexes = tuple(sexes)
    kind = st.get("kind", "posture")
    options = dict(cfg.get("options", {}))
    if kind == "posture":
        if "starts" in st:
            options["starts"] = st["starts"]
        if "starts" in options:
            _int(options["starts"], "starts", 1, 10**6, text, "study", path)
    else:
        for key in ("hand", "trunk", "steps"):
            if key in st:
                options[key] = st[key]
    token = _CONFIG.set({"text": text, "path": path})
    try:
        population = Population(tuple(subjects), n, dists, table, sample, sexes)
        study = Study(kind=kind, tasks=cfg.get("tasks", {}), population=population,
                      seed=st.get("seed", 0), options=options, outputs=st.get("outputs"),
                      chunk_size=st.get("chunk_size", 64), name=st.get("name", path.stem),
                      max_rows=st.get("max_rows", _DEFAULT_MAX_ROWS))
    finally:
        _CONFIG.reset(token)
    return study


# ---- computing one chunk ---------------------------------------------------------------------------------
@functools.lru_cache(maxsize=64)
def _worker_body(table, mass, stature):
    """A subject's body, built once for all its chunks (the body is immutable; building it reads the table)."""

    return mp.WorkerBody.from_anthropometry(table, mass=mass, stature=stature, foot="scaled")


@functools.lru_cache(maxsize=64)
def _reach_body(table, stature):
    """A subject's seated body, built once for all its chunks."""

    return mr.ReachBody.from_anthropometry(table, stature=stature)


def _posture_rows(study: Study, subject: Subject, tasks, threads: int):
    """Solves one subject's block of posture tasks with the public :func:`manikin.posture.predict` (every option
    honoured, every task a validated :class:`~manikin.posture.Task`, the native batch on ``threads``) and
    tabulates the results with :func:`manikin.posture.results_table` (the columns of ``to_dataframe()``)."""

    body = _worker_body(subject.table, subject.mass, subject.stature)
    # each subject assessed as one of their sex: the L5/S1 of their survey, the strength of young adults
    assessment = me.Assessment(low_back=me.LowBack(sex=subject.sex), strength=me.Strength(sex=subject.sex))
    options = _posture_options(study)
    # and predicted as one: their sex's body volume and eye (ANSUR II) and ranges of motion (the CDC study's,
    # ages 20-44), unless the study gives its own constraints
    options.setdefault("constraints", mp.Constraints(shape=mp.BodyShape(sex=subject.sex),
                                                     measured_ranges=mp.MeasuredRanges(sex=subject.sex)))
    results = mp.predict(body, [_posture_task(t) for t in tasks.itertuples()], threads=int(threads),
                         assessment=assessment, **options)
    # without the task's columns: the grid's own axes describe the task
    return mp.results_table(results, ("result", *(study.outputs or _DEFAULT_OUTPUTS["posture"])), task=False)


def _reach_rows(study: Study, subject: Subject, tasks, threads: int):
    body = _reach_body(subject.table, subject.stature)
    hand = study.options.get("hand", "right")
    side = -1.0 if hand == "left" else 1.0
    shoulder_x = side * body.clavicle
    targets = []
    for t in tasks.itertuples():
        d = float(t.distance) if hasattr(t, "distance") else float(t.distance_arm) * body.arm_length
        a = math.radians(float(getattr(t, "azimuth_deg", 0.0)))
        targets.append((shoulder_x + side * d * math.sin(a), d * math.cos(a), float(t.height)))
    results = mr.predict(body, np.array(targets), threads=threads, **study.options)
    # the columns of the last step, laid out by the native field list (as ReachResult.to_dataframe)
    groups = ("result", *(study.outputs or _DEFAULT_OUTPUTS["reach"]))
    return [mr._columns(r, groups, last=True) for r in results]


def _chunk(study: Study, subject: Subject, tasks, threads: int = 1):
    """The rows of one chunk (one subject, a block of the task table): a pure function of its arguments."""
    import pandas as pd

    compute = _posture_rows if study.kind == "posture" else _reach_rows
    rows = compute(study, subject, tasks, threads)  # column → values (posture) or a list of row dicts (reach)
    out = tasks.reset_index(drop=True).copy()
    out.insert(0, "subject", subject.id)
    out.insert(1, "sex", subject.sex)
    out.insert(2, "stature", subject.stature)
    out.insert(3, "mass", subject.mass)
    out.insert(4, "table", subject.table)
    return pd.concat([out, pd.DataFrame(rows)], axis=1)


# ---- the output directory --------------------------------------------------------------------------------
# study.json (the manifest): the study's fingerprint and hash, the columns and their dtypes, and each part's
# chunk, file name, row count and SHA-256. study.lock: held (flock) by the one run writing the directory.
# A part is written to a new temporary file (O_CREAT | O_EXCL | O_NOFOLLOW) inside the directory, entered
# in the manifest (written atomically), then renamed into place: a part on disk that the manifest does not
# list is never adopted (it is recomputed and replaced), a listed part whose checksum differs is refused.
_MANIFEST = "study.json"
_LOCK = "study.lock"
_FORMAT = 1


class OutputError(ValueError):
    """The output directory cannot be used for this study (another study's, in use, or tampered with)."""


def _parquet():
    try:
        import pyarrow  # noqa: F401

        return True
    except ImportError:
        return False


def _part_name(chunk, ext):
    return f"part-s{chunk[0]:05d}-b{chunk[1]:05d}.{ext}"


def _sha256(path: Path) -> str:
    import hashlib

    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _new_file(directory: Path, prefix: str):
    """A new file inside ``directory`` that no one else has (never through a link): (path, binary file)."""
    import secrets

    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_BINARY", 0)
    for _ in range(100):
        path = directory / f".{prefix}.{os.getpid()}.{secrets.token_hex(8)}.tmp"
        try:
            fd = os.open(path, flags, 0o644)
        except FileExistsError:
            continue
        return path, os.fdopen(fd, "wb")
    raise OutputError(f"cannot create a temporary file in {directory}")


class _Output:
    """The locked output directory of one run (see above)."""

    def __init__(self, directory: Path, fingerprint: str):
        import hashlib
        import json

        self.directory = directory
        if directory.exists() and not directory.is_dir():
            raise OutputError(f"output {directory} exists and is not a directory")
        directory.mkdir(parents=True, exist_ok=True)
        self.digest = hashlib.sha256(fingerprint.encode()).hexdigest()
        self._lock = self._acquire()
        try:
            path = directory / _MANIFEST
            if path.is_symlink():
                raise OutputError(f"{path} is a symbolic link; refusing it")
            if path.exists():
                try:
                    m = json.loads(path.read_text(encoding="utf-8"))
                    ok = isinstance(m, dict) and m.get("format") == _FORMAT and isinstance(m.get("parts"), dict)
                except (OSError, ValueError):
                    ok = False
                if not ok:
                    raise OutputError(f"{path} is not a manikin study manifest; choose another directory")
                if m.get("study_hash") != self.digest and not m["parts"]:
                    m = None  # another study's manifest with no results (it failed before any): taken over
                elif m.get("study_hash") != self.digest:
                    raise OutputError(f"output {directory} holds the results of another study; choose another "
                                      "directory")
                self.manifest = m
            if not path.exists() or m is None:
                foreign = sorted(p.name for p in directory.iterdir() if p.name not in (_LOCK, _MANIFEST))
                if foreign:
                    raise OutputError(f"output {directory} is not empty and holds no study manifest ({foreign[:3]} "
                                      "...); nothing in it is adopted: choose an empty or new directory")
                self.manifest = {"format": _FORMAT, "study_hash": self.digest, "fingerprint": fingerprint,
                                 "columns": None, "parts": {}}
                self._save()
        except BaseException:
            self.close()
            raise

    def _acquire(self):
        fd = os.open(self.directory / _LOCK, os.O_RDWR | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0), 0o644)
        try:
            import fcntl

            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except ImportError:  # no flock (Windows): the directory is not guarded against a second writer
            pass
        except OSError:
            os.close(fd)
            raise OutputError(f"output {self.directory} is being written by another run; wait for it or choose "
                              "another directory") from None
        return fd

    def close(self):
        if self._lock is not None:
            os.close(self._lock)  # releases the flock
            self._lock = None

    def _save(self):
        import json

        tmp, fh = _new_file(self.directory, "manifest")
        with fh:
            fh.write(json.dumps(self.manifest, indent=1, sort_keys=True).encode())
        os.replace(tmp, self.directory / _MANIFEST)

    def done(self):
        """The chunks whose parts are listed, present and intact; a listed part that is missing is dropped
        (to be recomputed), one that was altered is refused."""
        out = set()
        for name, e in list(self.manifest["parts"].items()):
            p = self.directory / name
            if not p.exists() and not p.is_symlink():
                del self.manifest["parts"][name]
                continue
            if p.is_symlink() or not p.is_file() or _sha256(p) != e["sha256"]:
                raise OutputError(f"part {p} differs from the one the manifest records (checksum); the directory "
                                  "has been altered: delete the part to recompute it, or choose another directory")
            out.add(tuple(e["chunk"]))
        return out

    def write(self, df, chunk):
        ext = "parquet" if _parquet() else "csv"
        name = _part_name(chunk, ext)
        columns = [[c, str(t)] for c, t in df.dtypes.items()]
        if self.manifest["columns"] is None:
            self.manifest["columns"] = columns
        elif [c for c, _ in self.manifest["columns"]] != [c for c, _ in columns]:
            # e.g. parts written by a manikin whose columns had other names: never mix them in one table
            raise OutputError(
                f"output {self.directory} holds parts with the columns {[c for c, _ in self.manifest['columns']]}; "
                f"this run writes {[c for c, _ in columns]}: choose another directory"
            )
        tmp, fh = _new_file(self.directory, name)
        try:
            with fh:
                if ext == "parquet":
                    df.to_parquet(fh, index=False)
                else:
                    fh.write(df.to_csv(index=False, float_format="%.17g", na_rep="nan").encode())  # doubles round-trip
            self.manifest["parts"][name] = {"chunk": list(chunk), "rows": len(df), "sha256": _sha256(tmp)}
            for other in ("parquet", "csv"):  # a chunk has one part
                if other != ext:
                    self.manifest["parts"].pop(_part_name(chunk, other), None)
            self._save()  # listed first: a kill before the rename leaves a listed part missing, recomputed
            os.replace(tmp, self.directory / name)
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise

    def read(self, chunks):
        """The listed parts in chunk order, each checked against its row count and the recorded dtypes."""
        import pandas as pd

        by_chunk = {tuple(e["chunk"]): (n, e) for n, e in self.manifest["parts"].items()}
        dtypes = dict(self.manifest["columns"] or [])
        frames = []
        for c in chunks:
            if c not in by_chunk:
                continue
            name, e = by_chunk[c]
            p = self.directory / name
            if _sha256(p) != e["sha256"]:
                raise OutputError(f"part {p} changed while the study ran (checksum)")
            if p.suffix == ".parquet":
                df = pd.read_parquet(p)
            else:
                df = pd.read_csv(p, dtype=str, keep_default_na=False, na_filter=False)
                df = _restore(df, dtypes)
            if len(df) != e["rows"]:
                raise OutputError(f"part {p} has {len(df)} rows; the manifest records {e['rows']}")
            frames.append(df)
        return frames


def _restore(df, dtypes):
    """A CSV part read as text, converted to the dtypes the manifest recorded (so that "007" stays a string
    and every double is the one written)."""
    for col, dtype in dtypes.items():
        if col not in df:
            continue
        if dtype == "bool":
            df[col] = df[col].map({"True": True, "False": False}).astype(bool)
        elif dtype.startswith(("float", "int", "uint")):
            df[col] = df[col].astype(dtype)
        elif dtype == "object":
            df[col] = df[col].astype(object)
        else:
            df[col] = df[col].astype(dtype)
    return df


# ---- running ---------------------------------------------------------------------------------------------
def run(
    study,
    *,
    output=None,
    threads: int = 1,
    scheduler: str = "local",
    client=None,
    progress: bool = True,
):
    """Runs ``study`` (a :class:`Study` or a TOML path) and returns the DataFrame (one row per subject ×
    task, sorted by subject then task). With ``output`` (a directory), each chunk is written as soon as it
    is done and a run started again skips the chunks already there (see the manifest above: one writer at a
    time, nothing adopted that the manifest does not list). ``threads``: chunks solved at once (local; the
    GIL is released in the native solves). ``scheduler="dask"``: the chunks run on ``client`` (a
    ``dask.distributed.Client``; by default one on a new ``LocalCluster``), one thread each; the results
    are bit-for-bit those of the local run."""
    import pandas as pd

    if not isinstance(study, Study):
        study = load(study)

    integer(threads, "threads", 1, _core.max_threads)
    choice(scheduler, "scheduler", ("local", "dask"))
    subjects = study.population.draw(study.seed)
    grid = study.task_table()
    n_tasks = len(grid)
    blocks = -(-n_tasks // study.chunk_size)
    chunks = [(s, b) for s in range(len(subjects)) for b in range(blocks)]
    _check_bodies(study, subjects)
    out = None
    if output is not None:
        fingerprint = repr((study, [dataclasses.astuple(s) for s in subjects]))
        out = _Output(Path(output), fingerprint)
    try:
        done = out.done() if out is not None else set()
        todo = [c for c in chunks if c not in done]
        memory = {}

        def keep(df, c):
            if out is None:
                memory[c] = df
            else:
                out.write(df, c)

        def sizes(c):
            return min(study.chunk_size, n_tasks - c[1] * study.chunk_size)

        def block(c):
            return grid.iloc[c[1] * study.chunk_size : (c[1] + 1) * study.chunk_size]

        bar = _progress(progress, total=len(subjects) * n_tasks,
                        initial=sum(sizes(c) for c in chunks if c in done), desc=study.name)
        try:
            if scheduler == "local" and threads == 1:
                for c in todo:
                    keep(_chunk(study, subjects[c[0]], block(c), 1), c)
                    bar.update(sizes(c))
            elif scheduler == "local":
                # Chunks on `threads` Python threads, one native thread each: the native solves release the
                # GIL, so one chunk's Python work (tasks in, rows out) overlaps the others' solves. Each chunk
                # is a pure function of its inputs: the results do not depend on the order they finish in.
                from concurrent.futures import ThreadPoolExecutor, as_completed

                with ThreadPoolExecutor(max_workers=threads) as pool:
                    futures = {pool.submit(_chunk, study, subjects[c[0]], block(c), 1): c for c in todo}
                    try:
                        for fut in as_completed(futures):
                            c = futures[fut]
                            keep(fut.result(), c)
                            bar.update(sizes(c))
                    except BaseException:
                        for f in futures:
                            f.cancel()
                        raise
            else:
                own = client is None
                if own:
                    from dask.distributed import Client, LocalCluster

                    client = Client(LocalCluster(n_workers=2, threads_per_worker=1, processes=True))
                try:
                    from dask.distributed import as_completed

                    futures = {client.submit(_chunk, study, subjects[c[0]], block(c), 1, pure=False): c for c in todo}
                    for fut in as_completed(futures):
                        c = futures[fut]
                        keep(fut.result(), c)
                        bar.update(sizes(c))
                finally:
                    if own:
                        client.close()
        finally:
            bar.close()
        frames = out.read(chunks) if out is not None else [memory[c] for c in chunks if c in memory]
    finally:
        if out is not None:
            out.close()
    if not frames:
        return pd.DataFrame()
    result = pd.concat(frames, ignore_index=True)
    order = {s.id: i for i, s in enumerate(subjects)}
    result = result.sort_values(["subject", "task"], kind="stable",
                                key=lambda col: col.map(order) if col.name == "subject" else col)
    return result.reset_index(drop=True)


class _NoBar:
    def update(self, n):
        pass

    def close(self):
        pass


def _progress(enabled, **kw):
    if not enabled:
        return _NoBar()
    from tqdm import tqdm

    return tqdm(unit="task", **kw)


# ---- plots -----------------------------------------------------------------------------------------------
def assessment_summary(df, by=None):
    """Per task of a posture study's results (``by``: the columns that name a task; default the task grid's
    axes present), over its subjects: ``subjects``, ``feasible`` and ``acceptable`` (% of the subjects),
    the L5/S1 compression's ``compression_mean``, ``compression_p50``, ``compression_p95`` and
    ``compression_max`` (N) and ``above_action_limit`` (% of the subjects above 3400 N), the population
    percent capable's mean and smallest over the subjects (``percent_capable_mean``, ``percent_capable_min``,
    %), and the ``limiting_joint`` most often named. Percent capable is itself the share of each subject's
    sex (and age group) strong enough for that subject's moments, so its mean over the subjects is the share
    of the sampled population's workers strong enough, body sizes included."""
    import pandas as pd


    for col in ("subject", "success", "verdict", "l5s1_compression", "population_percent_capable", "limiting_joint"):
        if col not in df:
            raise ValueError(f"{col!r} is not a column of the results; a posture study with the 'assessment' "
                             "outputs has it")
    if by is None:
        by = [c for c in df.columns if c in _POSTURE_AXES]
    by = [by] if isinstance(by, str) else list(by)
    for col in by:
        if col not in df:
            raise ValueError(f"{col!r} is not a column of the study's results")
    if not by:
        raise ValueError("by names no column: give the columns that name a task")

    def one(g):
        c = g["l5s1_compression"].astype(float)
        joints = g.loc[g["limiting_joint"] != "", "limiting_joint"]
        return pd.Series({
            "subjects": g["subject"].nunique(),
            "feasible": 100.0 * g["success"].mean(),
            "acceptable": 100.0 * (g["verdict"] == "acceptable").mean(),
            "compression_mean": c.mean(), "compression_p50": c.quantile(0.5), "compression_p95": c.quantile(0.95),
            "compression_max": c.max(), "above_action_limit": 100.0 * (c > NIOSH_ACTION_LIMIT).mean(),
            "percent_capable_mean": g["population_percent_capable"].astype(float).mean(),
            "percent_capable_min": g["population_percent_capable"].astype(float).min(),
            "limiting_joint": joints.mode().iloc[0] if len(joints) else "",
        })

    return df.groupby(by, sort=True)[list(df.columns)].apply(one).reset_index()


def heatmap(df, value: str, x: str, y: str, *, ax=None, aggfunc: str = "mean", cmap: str = "viridis"):
    """A heat map of ``value`` over two task axes (``aggfunc`` over the population and other axes).
    Returns the axes."""

    for col in (value, x, y):
        if col not in df:
            raise ValueError(f"{col!r} is not a column of the study's results")
    table = df.pivot_table(index=y, columns=x, values=value, aggfunc=aggfunc)
    ax = ax or _pyplot().subplots(figsize=(6, 4))[1]
    im = ax.imshow(table.to_numpy(dtype=float), origin="lower", aspect="auto", cmap=cmap)
    ax.set_xticks(range(table.shape[1]), [f"{v:g}" for v in table.columns])
    ax.set_yticks(range(table.shape[0]), [f"{v:g}" for v in table.index])
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.figure.colorbar(im, ax=ax, label=f"{value} ({aggfunc})")
    return ax


def distribution(df, value: str, *, by: str = "sex", ax=None, bins: int = 20):
    """Histograms of ``value`` over the population, one per group of ``by``. Returns the axes."""

    for col in (value, by):
        if col not in df:
            raise ValueError(f"{col!r} is not a column of the study's results")
    ax = ax or _pyplot().subplots(figsize=(5, 3.5))[1]
    for key, group in df.groupby(by):
        ax.hist(group[value].astype(float), bins=bins, alpha=0.6, label=str(key))
    ax.set_xlabel(value)
    ax.set_ylabel("count")
    ax.legend(title=by)
    return ax


def postures(df, rows: Sequence[int], *, cols: int = 4):
    """Stick figures of selected result rows (indices of ``df``): a posture study's rebuilt from each row's
    subject and angles; a reach study's final postures in 3-D from the points it stored. Returns the
    figure."""


    rows = list(rows)
    if not rows:
        raise ValueError("rows is empty; choose the rows (indices) to draw")
    posture_cols = [f"{s}_deg" for s in mp.SEGMENTS]
    reach_points = ["hip", "l5s1", "sternum", "shoulder", "elbow", "wrist", "hand_tip"]
    is_posture = all(c in df for c in posture_cols)
    is_reach = all(f"{p}_{a}" in df for p in reach_points for a in "xyz")
    if not (is_posture or is_reach):
        raise ValueError("postures needs a posture study's 'angles' or a reach study's 'points' outputs")
    plt = _pyplot()
    n_rows = -(-len(rows) // cols)
    fig = plt.figure(figsize=(2.6 * cols, 3.0 * n_rows))
    for k, i in enumerate(rows):
        r = df.loc[i]
        if is_posture:
            ax = fig.add_subplot(n_rows, cols, k + 1)
            body = mp.WorkerBody.from_anthropometry(r["table"], mass=float(r["mass"]),
                                                    stature=float(r["stature"]), foot="scaled")
            draw(mp.statics(body, np.radians([float(r[c]) for c in posture_cols])), ax=ax)
        else:
            ax = fig.add_subplot(n_rows, cols, k + 1, projection="3d")
            pts = np.array([[float(r[f"{p}_{a}"]) for a in "xyz"] for p in reach_points])
            ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], "-o", ms=2, color=(0.1, 0.3, 0.6))
            ax.plot([r["target_x"]], [r["target_y"]], [r["target_z"]], "*", color=(0.8, 0.1, 0.1))
        ax.set_title(f"{r['subject']}, task {int(r['task'])}", fontsize=8)
    fig.tight_layout()
    return fig
