"""Paired comparisons of two leaderboard rows: bootstrap CIs, variance components, the minimum
detectable difference (MDE) of a design, and the design that meets a target. Pure numpy.

The model of a paired difference (row − baseline) at training seed s, route r, repetition k::

    d[s, r, k] = δ + a[s] + b[r] + c[s, r] + e[s, r, k]

with variances σ_seed² (a: how much retraining moves the row's mean difference), σ_route² (b:
shared by every seed and repetition of a route), σ_interaction² (c: route × seed) and σ_rep²
(e: repetition to repetition, the traffic seed). The mean over S seeds × R routes × K repetitions
has variance ``σ_seed²/S + σ_route²/R + σ_interaction²/(S·R) + σ_rep²/(S·R·K)``.

Units are those of the metric: DS and RC in points (0–100), red lights in violations per km
(or per encounter). docs/report_format.md ("Paired comparisons") states the rules in words.
"""

from __future__ import annotations

import functools
import itertools
import math
from collections.abc import Iterable
from dataclasses import dataclass
from statistics import NormalDist

import numpy as np

BOOTSTRAP_SEED = 20261221  # every CI in a report is drawn from this seed: reruns agree
N_BOOTSTRAP = 4000
LEVEL = 0.95
# A percentile bootstrap over n routes never reaches beyond the most extreme route, and all n
# differences share a sign with probability 2 / 2^n under no difference: below 6 routes
# (2/32 > 0.05) no 95 % interval is given.
MIN_ROUTES = 6
POWER = 0.8
ALPHA = 0.05
_NORMAL = NormalDist()


class DesignError(ValueError):
    """A design question without an answer (a target no allowed design reaches, an empty
    budget); the message names the limit and the fix."""


# --------------------------------------------------------------------------------------------
# Student's t (no scipy): the CDF by numerical integration, the quantile by Newton steps
# --------------------------------------------------------------------------------------------


def t_cdf(x: float, df: float) -> float:
    """P(T ≤ x) for Student's t with ``df`` > 0 degrees of freedom (``inf``: the normal)."""
    if math.isinf(df):
        return _NORMAL.cdf(x)
    if x == 0:
        return 0.5
    # Integrate the density over θ = atan(t / √df) ∈ [0, atan(|x| / √df)]: smooth and bounded
    # for df ≥ 1, so Simpson's rule on 513 points is exact to ~1e-12.
    upper = math.atan(abs(x) / math.sqrt(df))
    theta = np.linspace(0.0, upper, 513)
    log_c = math.lgamma((df + 1) / 2) - math.lgamma(df / 2) - 0.5 * math.log(math.pi)
    density = np.exp(log_c) * np.cos(theta) ** (df - 1)  # the t density times dt/dθ
    weights = np.ones(513)
    weights[1:-1:2], weights[2:-1:2] = 4.0, 2.0
    half = float(np.dot(weights, density) * (upper / 512) / 3)
    return 0.5 + half if x > 0 else 0.5 - half


def t_quantile(p: float, df: float) -> float:
    """The ``p`` quantile (0 < p < 1) of Student's t with ``df`` degrees of freedom."""
    if not 0 < p < 1:
        raise ValueError(f"p must be in (0, 1), got {p}")
    if math.isinf(df) or df > 1e6:
        return _NORMAL.inv_cdf(p)
    if p < 0.5:
        return -t_quantile(1 - p, df)
    return _t_quantile_upper(p, float(df))


@functools.lru_cache(maxsize=4096)
def _t_quantile_upper(p: float, df: float) -> float:
    # Newton's method on the CDF from the normal quantile, with a bisection bracket so that
    # the heavy tails of small df cannot send it astray.
    low, high = 0.0, 1.0
    while t_cdf(high, df) < p:
        low, high = high, 2 * high
    x = min(max(_NORMAL.inv_cdf(p), low), high)
    log_c = math.lgamma((df + 1) / 2) - math.lgamma(df / 2) - 0.5 * math.log(df * math.pi)
    for _ in range(100):
        error = t_cdf(x, df) - p
        if abs(error) < 1e-12:
            break
        low, high = (x, high) if error < 0 else (low, x)
        density = math.exp(log_c - (df + 1) / 2 * math.log1p(x * x / df))
        step = x - error / density
        x = step if low < step < high else (low + high) / 2
    return x


