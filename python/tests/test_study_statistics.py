"""Every statistic of summary.json recomputed from runs.csv with numpy and scipy (docs/studies.md,
"Statistics"): the controllers' statistics and divergence CIs, the bootstrap CIs and their Monte
Carlo errors (by replaying the documented random stream), the all-runs and finished-runs
comparisons, McNemar, Holm, and the warnings. Studies: one with some divergences (BSMC under a
drawn pitch disturbance), one where NTSMC always diverges, one of 3 runs."""
import functools
import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

scipy_stats = pytest.importorskip("scipy.stats")

ROOT = Path(__file__).resolve().parents[2]
CLI = os.environ.get("UUVTRACK_CLI", str(ROOT / "build" / "uuvtrack"))
SCENARIO = ROOT / "scenarios" / "paper" / "condition1.yaml"
Z = 1.959963984540054
B = 200


def run_study(tmp, name, controllers, runs, vary, sets, expect_exit):
    study = tmp / f"{name}.yaml"
    lines = [f"scenario: {SCENARIO}", f"controllers: [{', '.join(controllers)}]",
             f"runs: {runs}", "seed: 3", "vary:"] + [f"  - {v}" for v in vary]
    study.write_text("\n".join(lines) + "\n")
    out = tmp / name
    args = [CLI, "study", str(study), "--out", str(out), "--no-plots", "--bootstrap", str(B)]
    for s in sets:
        args += ["--set", s]
    r = subprocess.run(args, capture_output=True, text=True)
    assert r.returncode == expect_exit, r.stderr
    return out, r


@pytest.fixture(scope="module")
def partial(tmp_path_factory):
    """60 runs, 3 controllers; BSMC diverges in a few (the pitch disturbance is drawn)."""
    return run_study(tmp_path_factory.mktemp("partial"), "partial", ["fdo-ntsmc", "ntsmc", "bsmc"],
                     60, ['{key: "disturbance.delta[3]", uniform: [0, 8]}',
                          "{key: vehicle.m, uniform: [0.8, 1.2], relative: true}"],
                     ["disturbance.delta[3]=0", "simulation.horizon=1.5"], 3)


@pytest.fixture(scope="module")
def always(tmp_path_factory):
    """8 runs under a constant 10 rad/s^2 pitch disturbance: NTSMC diverges in every one."""
    return run_study(tmp_path_factory.mktemp("always"), "always", ["fdo-ntsmc", "ntsmc"], 8,
                     ["{key: vehicle.m, uniform: [0.8, 1.2], relative: true}"],
                     ["disturbance.delta[3]=10", "simulation.horizon=2"], 3)


@pytest.fixture(scope="module")
def three(tmp_path_factory):
    return run_study(tmp_path_factory.mktemp("three"), "three", ["fdo-ntsmc", "ntsmc"], 3,
                     ["{key: vehicle.m, uniform: [0.8, 1.2], relative: true}"],
                     ["simulation.horizon=1"], 0)


# --- runs.csv ----------------------------------------------------------------------------------

def load(folder):
    import csv
    with open(folder / "runs.csv") as f:
        rows = list(csv.DictReader(f))
    summary = json.loads((folder / "summary.json").read_text())
    return rows, summary


def values(rows, controller, column, finished_only=True):
    """(index -> value) of a controller; +inf for a diverged run unless finished_only."""
    out = {}
    for r in rows:
        if r["controller"] != controller:
            continue
        if r["status"] != "ok":
            if not finished_only:
                out[int(r["index"])] = math.inf
            continue
        if column in ("IAE_sum_position", "IAE_sum_attitude"):
            parts = ["x", "y", "z"] if column.endswith("position") else ["phi", "theta", "psi"]
            cells = [r[f"IAE_{p}"] for p in parts if f"IAE_{p}" in r]
            out[int(r["index"])] = math.nan if "" in cells else sum(float(c) for c in cells)
        else:
            out[int(r["index"])] = float(r[column]) if r[column] != "" else math.nan
    return out


