"""NSGA-II driver of the component campaign through pymoo's ask/tell interface.

Thesis section 6.1.2, Table 6-2: population 10, SBX crossover (probability 0.8, eta 20),
polynomial mutation (eta 20, probability 0.2 per variable, every offspring visited),
binary tournament on constraint violation, rank and crowding. One generation is three steps
that run as separate Snakemake jobs (the ask and the tell inside the Snakemake process, the
evaluations as processes of their own), each loading what the previous one wrote:

1. ``ask`` (:func:`ask_step`): load the previous generation's algorithm state (or set it
   up with the seed), ask for the offspring, write ``population.parquet`` and the asked
   state ``asked.pkl``;
2. the evaluations, outside the driver;
3. ``tell`` (:func:`tell_step`): load ``asked.pkl``, give it the objectives and
   constraints of ``objectives.parquet``, write ``algorithm.pkl`` and seal the generation
   (``state.json``, :mod:`lunarwheel.component.seal`).

pymoo keeps its random generator in the algorithm object (``algorithm.random_state``), so
the pickled state carries everything: a campaign resumed from ``algorithm.pkl`` asks
exactly what the uninterrupted run would have asked, and the final population equals
pymoo's in-process ``minimize`` with the same seed (bit-exact on one platform).
"""

from __future__ import annotations

import pickle
import sys
import time

import numpy as np
import pandas as pd
from pymoo.algorithms.moo.nsga2 import NSGA2
from pymoo.core.problem import Problem
from pymoo.operators.crossover.sbx import SBX
from pymoo.operators.mutation.pm import PM
from pymoo.operators.sampling.rnd import FloatRandomSampling
from pymoo.problems.static import StaticProblem

from ..atomic_io import write_pickle_atomic
from ..columns import write_table
from .design_space import design_hash, variable_names
from .evaluators import evaluator_for
from .progress import front_hypervolume, progress_line, progress_row
from .seal import generation_state, write_seal

__all__ = [
    "CampaignProblem",
    "make_problem",
    "make_algorithm",
    "start_algorithm",
    "ask_population",
    "tell_objectives",
    "design_columns",
    "ask_step",
    "tell_step",
    "load_state",
]

# Where the driver lived before the component stage became a package: pickles written
# then name lunarwheel.driver.CampaignProblem, and a campaign started then still resumes.
_MOVED_MODULES = {"lunarwheel.driver": "lunarwheel.component.driver"}


class _StateUnpickler(pickle.Unpickler):
    def find_class(self, module, name):
        return super().find_class(_MOVED_MODULES.get(module, module), name)


def load_state(path):
    """Unpickle an ``asked.pkl`` or ``algorithm.pkl`` (also one written before the move).

    A truncated or corrupt file raises a ValueError naming it. Both files are functions of the
    seeded campaign and its cached evaluations, so deleting one and running the same command
    again rebuilds it (sealed ones are checked and rebuilt at start; ``asked.pkl`` is rewritten
    by its ask step when missing).
    """
    with open(path, "rb") as stream:
        try:
            return _StateUnpickler(stream).load()
        except (pickle.UnpicklingError, EOFError, AttributeError, ImportError, IndexError, TypeError) as exc:
            raise ValueError(
                f"{path}: not a readable driver state ({type(exc).__name__}: {exc}); it is rebuilt "
                f"from the seed and the cached evaluations: rm {path} and run the same command again"
            ) from None


# The termination lives in the rules (a fixed number of generations), not in pymoo: a
# budget raised later extends the same campaign. pymoo's termination only decides when
# ``tell`` calls its (side-effect free) finalisation, so this never changes a result.
_NEVER = ("n_gen", 10**9)


class CampaignProblem(Problem):
    """The campaign's problem as pymoo sees it: normalised variables in [0, 1].

    Objectives and constraints are computed outside pymoo (the evaluation jobs) and handed
    back through :class:`pymoo.problems.static.StaticProblem`, so ``_evaluate`` is never
    called.
    """

    def __init__(self, n_var: int, n_obj: int, n_ieq_constr: int):
        super().__init__(n_var=n_var, n_obj=n_obj, n_ieq_constr=n_ieq_constr, xl=0.0, xu=1.0)

    def _evaluate(self, x, out, *args, **kwargs):
        raise RuntimeError("the campaign problem is evaluated by the evaluation jobs, not by pymoo")


def design_columns(settings: dict) -> list[str]:
    """Names of the normalised design columns in ``population.parquet`` (x_00, x_01, ...)."""
    return [f"x_{i:02d}" for i in range(len(variable_names(settings["layers"])))]


def make_problem(settings: dict) -> CampaignProblem:
    """The pymoo problem of the campaign (dimensions only, from its evaluator)."""
    evaluator = evaluator_for(settings)
    return CampaignProblem(len(design_columns(settings)), len(evaluator.objectives), evaluator.n_ieq_constr)


