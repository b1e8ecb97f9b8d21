"""The paired statistics of the report (cogtf_bench/report/significance.py): bootstrap CIs on
constructed cases with a known answer, the MDE against simulated power, the design choice."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cogtf_bench.report import significance as sig
from cogtf_bench.report.significance import VarianceComponents


def simulate(rng: np.random.Generator, components: VarianceComponents, shape: tuple[int, int, int],
             delta: float) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """A (row, baseline) pair of the module's model: each component's variance split evenly
    between the two rows, so the difference has exactly the given components."""
    n_seeds, n_routes, n_reps = shape
    level = rng.uniform(20, 80, (1, n_routes, 1))  # routes differ in difficulty: paired away

    def one() -> np.ndarray:
        h = 1 / math.sqrt(2)
        return (level + rng.normal(0, components.sd_seed * h, (n_seeds, 1, 1))
                + rng.normal(0, components.sd_route * h, (1, n_routes, 1))
                + rng.normal(0, components.sd_interaction * h, (n_seeds, n_routes, 1))
                + rng.normal(0, components.sd_rep * h, shape))  # fmt: skip

    return one() + delta, one()


def ci_rates(components: VarianceComponents, shape: tuple[int, int, int], delta: float,
             datasets: int) -> tuple[float, float]:  # fmt: skip
    """(coverage of the true delta, share separated from 0) over simulated datasets."""
    covered = separated = 0
    for i in range(datasets):
        row, base = simulate(np.random.default_rng(1000 + i), components, shape, delta)
        e = sig.paired_bootstrap_ci(row, base, n_boot=2000, seed=i)
        covered += e.low <= delta <= e.high
        separated += e.separated
    return covered / datasets, separated / datasets


def test_t_quantiles_match_the_tables():
    for df, expected in ((1, 12.7062), (2, 4.3027), (7, 2.3646), (30, 2.0423), (math.inf, 1.9600)):
        assert sig.t_quantile(0.975, df) == pytest.approx(expected, abs=1e-4)
    assert sig.t_quantile(0.8, 7) == pytest.approx(0.8960, abs=1e-4)
    assert sig.t_quantile(0.025, 7) == pytest.approx(-2.3646, abs=1e-4)
    assert sig.t_cdf(sig.t_quantile(0.0057, 3.4), 3.4) == pytest.approx(0.0057, abs=1e-9)


def test_a_row_equal_to_the_baseline_is_covered_at_the_nominal_rate():
    # The quick design (8 routes, 1 seed) and a 3-seed design with every component.
    quick = VarianceComponents(sd_route=30.0)
    coverage, separated = ci_rates(quick, (1, 8, 1), 0.0, 200)
    assert 0.90 <= coverage <= 0.99 and separated == pytest.approx(1 - coverage)
    full = VarianceComponents(sd_route=20.0, sd_seed=8.0, sd_interaction=5.0, sd_rep=10.0)
    coverage, _ = ci_rates(full, (3, 10, 2), 0.0, 200)
    assert 0.90 <= coverage <= 0.99


def test_a_shifted_row_is_separated_and_the_estimate_is_the_paired_mean():
    rng = np.random.default_rng(0)
    row, base = simulate(rng, VarianceComponents(sd_route=10.0), (1, 8, 1), 40.0)
    e = sig.paired_bootstrap_ci(row, base)
    assert e.estimate == pytest.approx(float(np.mean(row - base)))
    assert e.separated and 0 < e.low < e.estimate < e.high
    assert (e.n_seeds, e.n_routes, e.n_reps) == (1, 8, 1.0)
    assert sig.paired_bootstrap_ci(row, base) == e  # deterministic from the fixed seed
    below = sig.paired_bootstrap_ci(base, row)
    assert below.separated and below.high < 0


def test_only_paired_runs_count_and_few_routes_give_no_interval():
    row = np.array([[[10.0], [20.0], [30.0], [40.0], [50.0], [60.0], [70.0]]])
    base = row - 5.0
    base[0, 6, 0] = np.nan  # route 6 only in the row: left out
    row[0, 0, 0] += 100.0  # a route that differs by 105 keeps the estimate honest
    e = sig.paired_bootstrap_ci(row, base)
    assert e.n_routes == 6 and e.estimate == pytest.approx((105 + 5 * 5) / 6)
    few = sig.paired_bootstrap_ci(row[:, :3], base[:, :3])
    assert few.low is None and not few.separated and few.text() == f"{few.estimate:+.2f} [n/a]"


def test_a_rate_is_the_ratio_of_totals():
    violations = np.array([[[1.0], [0.0], [2.0], [0.0], [1.0], [0.0]]])
    km = np.array([[[0.5], [1.0], [0.5], [2.0], [1.0], [1.0]]])
    e = sig.paired_bootstrap_ci(violations, np.zeros_like(violations), row_den=km,
                                baseline_den=km)  # fmt: skip
    assert e.estimate == pytest.approx(4.0 / 6.0)  # 4 violations over 6 km, against 0


def test_the_mde_has_80_percent_power_in_simulation():
    # One seed, 8 routes: the report's bootstrap CI at the true difference = MDE separates
    # ≈ 80 % of the datasets.
    quick = VarianceComponents(sd_route=30.0)
    mde = sig.minimum_detectable_difference(30.0, 8)
    _, power = ci_rates(quick, (1, 8, 1), mde, 300)
    assert 0.72 <= power <= 0.88
    # Several seeds and repetitions: the formula's standard error is the simulated spread of
    # the mean difference, and its power ≈ 0.8.
    full = VarianceComponents(sd_route=20.0, sd_seed=8.0, sd_interaction=5.0, sd_rep=10.0)
    means = [np.mean(np.subtract(*simulate(np.random.default_rng(i), full, (3, 10, 2), 0.0)))
             for i in range(3000)]  # fmt: skip
    assert float(np.std(means)) == pytest.approx(
        math.sqrt(full.variance_of_mean(10, 2, 3)), rel=0.05
    )
    mde = sig.planned_mde(10, 2, 3, full)
    _, power = ci_rates(full, (3, 10, 2), mde, 200)
    assert 0.70 <= power <= 0.90
    # More of anything never makes the MDE larger; a smaller power or a larger alpha smaller.
    assert sig.planned_mde(16, 1, 1, full) < sig.planned_mde(8, 1, 1, full)
    assert sig.planned_mde(8, 2, 1, full) < sig.planned_mde(8, 1, 1, full)
    assert sig.planned_mde(8, 1, 1, full, power=0.5) < sig.planned_mde(8, 1, 1, full)


def test_components_are_recovered_from_a_large_run():
    truth = VarianceComponents(sd_route=20.0, sd_seed=8.0, sd_interaction=6.0, sd_rep=10.0)
    estimates = [sig.estimate_components(np.subtract(*simulate(np.random.default_rng(i), truth,
                                                              (5, 40, 3), 0.0)))
                 for i in range(40)]  # fmt: skip
    for name, tolerance in (("sd_route", 0.1), ("sd_seed", 0.25), ("sd_interaction", 0.2),
                            ("sd_rep", 0.05)):  # fmt: skip
        value = math.sqrt(np.mean([getattr(e, name) ** 2 for e in estimates]))
        assert value == pytest.approx(getattr(truth, name), rel=tolerance), name
    one_seed = sig.estimate_components(np.array([[[1.0], [5.0], [3.0], [7.0]]]))
    assert one_seed.sd_route == pytest.approx(float(np.std([1, 5, 3, 7], ddof=1)))
    assert one_seed.measured == ("route",)


def test_the_design_choice_is_the_cheapest_that_meets_the_target():
    c = sig.DEFAULT_COMPONENTS
    limits = {"seconds_per_route": 13.0, "max_routes": 32, "max_reps": 3, "max_seeds": 3,
              "workers": 2, "train_seconds": 600.0}  # fmt: skip
    design, mde = sig.choose_design(c, target=30.0, **limits)
    assert mde <= 30.0 and mde == pytest.approx(sig.planned_mde(design.n_routes, design.n_reps,
                                                                design.n_seeds, c))  # fmt: skip
    cost = design.seconds(13.0, 2, 600.0)
    for other in sig.designs(32, 3, 3):
        if sig.planned_mde(other.n_routes, other.n_reps, other.n_seeds, c) <= 30.0:
            assert other.seconds(13.0, 2, 600.0) >= cost
    # Where seeds and repetitions both shrink the spread (no seed variance, route × seed and
    # repetition variance): free training buys a seed, costly training a repetition instead.
    split = VarianceComponents(sd_route=5.0, sd_interaction=20.0, sd_rep=20.0)
    eight = {**limits, "max_routes": 8}
    free, _ = sig.choose_design(split, target=30.0, **{**eight, "train_seconds": 0.0})
    costly, _ = sig.choose_design(split, target=30.0, **{**eight, "train_seconds": 1e5})
    assert (free.n_seeds, free.n_reps) == (2, 1) and (costly.n_seeds, costly.n_reps) == (1, 2)
    with pytest.raises(sig.DesignError, match="smallest MDE is"):
        sig.choose_design(c, target=5.0, **limits)
    budget, budget_mde = sig.choose_design(c, budget_s=cost, **limits)
    assert budget.seconds(13.0, 2, 600.0) <= cost and budget_mde <= mde
    with pytest.raises(sig.DesignError, match="raise the budget"):
        sig.choose_design(c, budget_s=10.0, **limits)


def test_what_more_buys_lists_each_lever():
    lines = sig.what_more_buys(sig.Design(1, 8, 1), sig.DEFAULT_COMPONENTS, 32)
    labels = [what for what, _, _ in lines]
    assert labels == ["this design", "16 routes", "all 32 routes", "2 repetitions",
                      "2 training seeds", "3 training seeds"]  # fmt: skip
    mdes = dict((what, mde) for what, _, mde in lines)
    assert mdes["all 32 routes"] < mdes["16 routes"] < mdes["this design"]
    # The defaults hold no repetition variance: a repetition buys nothing there.
    assert mdes["2 repetitions"] == pytest.approx(mdes["this design"])


def test_the_paper_design_is_limited_by_its_three_seeds():
    paper = sig.paper_design_mde()
    assert set(paper) == {"town05_short", "town05_long"}
    assert paper["town05_short"] == pytest.approx(sig.planned_mde(32, 3, 3, sig.DEFAULT_COMPONENTS))
    assert paper["town05_long"] == pytest.approx(sig.planned_mde(10, 3, 3, sig.DEFAULT_COMPONENTS))
    # The defaults are the documented quick numbers.
    c = sig.DEFAULT_COMPONENTS
    assert c.sd_seed == pytest.approx(math.sqrt(2) * 5.78, abs=0.01) and c.sd_route == 30.0
    # With 32 routes the seed term dominates: the MDE is that of a t-test on 3 seed means
    # (2 df), not the smaller one Satterthwaite's df would promise.
    seeds_alone = (sig.t_quantile(0.975, 2) + sig.t_quantile(0.8, 2)) * c.sd_seed / math.sqrt(3)
    assert paper["town05_short"] == pytest.approx(seeds_alone, rel=0.01)
    assert paper["town05_short"] < sig.planned_mde(8, 1, 1, c) < sig.planned_mde(8, 1, 2, c)
    # Less route noise never makes the MDE larger, more never smaller.
    by_route_std = [sig.planned_mde(32, 3, 3, VarianceComponents(sd, c.sd_seed)) for sd in
                    (0.0, 10.0, 30.0, 60.0, 90.0)]  # fmt: skip
    assert all(b >= a - 0.05 for a, b in zip(by_route_std, by_route_std[1:], strict=False))
    assert by_route_std[-1] > by_route_std[0] + 5
    quiet = sig.paper_design_mde({"town05_short": VarianceComponents(10.0, 2.0)})
    assert quiet["town05_short"] < paper["town05_short"]
    assert quiet["town05_long"] == paper["town05_long"]  # not given: the defaults