def column_of(metric, dof):
    return f"{metric}_{dof}"


# --- the bootstrap's random stream, replayed -----------------------------------------------------

M32, M64 = (1 << 32) - 1, (1 << 64) - 1


def seed_seq(values, n):
    """std::seed_seq::generate of the 32-bit `values` into n words (the C++ standard's
    algorithm)."""
    b = [0x8B8B8B8B] * n
    s = len(values)
    t = 11 if n >= 623 else 7 if n >= 68 else 5 if n >= 39 else 3 if n >= 7 else (n - 1) // 2
    p, q = (n - t) // 2, (n - t) // 2 + t
    m = max(s + 1, n)

    def tt(x):
        return x ^ (x >> 27)
    for k in range(m):
        r1 = (1664525 * tt(b[k % n] ^ b[(k + p) % n] ^ b[(k - 1) % n])) & M32
        r2 = (r1 + (s if k == 0 else (k % n + values[k - 1]) if k <= s else k % n)) & M32
        b[(k + p) % n] = (b[(k + p) % n] + r1) & M32
        b[(k + q) % n] = (b[(k + q) % n] + r2) & M32
        b[k % n] = r2
    for k in range(m, m + n):
        r3 = (1566083941 * tt((b[k % n] + b[(k + p) % n] + b[(k - 1) % n]) & M32)) & M32
        r4 = (r3 - k % n) & M32
        b[(k + p) % n] ^= r3
        b[(k + q) % n] ^= r4
        b[k % n] = r4
    return b


class MT19937_64:
    N, M, A = 312, 156, 0xB5026F5AA96619E9
    UPPER, LOWER = (M64 << 31) & M64, (1 << 31) - 1

    def __init__(self, words32):
        self.x = [words32[2 * i] | (words32[2 * i + 1] << 32) for i in range(self.N)]
        self.i = self.N

    def next(self):
        if self.i >= self.N:
            x = self.x
            for k in range(self.N):
                y = (x[k] & self.UPPER) | (x[(k + 1) % self.N] & self.LOWER)
                x[k] = x[(k + self.M) % self.N] ^ (y >> 1) ^ (self.A if y & 1 else 0)
            self.i = 0
        y = self.x[self.i]
        self.i += 1
        y ^= (y >> 29) & 0x5555555555555555
        y ^= (y << 17) & 0x71D67FFFEDA60000
        y ^= (y << 37) & 0xFFF7EEE000000000
        return (y ^ (y >> 43)) & M64


@functools.lru_cache(maxsize=None)
def bootstrap_counts(n, resamples, seed):
    """Per resample, how often each index of the sorted values is drawn: the generator
    random_stream(seed, 0, Bootstrap = 5), Lemire's multiply-and-reject on 32-bit halves, low
    half first."""
    rng = MT19937_64(seed_seq([seed & M32, seed >> 32, 0, 0, 5], 624))
    threshold = ((1 << 32) - n) % n
    halves = []
    picks = []
    while len(picks) < n * resamples:
        if not halves:
            w = rng.next()
            halves = [w >> 32, w & M32]  # popped from the end: low half first
        m = halves.pop() * n
        if (m & M32) >= threshold:
            picks.append(m >> 32)
    return np.array([np.bincount(picks[r * n:(r + 1) * n], minlength=n)
                     for r in range(resamples)])


def interval_and_mc_se(stats):
    stats = np.sort(stats)
    ci, se = [], []
    for q in (0.025, 0.975):
        spread = math.sqrt(len(stats) * q * (1 - q)) / len(stats)
        ci.append(np.percentile(stats, 100 * q))
        se.append(0.5 * (np.percentile(stats, 100 * min(1, q + spread))
                         - np.percentile(stats, 100 * max(0, q - spread))))
    return ci, se