# --------------------------------------------------------------------------------------------
# Variance components and the MDE
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class VarianceComponents:
    """Standard deviations of the paired-difference model (module docstring), metric units.

    ``measured`` says which were estimated from data ("route", "seed", "interaction", "rep");
    the others are assumed (0 or a documented default). ``source`` says where they came from.
    """

    sd_route: float
    sd_seed: float = 0.0
    sd_interaction: float = 0.0
    sd_rep: float = 0.0
    measured: tuple[str, ...] = ()
    source: str = "assumed"

    def variance_of_mean(self, n_routes: int, n_reps: int = 1, n_seeds: int = 1) -> float:
        """Var of the mean difference over ``n_seeds`` × ``n_routes`` × ``n_reps`` runs."""
        return self.seed_variance(n_seeds) + self.route_variance(n_routes, n_reps, n_seeds)

    def seed_variance(self, n_seeds: int) -> float:
        return self.sd_seed**2 / n_seeds

    def route_variance(self, n_routes: int, n_reps: int = 1, n_seeds: int = 1) -> float:
        return (
            self.sd_route**2 / n_routes
            + self.sd_interaction**2 / (n_routes * n_seeds)
            + self.sd_rep**2 / (n_routes * n_seeds * n_reps)
        )


# Planning defaults from the quick study (docs/benchmarks.md, Zen 4 and Xeon, the same table):
# Town05 Short's route std of DS is 25–35 per row, taken as 30 for the paired difference (two
# rows correlated 0.5 over routes have a difference as spread as one row); the quick
# TransFuser's three training seeds scored 58.90, 55.42 and 47.61 (std 5.78), and two rows
# trained independently differ by √2 times that over seeds (8.17). All of the route spread is
# taken as shared by seeds and repetitions (the conservative split: then more seeds or
# repetitions shrink only the seed term); a results folder with several seeds or repetitions
# measures the split instead (`components_from_results` in report/comparisons.py).
QUICK_SEED_DS = (58.90, 55.42, 47.61)
DEFAULT_COMPONENTS = VarianceComponents(
    sd_route=30.0,
    sd_seed=math.sqrt(2.0) * float(np.std(QUICK_SEED_DS, ddof=1)),
    source="defaults from docs/benchmarks.md (route std 30 DS; quick TransFuser seeds "
    "58.90, 55.42, 47.61)",
)


def design_df(components: VarianceComponents, n_routes: int, n_reps: int, n_seeds: int) -> float:
    """Degrees of freedom of the mean difference.

    One seed: ``n_routes − 1`` (a seed variance, if any, is assumed, not estimated, and buys
    no df). Several: Welch–Satterthwaite over the seed term (``n_seeds − 1``) and the route
    terms (``n_routes − 1``), but never more than the df at which the t interval is as wide
    as the seed term alone would make it with ``n_seeds − 1`` df: Satterthwaite overstates the
    df when a term of few df carries much of the variance, and would otherwise let route noise
    *narrow* the interval (adding noise cannot make a difference easier to detect).
    """
    route_df = float(max(n_routes - 1, 1))
    if n_seeds == 1:
        return route_df
    v_seed = components.seed_variance(n_seeds)
    v_route = components.route_variance(n_routes, n_reps, n_seeds)
    denominator = v_route**2 / route_df + v_seed**2 / (n_seeds - 1)
    if denominator <= 0:
        return route_df
    satterthwaite = (v_seed + v_route) ** 2 / denominator
    # The floor: q(df) · SE ≥ q(S−1) · SE_seed with q = t[0.975] + t[0.8] (the MDE's
    # multiplier), solved for df: the MDE is then flat, never falling, as route noise grows.
    need = _q(n_seeds - 1) * math.sqrt(v_seed / (v_seed + v_route))
    if _q(satterthwaite) >= need:
        return satterthwaite
    return max(float(n_seeds - 1), _df_of_q(need))


