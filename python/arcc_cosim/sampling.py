"""Monte Carlo samples: every case is drawn up front, on the client, from one numpy Generator.

So the cases depend only on the seed, the distributions and their order, never on how many
workers run them or in which order they finish.

A distribution is either a spec tuple

    ("normal", mean, sd)         ("uniform", low, high)      ("lognormal", mu, sigma)
    ("triangular", low, mode, high)                          ("choice", [v1, v2, ...])

(lognormal: `mu`, `sigma` of the logarithm, numpy's convention), or any object with a
scipy.stats-style method `rvs(size=n, random_state=generator)`, such as a frozen
`scipy.stats.truncnorm(...)`.
"""
from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from .cases import StudyError, canonical_case

#: Spec name -> (number of arguments, draw(generator, n, *args)).
SPECS = {
    "normal": (2, lambda g, n, mean, sd: g.normal(mean, sd, n)),
    "uniform": (2, lambda g, n, low, high: g.uniform(low, high, n)),
    "lognormal": (2, lambda g, n, mu, sigma: g.lognormal(mu, sigma, n)),
    "triangular": (3, lambda g, n, low, mode, high: g.triangular(low, mode, high, n)),
    "choice": (1, lambda g, n, values: np.asarray(values)[g.integers(0, len(values), n)]),
}


def draw(name: str, dist: Any, n: int, generator: np.random.Generator) -> list:
    """`n` values of one parameter's distribution from `generator`."""
    if hasattr(dist, "rvs"):
        values = dist.rvs(size=n, random_state=generator)
    elif isinstance(dist, (tuple, list)) and dist and isinstance(dist[0], str):
        kind, args = dist[0], tuple(dist[1:])
        if kind not in SPECS:
            raise StudyError(f"parameter {name}: unknown distribution {kind!r} "
                             f"(known: {', '.join(SPECS)}, or an object with .rvs)")
        nargs, fn = SPECS[kind]
        if len(args) != nargs:
            raise StudyError(f"parameter {name}: {kind} takes {nargs} argument(s), "
                             f"got {len(args)}: {dist!r}")
        values = fn(generator, n, *args)
    else:
        raise StudyError(f"parameter {name}: {dist!r} is neither a spec tuple such as "
                         "('normal', mean, sd) nor an object with .rvs(size, random_state)")
    values = list(np.asarray(values).reshape(-1))
    if len(values) != n:
        raise StudyError(f"parameter {name}: the distribution gave {len(values)} values, not {n}")
    return values


def monte_carlo_cases(n: int, distributions: Mapping[str, Any], seed: int) -> list[dict]:
    """`n` cases: each parameter's `n` values drawn in turn, in the dict's order, from
    `numpy.random.default_rng(seed)`."""
    if not isinstance(n, (int, np.integer)) or n < 1:
        raise StudyError(f"monte_carlo: n must be a positive count, got {n!r}")
    if seed is None:
        raise StudyError("monte_carlo: a seed is required (the cases must be reproducible)")
    generator = np.random.default_rng(seed)
    columns = {name: draw(name, dist, int(n), generator) for name, dist in distributions.items()}
    return [canonical_case({name: col[i] for name, col in columns.items()}) for i in range(n)]