def bootstrap(x, seed, statistics):
    xs = np.sort(np.asarray(x))
    counts = bootstrap_counts(len(xs), B, seed)
    out = {}
    for name in statistics:
        if name == "mean":
            stats = counts @ xs / len(xs)
        else:
            level = {"median": 50, "p95": 95}[name]
            stats = np.array([np.percentile(np.repeat(xs, c), level) for c in counts])
        out[name] = interval_and_mc_se(stats)
    return out


# --- the tests and estimates, independently --------------------------------------------------

def wilcoxon_exact(d):
    """Two-sided exact signed-rank p over every sign pattern of the midranks (integer counts)."""
    d = d[d != 0]
    r2 = np.rint(2 * scipy_stats.rankdata(np.abs(d))).astype(int)
    w2 = int(r2[d > 0].sum())
    count = [0] * (int(r2.sum()) + 1)
    count[0] = 1
    for w in r2:
        for s in range(len(count) - 1, w - 1, -1):
            count[s] += count[s - w]
    lo, hi = sum(count[:w2 + 1]), sum(count[w2:])
    return min(1.0, 2 * min(lo, hi) / 2 ** len(d))


def wilcoxon(d):
    """(p, method, zeros, rank-biserial) as docs/studies.md defines them."""
    zeros = int(np.sum(d == 0))
    nz = d[d != 0]
    if len(nz) == 0:
        return 1.0, "none", zeros, 0.0
    r = scipy_stats.rankdata(np.abs(nz))
    w_plus, w_minus = r[nz > 0].sum(), r[nz < 0].sum()
    biserial = (w_plus - w_minus) / (w_plus + w_minus)
    if len(nz) <= 50:
        return wilcoxon_exact(nz), "exact", zeros, biserial
    p = scipy_stats.wilcoxon(nz, zero_method="wilcox", correction=True, method="approx").pvalue
    return p, "normal", zeros, biserial