def _q(df: float) -> float:
    return t_quantile(0.975, df) + t_quantile(POWER, df)


@functools.lru_cache(maxsize=1)
def _q_table() -> tuple[np.ndarray, np.ndarray]:
    """(log df, q(df)) on a geometric grid of df from 1 to 10⁵ (q falls with df; log q is
    nearly linear in log df there, so interpolation is close)."""
    log_df = np.linspace(0.0, math.log(1e5), 160)
    return log_df, np.array([_q(math.exp(x)) for x in log_df])


def _df_of_q(q: float) -> float:
    """The df whose q(df) is ``q`` (interpolated on :func:`_q_table`)."""
    log_df, values = _q_table()
    return math.exp(float(np.interp(math.log(q), np.log(values[::-1]), log_df[::-1])))


def minimum_detectable_difference(
    sd_route: float,
    n_routes: int,
    n_reps: int = 1,
    n_seeds: int = 1,
    *,
    sd_seed: float = 0.0,
    sd_interaction: float = 0.0,
    sd_rep: float = 0.0,
    power: float = POWER,
    alpha: float = ALPHA,
) -> float:
    """The smallest true mean difference a paired design detects with probability ``power``
    at a two-sided level ``alpha``: ``(t[1−α/2, df] + t[power, df]) · SE`` with SE² from the
    module docstring's model and df from :func:`design_df`. Metric units (DS points for DS).

    Args:
        sd_route: std over routes of the paired difference (one seed, one repetition: the
            plain std of the per-route differences).
        n_routes, n_reps, n_seeds: the design (routes × repetitions × training seeds), ≥ 1,
            at least 2 routes.
        sd_seed: std over training seeds of the mean difference (0: one fixed pair of
            trained models, the result holds for these weights only).
        sd_interaction, sd_rep: route × seed and repetition std (0: not separated from
            ``sd_route``, the conservative choice).
    """
    components = VarianceComponents(sd_route, sd_seed, sd_interaction, sd_rep)
    return planned_mde(n_routes, n_reps, n_seeds, components, power=power, alpha=alpha)


def planned_mde(
    n_routes: int,
    n_reps: int,
    n_seeds: int,
    components: VarianceComponents = DEFAULT_COMPONENTS,
    *,
    power: float = POWER,
    alpha: float = ALPHA,
) -> float:
    """The MDE of a planned design (the `--plan` question), in the metric's units (DS points
    with :data:`DEFAULT_COMPONENTS`): see :func:`minimum_detectable_difference`."""
    if n_routes < 2 or n_reps < 1 or n_seeds < 1:
        raise DesignError(
            f"a design needs ≥ 2 routes, ≥ 1 repetition and ≥ 1 seed, got {n_routes} routes, "
            f"{n_reps} repetitions, {n_seeds} seeds"
        )
    if not 0 < alpha < 1 or not 0 < power < 1:
        raise DesignError(f"alpha and power must be in (0, 1), got {alpha}, {power}")
    se = math.sqrt(components.variance_of_mean(n_routes, n_reps, n_seeds))
    df = design_df(components, n_routes, n_reps, n_seeds)
    return (t_quantile(1 - alpha / 2, df) + t_quantile(power, df)) * se


