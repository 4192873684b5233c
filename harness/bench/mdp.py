"""``harness bench mdp2d`` and ``harness bench mdp3d``: chapter 6's grid MDPs, timed.

mdp2d: §6.1's problem (1600 states × 8 actions) solved by the compiled policy iteration of
:mod:`harness.plan.mdp`, from scratch each time (the reward rebuilt from the intruders), median
of ``repeats`` solves; beside it our modified PI and Gauss-Seidel, quantecon's ``DiscreteDP``
policy iteration and modified PI on the same matrices (sparse state-action-pair form and
dense), and pymdptoolbox's ``PolicyIteration`` when importable (the ``bench`` extra). The
other libraries are timed on their solve only; building their matrices is not counted.

mdp3d: §6.2's problem (2.25 M states × 9 actions) by the compiled Gauss-Seidel, median of
``repeats`` solves from scratch (the numba compilation excluded: one warm-up solve), with the
sweeps, the Bellman residual, the implied error bound ``residual / (1 − γ)`` against the value
range, and the peak of traced memory; beside it plain numpy value iteration run for a capped
number of sweeps and extrapolated to the sweeps its error bound needs.

Both then print one more line: the encounter mode's time per plan
(:func:`encounter_plan_times`): a handful of ``ch4_geometry``-class encounters (the
campaign generator's defaults, built by ``harness.campaign.mdp_encounters``: the campaign
package imports this one) flown through the runner with ``planner: {type: mdp}`` or
``{type: mdp3d}`` alone, the median and largest wall time of the planner's solves (each one
a plan: placing, building, solving and cutting the path) read from the pilot's
``PlannerTiming``; the compiled kernels are loaded when the planner is built, outside the
timing. Importable for a cross-method bench.
"""

import math
import os
import resource
import time
import tracemalloc
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import partial
from typing import Any, TypeVar

import numpy as np
import scipy.sparse
from rich.console import Console

from harness.plan.mdp import GridMdp, thesis_2d_problem, thesis_3d_problem
from harness.run.runner import run_scenario
from harness.scenario.model import Scenario

TARGET_2D_S = 2e-3  # [s] median solve of §6.1's problem
TARGET_3D_S = 0.3  # [s] median solve of §6.2's problem
TARGET_3D_REL = 1e-4  # error against the value range
TARGET_3D_MB = 1000.0
VI_SWEEPS = 30  # capped sweeps of plain numpy value iteration (3-D)

T = TypeVar("T")


def _median_s(run: Callable[[], T], repeats: int) -> tuple[float, float, T]:
    """Median wall time [s], median process CPU time [s] (less sensitive to other jobs on
    the machine; single-threaded code only) and the last result, after one warm-up run."""
    out = run()  # warm-up: compiles or loads the numba kernels
    walls, cpus = [], []
    for _ in range(repeats):
        c0, t0 = time.process_time(), time.perf_counter()
        out = run()
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
    return float(np.median(walls)), float(np.median(cpus)), out


def _quantecon(mdp: GridMdp, dense: bool) -> Any:
    from quantecon.markov import DiscreteDP  # the test extra

    n_s, n_a = mdp.n_states, mdp.actions.n_actions
    R = mdp.reward_matrix()
    mats = mdp.transition_matrices()
    if dense:
        Q = np.stack([m.toarray() for m in mats], axis=1)  # (S, A, S)
        return DiscreteDP(R, Q, mdp.gamma)
    Q = scipy.sparse.vstack(mats, format="csr")
    return DiscreteDP(
        R.T.ravel(), Q, mdp.gamma, np.tile(np.arange(n_s), n_a), np.repeat(np.arange(n_a), n_s)
    )