def signed_rank_critical(n):
    """The largest c with P(W+ <= c) <= 0.025 for n untied differences, or -1."""
    if n <= 50:
        count = [0] * (n * (n + 1) // 2 + 1)
        count[0] = 1
        for w in range(1, n + 1):
            for s in range(len(count) - 1, w - 1, -1):
                count[s] += count[s - w]
        cumulative, c = 0, -1
        for s, k in enumerate(count):
            cumulative += k
            if cumulative / 2 ** n > 0.025:
                break
            c = s
        return c
    mu, sd = n * (n + 1) / 4, math.sqrt(n * (n + 1) * (2 * n + 1) / 24)
    return math.floor(mu - 0.5 - Z * sd)


def hodges_lehmann(d):
    d = np.sort(d)
    i, j = np.triu_indices(len(d))
    walsh = np.sort((d[i] + d[j]) * 0.5)
    c = signed_rank_critical(len(d))
    ci = [walsh[c], walsh[len(walsh) - 1 - c]] if c >= 0 else [None, None]
    return np.median(walsh), ci


def wilson(share, n):
    centre = (share + Z * Z / (2 * n)) / (1 + Z * Z / n)
    half = Z * math.sqrt(share * (1 - share) / n + Z * Z / (4 * n * n)) / (1 + Z * Z / n)
    return [max(0.0, centre - half), min(1.0, centre + half)]


def clopper_pearson(k, n):
    return [0.0 if k == 0 else scipy_stats.beta.ppf(0.025, k, n - k + 1),
            1.0 if k == n else scipy_stats.beta.ppf(0.975, k + 1, n - k)]


def holm(p):
    p = np.asarray(p, float)
    order = np.argsort(p, kind="stable")
    adjusted = np.empty_like(p)
    running = 0.0
    for k, i in enumerate(order):
        running = max(running, min(1.0, (len(p) - k) * p[i]))
        adjusted[i] = running
    return adjusted


def close(actual, expected, rel=1e-9, abs_=1e-12):
    if expected is None or (isinstance(expected, float) and math.isnan(expected)):
        return actual is None
    return actual == pytest.approx(expected, rel=rel, abs=abs_)


def check_interval(actual, expected, **tol):
    assert all(close(a, e, **tol) for a, e in zip(actual, expected)), (actual, expected)


# --- the checks --------------------------------------------------------------------------------

def metric_names(summary_metrics):
    for metric, by_dof in summary_metrics.items():
        for dof, s in by_dof.items():
            yield metric, dof, s


def check_controllers(rows, summary, bootstrap_every=4):
    seed = summary["bootstrap_seed"]
    group = summary["grid_points"][0]
    for k, (name, c) in enumerate(group["controllers"].items()):
        mine = [r for r in rows if r["controller"] == name]
        diverged = sum(r["status"] != "ok" for r in mine)
        assert c["runs"] == len(mine) and c["diverged"] == diverged
        check_interval(c["divergence_rate_ci95"], clopper_pearson(diverged, len(mine)), rel=1e-8)
        for m, (metric, dof, s) in enumerate(metric_names(c["metrics"])):
            x = np.array([v for v in values(rows, name, column_of(metric, dof)).values()
                          if not math.isnan(v)])
            assert s["n"] == len(x)
            if len(x) == 0:
                assert s["mean"] is None
                continue
            assert close(s["mean"], x.mean(), rel=1e-12)
            assert close(s["std"], x.std(ddof=1) if len(x) > 1 else 0.0, rel=1e-9)
            for key, q in (("median", 50), ("p5", 5), ("p95", 95)):
                assert close(s[key], np.percentile(x, q), rel=1e-12), key
            assert s["min"] == x.min() and s["max"] == x.max()
            if metric == "IAE_sum" or m % bootstrap_every == k % bootstrap_every:
                boot = bootstrap(x, seed, ("mean", "median", "p95"))
                for key in ("mean", "median", "p95"):
                    check_interval(s[f"{key}_ci95"], boot[key][0], rel=1e-11)
                    check_interval(s[f"{key}_ci95_mc_se"], boot[key][1], rel=1e-7, abs_=1e-12)


def runs_for_5pct(x):
    """The smallest n >= 2 with t.ppf(0.975, n - 1) s / sqrt(n) <= 0.05 |mean|, by scanning
    every n (None for a mean of 0 or fewer than 2 values)."""
    if len(x) < 2 or x.mean() == 0:
        return None
    s = x.std(ddof=1)
    if s == 0:
        return 2
    normal = math.ceil((Z * s / (0.05 * abs(x.mean()))) ** 2)
    n = np.arange(2, 2 * normal + 100)
    ok = scipy_stats.t.ppf(0.975, n - 1) * s / np.sqrt(n) <= 0.05 * abs(x.mean())
    return int(n[np.argmax(ok)])


def check_runs_needed(rows, summary, folder):
    """Runs for +-5 % of the mean of every metric, and the headline table's column."""
    group = summary["grid_points"][0]
    md = (folder / "summary.md").read_text()
    checked = 0
    for name, c in group["controllers"].items():
        for metric, dof, s in metric_names(c["metrics"]):
            x = np.array([v for v in values(rows, name, column_of(metric, dof)).values()
                          if not math.isnan(v)])
            if len(x) >= 2 and x.std(ddof=1) > 1e5 * 0.05 * abs(x.mean()):
                continue  # more than 4e10 runs: too many to scan
            assert s["runs_for_5pct_of_mean"] == runs_for_5pct(x), (name, metric, dof)
            checked += s["runs_for_5pct_of_mean"] is not None
        headline = c["metrics"]["IAE_sum"]
        row = next(line for line in md.splitlines() if line.startswith(f"| {name} |"))
        cells = [cell.strip() for cell in row.strip("|").split("|")]
        for dof, cell in zip(("position", "attitude"), (cells[4], cells[6])):
            expected = headline[dof]["runs_for_5pct_of_mean"] if dof in headline else None
            assert cell == (str(expected) if expected is not None else "-"), (name, dof, cell)
    assert checked > 0


def check_comparisons(rows, summary, bootstrap_every=6):
    seed = summary["bootstrap_seed"]
    group = summary["grid_points"][0]
    p_family = []
    for pair in group["divergence_pairs"]:
        status = {(r["controller"], int(r["index"])): r["status"] for r in rows}
        idx = sorted(i for (c, i) in status if c == pair["a"])
        only_a = sum(status[(pair["a"], i)] != "ok" and status[(pair["b"], i)] == "ok" for i in idx)
        only_b = sum(status[(pair["a"], i)] == "ok" and status[(pair["b"], i)] != "ok" for i in idx)
        assert (pair["a_only_diverged"], pair["b_only_diverged"]) == (only_a, only_b)
        expected = 1.0 if only_a + only_b == 0 else \
            scipy_stats.binomtest(only_a, only_a + only_b, 0.5).pvalue
        assert close(pair["mcnemar_p"], expected, rel=1e-9)
        p_family.append(pair["mcnemar_p"])
    for k, c in enumerate(group["comparisons"]):
        column = column_of(c["metric"], c["dof"])
        every_a = values(rows, c["a"], column, finished_only=False)
        every_b = values(rows, c["b"], column, finished_only=False)
        keys = [i for i in sorted(every_a) if not math.isnan(every_a[i])
                and not math.isnan(every_b[i])]
        a = np.array([every_a[i] for i in keys])
        b = np.array([every_b[i] for i in keys])
        both_inf = np.isinf(a) & np.isinf(b)
        d = np.where(both_inf, 0.0, a - np.where(both_inf, 0.0, b))
        wins = np.where(a < b, 1.0, np.where(a == b, 0.5, 0.0))
        al = c["all_runs"]
        assert al["n"] == len(a)
        assert close(al["win_rate_a"], wins.mean(), rel=1e-14)
        check_interval(al["win_rate_a_ci95"], wilson(wins.mean(), len(a)), rel=1e-12)
        p, method, zeros, biserial = wilcoxon(d)
        assert (al["wilcoxon_method"], al["zero_differences"]) == (method, zeros)
        assert close(al["wilcoxon_p"], p, rel=1e-9), (c["metric"], c["dof"])
        assert close(al["rank_biserial"], biserial, rel=1e-12)
        # The runs both finished.
        fin = np.isfinite(a) & np.isfinite(b)
        fa, fb = a[fin], b[fin]
        f = c["finished_runs"]
        assert f["n"] == len(fa)
        p_family.append(al["wilcoxon_p"])
        if len(fa) == 0:
            assert f["wilcoxon_p"] is None
            continue
        fd = fa - fb
        fw = np.where(fa < fb, 1.0, np.where(fa == fb, 0.5, 0.0))
        assert close(f["win_rate_a"], fw.mean(), rel=1e-14)
        check_interval(f["win_rate_a_ci95"], wilson(fw.mean(), len(fa)), rel=1e-12)
        p, method, zeros, biserial = wilcoxon(fd)
        assert (f["wilcoxon_method"], f["zero_differences"]) == (method, zeros)
        assert close(f["wilcoxon_p"], p, rel=1e-9)
        assert close(f["rank_biserial"], biserial, rel=1e-12)
        assert close(f["median_difference"], np.median(fd), rel=1e-12)
        hl, hl_ci = hodges_lehmann(fd)
        assert close(f["hodges_lehmann"], hl, rel=1e-12)
        check_interval(f["hodges_lehmann_ci95"], hl_ci, rel=0)
        if c["metric"] == "IAE_sum" or k % bootstrap_every == 0:
            boot = bootstrap(fd, seed, ("median",))["median"]
            check_interval(f["median_difference_ci95"], boot[0], rel=1e-11)
            check_interval(f["median_difference_ci95_mc_se"], boot[1], rel=1e-7, abs_=1e-12)
        p_family.append(f["wilcoxon_p"])
    # Holm over the family: McNemar per pair, then per comparison all-runs and finished p.
    adjusted = iter(holm(p_family))
    for pair in group["divergence_pairs"]:
        assert close(pair["p_holm"], next(adjusted), rel=1e-12)
    for c in group["comparisons"]:
        assert close(c["all_runs"]["p_holm"], next(adjusted), rel=1e-12)
        if c["finished_runs"]["n"]:
            assert close(c["finished_runs"]["p_holm"], next(adjusted), rel=1e-12)
    assert group["tests_in_family"] == len(p_family)


def test_every_statistic_of_a_study_with_some_divergences(partial):
    folder, result = partial
    rows, summary = load(folder)
    assert summary["rows_diverged"] == sum(r["status"] != "ok" for r in rows) > 0
    assert "rows diverged: exit code 3" in result.stderr
    check_controllers(rows, summary)
    check_runs_needed(rows, summary, folder)
    check_comparisons(rows, summary)
    methods = {c["all_runs"]["wilcoxon_method"] for c in summary["grid_points"][0]["comparisons"]}
    assert {"exact", "normal"} <= methods  # both paths are checked


def test_a_controller_that_always_diverges_loses_every_run(always):
    folder, result = always
    rows, summary = load(folder)
    check_controllers(rows, summary)
    check_comparisons(rows, summary)
    group = summary["grid_points"][0]
    ntsmc = group["controllers"]["ntsmc"]
    assert ntsmc["diverged"] == ntsmc["runs"] == 8
    assert ntsmc["divergence_rate"] == 1.0
    assert ntsmc["divergence_rate_ci95"][0] == pytest.approx(0.025 ** (1 / 8), rel=1e-9)
    pair = group["divergence_pairs"][0]
    assert pair["mcnemar_p"] == pytest.approx(2 / 2 ** 8, rel=1e-12)
    headline = [c for c in group["comparisons"] if c["metric"] == "IAE_sum"]
    assert headline
    for c in headline:
        assert c["all_runs"]["win_rate_a"] == 1.0  # fdo-ntsmc wins every run
        assert c["all_runs"]["rank_biserial"] == -1.0
        assert c["all_runs"]["wilcoxon_p"] == pytest.approx(2 / 2 ** 8, rel=1e-12)
        assert c["finished_runs"]["n"] == 0
    md = (folder / "summary.md").read_text()
    assert "| ntsmc | 8 | 100.0 % [63.1, 100.0]" in md
    assert "divergence: fdo-ntsmc only 0, ntsmc only 8" in md
    assert "ntsmc: no run finished" in md
    # summary.md and the console show the headline; the detail is in summary-detail.md.
    detail_header = "| metric | DOF | n | mean |"
    assert "position IAE_sum" in result.stdout and detail_header not in result.stdout
    assert detail_header not in md
    detail = (folder / "summary-detail.md").read_text()
    assert detail_header in detail and "### fdo-ntsmc vs ntsmc (paired" in detail


def test_a_three_run_study_warns(three):
    folder, _ = three
    rows, summary = load(folder)
    check_controllers(rows, summary, bootstrap_every=1)
    check_runs_needed(rows, summary, folder)
    check_comparisons(rows, summary, bootstrap_every=1)
    warnings = summary["warnings"]
    assert any("fdo-ntsmc: 3 finished runs (< 20)" in w for w in warnings)
    assert any("fewer than 6 non-zero differences" in w for w in warnings)
    md = (folder / "summary.md").read_text()
    assert md.startswith("# Study summary\n") and md.index("| controller |") < md.index("Warnings:")
    assert "| metric | DOF |" not in md
    for w in warnings:
        assert f"- {w}\n" in md


def test_bootstrap_below_200_is_refused(tmp_path):
    r = subprocess.run([CLI, "study", str(ROOT / "studies" / "paper-robustness.yaml"), "--out",
                        str(tmp_path / "o"), "--bootstrap", "199", "--runs", "2"],
                       capture_output=True, text=True)
    assert r.returncode == 2
    assert "--bootstrap 199: expected a number of resamples from 200 to" in r.stderr