def estimate_components(differences: np.ndarray, source: str = "this run") -> VarianceComponents:
    """Variance components from per-run paired differences shaped (seeds, routes, reps), NaN
    where a run is missing. Uses the routes every seed has; balanced two-way ANOVA (method of
    moments, negative estimates set to 0) on the cell means, repetitions within cells.

    With one seed, the seed and interaction terms are not measured (0; the route term holds
    the interaction); with one repetition per cell, the repetition term is not measured.
    """
    d = np.asarray(differences, dtype=float)
    if d.ndim != 3:
        raise ValueError(f"differences must be (seeds, routes, reps), got shape {d.shape}")
    present = ~np.isnan(d)
    keep = present.any(axis=2).all(axis=0)  # routes with a run at every seed
    d, present = d[:, keep], present[:, keep]
    n_seeds, n_routes = d.shape[:2]
    if n_routes < 2:
        raise ValueError("variance components need at least 2 routes paired at every seed")
    counts = present.sum(axis=2)
    means = np.nansum(d, axis=2) / counts
    within = np.where(present, d - means[..., None], 0.0)
    rep_df = int((counts - 1).sum())
    var_rep = float((within**2).sum() / rep_df) if rep_df > 0 else 0.0
    k_bar = float(counts.mean())
    measured = ["route"] + (["rep"] if rep_df > 0 else [])
    if n_seeds == 1:
        var_route = max(float(np.var(means[0], ddof=1)) - var_rep / k_bar, 0.0)
        return VarianceComponents(math.sqrt(var_route), 0.0, 0.0, math.sqrt(var_rep),
                                  tuple(measured), source)  # fmt: skip
    grand = means.mean()
    seed_means, route_means = means.mean(axis=1), means.mean(axis=0)
    ms_seed = n_routes * float(((seed_means - grand) ** 2).sum()) / (n_seeds - 1)
    ms_route = n_seeds * float(((route_means - grand) ** 2).sum()) / (n_routes - 1)
    residual = means - seed_means[:, None] - route_means[None, :] + grand
    ms_int = float((residual**2).sum()) / ((n_seeds - 1) * (n_routes - 1))
    return VarianceComponents(
        sd_route=math.sqrt(max((ms_route - ms_int) / n_seeds, 0.0)),
        sd_seed=math.sqrt(max((ms_seed - ms_int) / n_routes, 0.0)),
        sd_interaction=math.sqrt(max(ms_int - var_rep / k_bar, 0.0)),
        sd_rep=math.sqrt(var_rep),
        measured=tuple(measured + ["seed", "interaction"]),
        source=source,
    )


def pool_components(components: Iterable[VarianceComponents], source: str) -> VarianceComponents:
    """The root mean square of each component over several comparisons (pooled variances)."""
    items = list(components)
    if not items:
        raise ValueError("nothing to pool")

    def rms(values: list[float]) -> float:
        return math.sqrt(sum(v * v for v in values) / len(values))

    measured = tuple(sorted(set.intersection(*(set(c.measured) for c in items))))
    return VarianceComponents(rms([c.sd_route for c in items]), rms([c.sd_seed for c in items]),
                              rms([c.sd_interaction for c in items]), rms([c.sd_rep for c in items]),
                              measured, source)  # fmt: skip


# --------------------------------------------------------------------------------------------
# The paired bootstrap
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class PairedEstimate:
    """Row − baseline with a bootstrap CI (``low``/``high`` None when fewer than
    :data:`MIN_ROUTES` routes are paired); ``n_*``: what was paired (n_reps: mean repetitions per (seed, route))."""

    estimate: float
    low: float | None
    high: float | None
    n_seeds: int
    n_routes: int
    n_reps: float
    df: float

    @property
    def separated(self) -> bool:
        """The CI excludes 0."""
        return self.low is not None and self.high is not None and (self.low > 0 or self.high < 0)

    def text(self, decimals: int = 2) -> str:
        sign = f"{self.estimate:+.{decimals}f}"
        if self.low is None or self.high is None:
            return f"{sign} [n/a]"
        return f"{sign} [{self.low:+.{decimals}f}, {self.high:+.{decimals}f}]"