def bench_mdp2d(console: Console, repeats: int = 20, encounters: Sequence[Scenario] = ()) -> int:
    """Run ``harness bench mdp2d`` and print its table, and the encounter mode's line when
    ``encounters`` are given (:func:`encounter_plan_times`); returns the exit code."""
    mdp = thesis_2d_problem()
    rows: list[tuple[str, float, float, int, np.ndarray]] = []
    for method in ("policy_iteration", "modified_policy_iteration", "gauss_seidel"):
        wall, cpu, sol = _median_s(partial(mdp.solve, method), repeats)
        rows.append((f"ours {method}", wall, cpu, sol.iterations, sol.policy))
    t0 = time.perf_counter()
    mdp.transition_matrices()
    mdp.reward_matrix()
    build_s = time.perf_counter() - t0
    slow = max(3, repeats // 4)
    try:
        for dense in (False, True):
            ddp = _quantecon(mdp, dense)
            kind = "dense" if dense else "sparse"
            for method, label in (("policy_iteration", "PI"), ("modified_policy_iteration", "MPI")):
                wall, cpu, res = _median_s(partial(ddp.solve, method=method), slow)
                rows.append((f"quantecon {label} ({kind})", wall, cpu, res.num_iter, res.sigma))
        quantecon_note = ""
    except ImportError:
        quantecon_note = "quantecon: not measured (not importable; pip install 'harness[test]')"
    try:
        import mdptoolbox.mdp  # optional: pip install 'harness[bench]'
    except ImportError:
        toolbox_note = "pymdptoolbox PolicyIteration: not measured (not importable)"
    else:
        mats = mdp.transition_matrices()
        R = mdp.reward_matrix()

        def toolbox() -> Any:
            pi = mdptoolbox.mdp.PolicyIteration(mats, R, mdp.gamma, max_iter=1000)
            pi.run()
            return pi

        wall, cpu, pi = _median_s(toolbox, slow)
        rows.append(("pymdptoolbox PI (sparse)", wall, cpu, pi.iter, np.asarray(pi.policy)))
        toolbox_note = ""
    base, base_cpu, ref = rows[0][1], rows[0][2], rows[0][4]
    console.print(
        f"§6.1 problem: {mdp.n_states} states × {mdp.actions.n_actions} actions, γ = {mdp.gamma}; "
        f"median of {repeats} solves (ours; others {slow}), each from the intruders; "
        f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs"
    )
    console.print(f"{'':34s}  {'wall':>10s} {'(ratio)':>9s}  {'CPU':>10s} {'(ratio)':>9s}")
    for name, wall, cpu, iters, policy in rows:
        agree = "same policy" if np.array_equal(policy, ref) else f"{np.sum(policy != ref)} differ"
        console.print(
            f"{name:34s}: {wall * 1e3:7.2f} ms ({wall / base:7.1f}×) {cpu * 1e3:7.2f} ms "
            f"({cpu / base_cpu:7.1f}×), {iters} iterations, {agree}"
        )
    console.print(
        f"building the sparse matrices and R(s, a) for the others: {build_s * 1e3:.1f} ms"
    )
    for note in (quantecon_note, toolbox_note):
        if note:
            console.print(note)
    verdict = "met" if base <= TARGET_2D_S else "NOT met"
    console.print(
        f"aim: ours PI median wall ≤ {TARGET_2D_S * 1e3:g} ms → {verdict} "
        f"(median CPU {base_cpu * 1e3:.2f} ms)"
    )
    if encounters:
        times = encounter_plan_times("mdp", encounters)
        console.print(times.line(ENCOUNTER_TARGET_S["mdp"]))
    return 0


def _numpy_vi_capped(mdp: GridMdp, V_star: np.ndarray, sweeps: int) -> tuple[float, float, float]:
    """Plain numpy value iteration, ``sweeps`` Jacobi sweeps: seconds per sweep, its error
    ‖V_k − V*‖ after them, and the peak traced memory [MB]."""
    tracemalloc.start()
    r = mdp.state_reward()
    targets = mdp.outcome_targets()
    K, g, gamma = mdp.actions.kernel, mdp.goal_state, mdp.gamma
    V = np.zeros(mdp.n_states)
    t0 = time.perf_counter()
    for _ in range(sweeps):
        Q = K @ (r + gamma * V)[targets]  # (A, S)
        Q[:, g] = 0.0
        V = Q.max(axis=0)
    per_sweep = (time.perf_counter() - t0) / sweeps
    peak = tracemalloc.get_traced_memory()[1] / 1e6
    tracemalloc.stop()
    return per_sweep, float(np.abs(V - V_star).max()), peak


def bench_mdp3d(console: Console, repeats: int = 10, encounters: Sequence[Scenario] = ()) -> int:
    """Run ``harness bench mdp3d`` and print its table, and the encounter mode's line when
    ``encounters`` are given (:func:`encounter_plan_times`); returns the exit code."""
    mdp = thesis_3d_problem()
    lines = []
    ok = True
    V_star = None
    for dtype in (np.float64, np.float32):
        wall, cpu, sol = _median_s(partial(mdp.solve, "gauss_seidel", dtype=dtype), repeats)
        tracemalloc.start()
        mdp.solve("gauss_seidel", dtype=dtype)
        peak = tracemalloc.get_traced_memory()[1] / 1e6
        tracemalloc.stop()
        V = np.asarray(sol.values, dtype=np.float64)
        if V_star is None:
            V_star = V
        span = float(V_star.max() - V_star.min())
        bound = sol.residual / (1.0 - mdp.gamma)
        err = float(np.abs(V - V_star).max())
        rel = max(bound, err) / span
        met = wall <= TARGET_3D_S and rel <= TARGET_3D_REL and peak <= TARGET_3D_MB
        ok &= met if dtype is np.float64 else True
        lines.append(
            f"ours gauss_seidel {np.dtype(dtype).name:7s}: median {wall * 1e3:7.1f} ms wall "
            f"({cpu * 1e3:.1f} ms CPU), "
            f"{sol.iterations} sweep(s) + 1 residual pass, Bellman residual {sol.residual:.2e}, "
            f"error ≤ {rel:.1e} of the value range ({span:.1f}), peak traced memory "
            f"{peak:.0f} MB → {'met' if met else 'NOT met'}"
        )
    assert V_star is not None
    per_sweep, err, vi_peak = _numpy_vi_capped(mdp, V_star, VI_SWEEPS)
    span = float(V_star.max() - V_star.min())
    # Jacobi value iteration from 0: ‖V_k − V*‖ ≤ γ^k ‖V*‖ (the sink row converges like that)
    need = math.ceil(
        math.log(TARGET_3D_REL * span / float(np.abs(V_star).max())) / math.log(mdp.gamma)
    )
    console.print(
        f"§6.2 problem: {mdp.n_states} states × {mdp.actions.n_actions} actions, γ = {mdp.gamma}; "
        f"median of {repeats} solves, each from the intruders (compilation excluded); "
        f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs"
    )
    for line in lines:
        console.print(line)
    console.print(
        f"plain numpy value iteration: {per_sweep * 1e3:.1f} ms a sweep ({VI_SWEEPS} run, error "
        f"{err / span:.2e} of the range after them, peak traced memory {vi_peak:.0f} MB); "
        f"γ^k ‖V*‖ ≤ {TARGET_3D_REL:g} × range needs k = {need} sweeps → about "
        f"{need * per_sweep:.0f} s extrapolated (not run)"
    )
    rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    console.print(f"process peak resident memory {rss_mb:.0f} MB (includes numpy value iteration)")
    console.print(
        f"aim: median ≤ {TARGET_3D_S:g} s, error ≤ {TARGET_3D_REL:g} of the range, "
        f"≤ {TARGET_3D_MB:g} MB → {'met' if ok else 'NOT met'}"
    )
    if encounters:
        times = encounter_plan_times("mdp3d", encounters)
        console.print(times.line(ENCOUNTER_TARGET_S["mdp3d"]))
    return 0


# -- the encounter mode, per plan -------------------------------------------------------------
ENCOUNTER_TARGET_S = {"mdp": 0.020, "mdp3d": 0.150}  # [s] median wall time per plan


@dataclass(frozen=True)
class PlanTimes:
    """Time per plan of a planner over encounters.

    Attributes
    ----------
    planner : str
        ``mdp`` or ``mdp3d``.
    solve_wall_s : list of float
        Every plan's wall time [s].
    min_separation_m : list of float
        Each encounter's least 3-D separation [m].
    """

    planner: str
    solve_wall_s: list[float] = field(default_factory=list)
    min_separation_m: list[float] = field(default_factory=list)

    @property
    def median_s(self) -> float:
        """Median wall time per plan [s] (nan without plans)."""
        return float(np.median(self.solve_wall_s)) if self.solve_wall_s else float("nan")

    @property
    def max_s(self) -> float:
        """Largest wall time of a plan [s] (nan without plans)."""
        return float(np.max(self.solve_wall_s)) if self.solve_wall_s else float("nan")

    def line(self, target_s: float) -> str:
        """One line: plans, median and largest time per plan, separations, the verdict."""
        verdict = "met" if self.median_s <= target_s else "NOT met"
        seps = ", ".join(f"{d:.0f}" for d in self.min_separation_m)
        return (
            f"encounter mode ({{type: {self.planner}}} alone, {len(self.min_separation_m)} "
            f"ch4_geometry encounters): {len(self.solve_wall_s)} plans, median "
            f"{self.median_s * 1e3:.1f} ms, max {self.max_s * 1e3:.1f} ms wall per plan "
            f"(aim ≤ {target_s * 1e3:g} ms → {verdict}); least separations {seps} m"
        )


def encounter_plan_times(planner: str, scenarios: Sequence[Scenario]) -> PlanTimes:
    """Fly ``scenarios`` (each with the ownship's planner section ``{type: planner}`` alone:
    ``harness.campaign.mdp_encounters.ch4_scenarios``) and collect every plan's wall time and
    each one's least separation (module docstring)."""
    out = PlanTimes(planner)
    for scenario in scenarios:
        result = run_scenario(scenario, "", None)
        for timing in result.planner_timing.values():
            out.solve_wall_s.extend(timing.solve_wall_s)
        out.min_separation_m.append(min(p.min_3d_m for p in result.summary.pairs))
    return out