def make_algorithm(settings: dict) -> NSGA2:
    """NSGA-II with the Table 6-2 settings (not yet set up)."""
    algorithm = settings["algorithm"]
    return NSGA2(
        pop_size=algorithm["population"],
        sampling=FloatRandomSampling(),
        crossover=SBX(prob=algorithm["crossover_probability"], eta=algorithm["crossover_eta"]),
        mutation=PM(prob=1.0, prob_var=algorithm["mutation_probability"], eta=algorithm["mutation_eta"]),
        eliminate_duplicates=True,
    )


def start_algorithm(settings: dict) -> NSGA2:
    """A fresh algorithm set up on the campaign problem with the campaign seed."""
    algorithm = make_algorithm(settings)
    algorithm.setup(make_problem(settings), termination=_NEVER, seed=settings["algorithm"]["seed"])
    return algorithm


def ask_population(settings: dict, generation: int, previous_algorithm_path=None):
    """Ask one generation's designs.

    Returns
    -------
    frame : pandas.DataFrame
        ``generation``, ``index``, ``design_id`` and the normalised ``x_NN`` columns (-).
    asked : dict
        ``{"algorithm": ..., "infills": ...}``, to be pickled for :func:`tell_objectives`.
    """
    if generation == 0:
        algorithm = start_algorithm(settings)
    else:
        algorithm = load_state(previous_algorithm_path)
    infills = algorithm.ask()
    if generation == 0:
        # pymoo stamps the wall clock at the first ask (for time-based terminations, which
        # the campaign does not use). A fixed stamp makes the pickled state a function of
        # the seed and the evaluations alone, so a lost checkpoint is rebuilt byte for byte
        # (lunarwheel.component.recovery).
        algorithm.start_time = 0.0
    x = np.asarray(infills.get("X"), dtype=float)
    frame = pd.DataFrame(x, columns=design_columns(settings))
    frame.insert(0, "design_id", [design_hash(row) for row in x])
    frame.insert(0, "index", np.arange(len(x), dtype=np.int64))
    frame.insert(0, "generation", np.full(len(x), generation, dtype=np.int64))
    return frame, {"algorithm": algorithm, "infills": infills, "asked_at": time.time()}


def tell_objectives(asked: dict, objectives: pd.DataFrame, settings: dict):
    """Tell the asked algorithm the generation's objectives; return the algorithm.

    ``objectives`` has one row per asked design in order with the columns ``F_0..`` and
    ``G_0..`` (what pymoo minimises / requires <= 0).

    Raises
    ------
    ValueError
        If the rows do not match the asked designs.
    """
    algorithm, infills = asked["algorithm"], asked["infills"]
    x = np.asarray(infills.get("X"), dtype=float)
    columns = design_columns(settings)
    if len(objectives) != len(x) or not np.array_equal(objectives[columns].to_numpy(), x):
        raise ValueError("objectives.parquet does not hold the asked designs in order")
    f = objectives[[f"F_{k}" for k in range(algorithm.problem.n_obj)]].to_numpy(dtype=float)
    out = {"F": f}
    if algorithm.problem.n_ieq_constr:
        out["G"] = objectives[[f"G_{k}" for k in range(algorithm.problem.n_ieq_constr)]].to_numpy(dtype=float)
    static = StaticProblem(algorithm.problem, **out)
    algorithm.evaluator.eval(static, infills, algorithm=algorithm)
    algorithm.tell(infills=infills)
    return algorithm


def ask_step(settings: dict, generation: int, previous_algorithm, population_path, asked_path) -> pd.DataFrame:
    """The ask step: write ``asked.pkl`` and ``population.parquet`` (in that order).

    Raises
    ------
    ValueError
        If a generation after the first has no previous ``algorithm.pkl``.
    """
    if generation > 0 and not previous_algorithm:
        raise ValueError(f"generation {generation} needs the previous generation's algorithm.pkl")
    frame, asked = ask_population(settings, generation, previous_algorithm)
    write_pickle_atomic(asked_path, asked)
    write_table(population_path, frame, "component/population")
    return frame


def tell_step(
    settings: dict,
    generation: int,
    asked_path,
    objectives_path,
    algorithm_path,
    state_path,
    previous_state=None,
    say=None,
) -> dict:
    """The tell step: write ``algorithm.pkl``, then the seal ``state.json``; return the seal.

    ``previous_state`` is the previous generation's ``state.json`` (generation > 0), the
    link of the hash chain. Gives the progress line to ``say`` (default: prints it on stderr).
    """
    if generation > 0 and not previous_state:
        raise ValueError(f"generation {generation} needs the previous generation's state.json")
    asked = load_state(asked_path)
    objectives = pd.read_parquet(objectives_path)
    algorithm = tell_objectives(asked, objectives, settings)
    write_pickle_atomic(algorithm_path, algorithm)
    names = evaluator_for(settings).objectives
    state = generation_state(
        generation,
        settings,
        objectives,
        algorithm_path,
        objectives_path,
        previous_state,
        names,
        front_hypervolume(algorithm, settings),
        time.time() - asked["asked_at"],
    )
    line = progress_line(progress_row(state, settings, objectives_path), names)
    if say is None:
        print(line, file=sys.stderr)
    else:
        say(line)
    write_seal(state_path, state)
    return state