def _weights(rng: np.random.Generator, n: int, n_boot: int) -> np.ndarray:
    """(n_boot, n) resampling counts: n draws with replacement (all ones for n = 1)."""
    if n == 1:
        return np.ones((n_boot, 1))
    return rng.multinomial(n, np.full(n, 1.0 / n), size=n_boot).astype(float)


def _ratio(num: np.ndarray, den: np.ndarray) -> np.ndarray:
    return np.divide(num, den, out=np.zeros_like(num), where=den > 0)


def paired_bootstrap_ci(
    row: np.ndarray,
    baseline: np.ndarray,
    *,
    row_den: np.ndarray | None = None,
    baseline_den: np.ndarray | None = None,
    level: float = LEVEL,
    n_boot: int = N_BOOTSTRAP,
    seed: int = BOOTSTRAP_SEED,
) -> PairedEstimate:
    """Row − baseline, paired by (training seed, route, repetition), with a CI from a
    two-level (crossed) bootstrap that resamples routes and, where there are several,
    training seeds (Owen 2007's pigeonhole bootstrap), deterministic from ``seed``.

    Args:
        row, baseline: values shaped (seeds, routes, reps), NaN where a run is missing; only
            runs present in both are used.
        row_den, baseline_den: for a rate (violations per km, per encounter): the
            denominators, same shape; each row's statistic is then Σ value / Σ den (the
            ratio of totals, as the leaderboard's per-km rate), otherwise the plain mean.
        level: the CI's coverage. The interval is the *expanded* percentile interval
            (Hesterberg 2015): percentiles at Φ(√((df+1)/df) · t[(1−level)/2, df]), which
            corrects the plain percentile interval's small-sample under-coverage (df from
            :func:`design_df` on the run's own components).
    """
    x, b = np.asarray(row, dtype=float), np.asarray(baseline, dtype=float)
    if x.shape != b.shape or x.ndim != 3:
        raise ValueError(
            f"row and baseline must share a (seeds, routes, reps) shape: {x.shape}, {b.shape}"
        )
    xd = np.ones_like(x) if row_den is None else np.asarray(row_den, dtype=float)
    bd = np.ones_like(b) if baseline_den is None else np.asarray(baseline_den, dtype=float)
    both = ~(np.isnan(x) | np.isnan(b) | np.isnan(xd) | np.isnan(bd))
    keep_routes, keep_seeds = both.any(axis=(0, 2)), both.any(axis=(1, 2))
    x, b, xd, bd, both = (a[keep_seeds][:, keep_routes] for a in (x, b, xd, bd, both))
    n_seeds, n_routes = both.shape[:2]
    if n_routes == 0:
        raise ValueError("no run is paired (no seed, route and repetition in both)")
    sums = [np.where(both, a, 0.0).sum(axis=2) for a in (x, xd, b, bd)]  # (seeds, routes)
    estimate = float(_ratio(sums[0].sum(), sums[1].sum()) - _ratio(sums[2].sum(), sums[3].sum()))
    n_reps = float(both.sum() / max((both.any(axis=2)).sum(), 1))
    if n_routes < MIN_ROUTES:
        return PairedEstimate(estimate, None, None, n_seeds, n_routes, n_reps, 0.0)
    rng = np.random.default_rng(seed)
    ws, wr = _weights(rng, n_seeds, n_boot), _weights(rng, n_routes, n_boot)
    totals = [np.einsum("bs,sr,br->b", ws, s, wr) for s in sums]
    draws = _ratio(totals[0], totals[1]) - _ratio(totals[2], totals[3])
    df = _bootstrap_df(sums, both)
    tail = _expanded_tail((1 - level) / 2, df)
    low, high = np.quantile(draws, [tail, 1 - tail])
    return PairedEstimate(estimate, float(low), float(high), n_seeds, n_routes, n_reps, df)


def _cell_differences(sums: list[np.ndarray], both: np.ndarray) -> np.ndarray:
    """Per (seed, route) differences of the rows' ratios, NaN where nothing is paired."""
    cell = _ratio(sums[0], sums[1]) - _ratio(sums[2], sums[3])
    return np.where(both.any(axis=2), cell, np.nan)[..., None]


def _bootstrap_df(sums: list[np.ndarray], both: np.ndarray) -> float:
    cells = _cell_differences(sums, both)
    n_seeds, n_routes = cells.shape[:2]
    try:
        components = estimate_components(cells)
    except ValueError:  # fewer than 2 routes paired at every seed
        return float(n_routes - 1)
    if n_seeds == 1 or components.sd_route + components.sd_seed + components.sd_interaction == 0:
        return float(n_routes - 1)
    return design_df(components, n_routes, 1, n_seeds)


def _expanded_tail(tail: float, df: float) -> float:
    """Hesterberg's expanded percentile: the bootstrap tail probability whose normal quantile,
    scaled by √(n/(n−1)), is the t quantile with n − 1 = df."""
    df = max(df, 1.0)
    return _NORMAL.cdf(math.sqrt((df + 1) / df) * t_quantile(tail, df))


# --------------------------------------------------------------------------------------------
# Designs: the MDE of a plan, the smallest plan meeting a target, what more would buy
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Design:
    """Training seeds × routes × repetitions (per row; both rows drive all of them)."""

    n_seeds: int
    n_routes: int
    n_reps: int

    @property
    def runs(self) -> int:
        """Route runs of the comparison (both rows)."""
        return 2 * self.n_seeds * self.n_routes * self.n_reps

    def seconds(
        self, seconds_per_route: float, workers: int = 1, train_seconds: float = 0.0
    ) -> float:
        """Wall seconds: the runs over ``workers`` plus ``train_seconds`` per training seed."""
        return self.runs * seconds_per_route / workers + self.n_seeds * train_seconds

    def text(self) -> str:
        return (f"{self.n_routes} routes × {self.n_reps} repetition(s) × {self.n_seeds} "
                "training seed(s)")  # fmt: skip


def designs(
    max_routes: int, max_reps: int, max_seeds: int, min_routes: int = MIN_ROUTES
) -> list[Design]:
    """Every design within the limits (at least ``min_routes``: fewer get no CI)."""
    return [
        Design(s, r, k)
        for s, r, k in itertools.product(
            range(1, max_seeds + 1), range(min_routes, max_routes + 1), range(1, max_reps + 1)
        )
    ]


def choose_design(
    components: VarianceComponents,
    *,
    target: float | None = None,
    budget_s: float | None = None,
    seconds_per_route: float,
    max_routes: int,
    max_reps: int = 3,
    max_seeds: int = 3,
    workers: int = 1,
    train_seconds: float = 0.0,
    power: float = POWER,
    alpha: float = ALPHA,
) -> tuple[Design, float]:
    """The design to run and its MDE: with ``target`` (metric units), the cheapest design
    (wall seconds, then fewer seeds, repetitions, routes) whose MDE ≤ target; with
    ``budget_s``, the design of smallest MDE that fits the budget. Exactly one of the two.

    Raises :class:`DesignError` when no design within the limits meets the target or fits
    the budget (the message gives the best reachable and how to move the limits).
    """
    if (target is None) == (budget_s is None):
        raise DesignError("give either a target detectable difference or a wall-clock budget")
    if seconds_per_route <= 0 or workers < 1:
        raise DesignError(f"seconds per route must be > 0 and workers ≥ 1, got "
                          f"{seconds_per_route}, {workers}")  # fmt: skip
    if max_routes < MIN_ROUTES:
        raise DesignError(f"the route set has {max_routes} route(s); a paired 95 % CI needs "
                          f"≥ {MIN_ROUTES}")  # fmt: skip
    scored = [
        (d, planned_mde(d.n_routes, d.n_reps, d.n_seeds, components, power=power, alpha=alpha))
        for d in designs(max_routes, max_reps, max_seeds)
    ]

    def cost(item: tuple[Design, float]) -> tuple:
        d = item[0]
        return (d.seconds(seconds_per_route, workers, train_seconds), d.n_seeds, d.n_reps,
                d.n_routes)  # fmt: skip

    if target is not None:
        if target <= 0:
            raise DesignError(f"the target detectable difference must be > 0, got {target}")
        meeting = [item for item in scored if item[1] <= target]
        if not meeting:
            best = min(scored, key=lambda item: item[1])
            raise DesignError(
                f"no design within {max_seeds} seeds × {max_routes} routes × {max_reps} "
                f"repetitions detects {target:g} (the smallest MDE is {best[1]:.1f} with "
                f"{best[0].text()}); raise the target or allow more seeds or repetitions"
            )
        return min(meeting, key=cost)
    assert budget_s is not None
    fitting = [item for item in scored if cost(item)[0] <= budget_s]
    if not fitting:
        cheapest = min(scored, key=cost)
        raise DesignError(
            f"a budget of {budget_s:.0f} s holds no design (the smallest, {cheapest[0].text()}, "
            f"takes {cost(cheapest)[0]:.0f} s); raise the budget"
        )
    return min(fitting, key=lambda item: (item[1], *cost(item)))


def what_more_buys(
    design: Design,
    components: VarianceComponents,
    max_routes: int,
    *,
    power: float = POWER,
    alpha: float = ALPHA,
) -> list[tuple[str, Design, float]]:
    """(what, design, MDE) for the design itself and one step more of each lever: twice the
    routes (capped by the set), all routes, one more repetition, one and two more seeds."""
    candidates = [("this design", design)]
    if design.n_routes < max_routes:
        doubled = min(2 * design.n_routes, max_routes)
        candidates.append((f"{doubled} routes", Design(design.n_seeds, doubled, design.n_reps)))
        if doubled < max_routes:
            candidates.append((f"all {max_routes} routes",
                               Design(design.n_seeds, max_routes, design.n_reps)))  # fmt: skip
    candidates.append((f"{design.n_reps + 1} repetitions",
                       Design(design.n_seeds, design.n_routes, design.n_reps + 1)))  # fmt: skip
    for more in (1, 2):
        seeds = design.n_seeds + more
        candidates.append(
            (f"{seeds} training seeds", Design(seeds, design.n_routes, design.n_reps))
        )
    return [
        (
            what,
            d,
            planned_mde(d.n_routes, d.n_reps, d.n_seeds, components, power=power, alpha=alpha),
        )
        for what, d in candidates
    ]


# The paper profile (envs/benchmark.yaml `paper`): TransFuser's own protocol.
PAPER_DESIGN = {"town05_short": Design(3, 32, 3), "town05_long": Design(3, 10, 3)}


def paper_design_mde(
    components: dict[str, VarianceComponents] | VarianceComponents | None = None,
    design: dict[str, Design] | None = None,
    *,
    power: float = POWER,
    alpha: float = ALPHA,
) -> dict[str, float]:
    """The expected DS MDE per route set of the paper profile's design (3 training seeds ×
    32 Short + 10 Long routes × 3 repetitions), from ``components`` (one set for all route
    sets, or per route set; default :data:`DEFAULT_COMPONENTS`). With a results folder, pass
    ``report.comparisons.components_from_results(folder, route_set)`` per set."""
    design = design or PAPER_DESIGN
    out = {}
    for route_set, d in design.items():
        if isinstance(components, dict):
            c = components.get(route_set, DEFAULT_COMPONENTS)
        else:
            c = components or DEFAULT_COMPONENTS
        out[route_set] = planned_mde(d.n_routes, d.n_reps, d.n_seeds, c, power=power, alpha=alpha)
    return out
