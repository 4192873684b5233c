"""Run a campaign on Dask: one task per (encounter, method, seed), rows into Parquet.

By default on a ``dask.distributed`` LocalCluster of one single-threaded worker process per
core (JSBSim is per process); with ``scheduler`` on an existing cluster
(``tcp://HOST:PORT``), whose workers must have the harness installed. Rows already in the
output folder are skipped (resume); each result is durable as it completes
(:mod:`harness.campaign.dataset`); Ctrl-C, SIGTERM or SIGHUP cancel what is left and leave
every finished row written. One campaign at a time writes to a folder (a lock). A run whose
worker process died is not a result: its row has status ``lost`` and a rerun flies it again.
"""

import fcntl
import json
import os
import signal
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from harness.campaign.code import code_version
from harness.campaign.dataset import LOST, ResultWriter, done_keys, read_rows
from harness.campaign.encounters import build_encounters
from harness.campaign.spec import CampaignSpec, EncounterModelSource
from harness.campaign.task import RunTask, error_row, planner_section, run_task
from harness.campaign.tracker import quiet_resource_tracker
from harness.errors import HarnessError
from harness.run.signals import StopFlag

ProgressFn = Callable[[int, int, int], None]  # (done, failed, total) after each row
IN_FLIGHT_PER_WORKER = 4  # tasks submitted ahead per worker


@dataclass(frozen=True)
class CampaignOutcome:
    """What a campaign run did.

    Attributes
    ----------
    total : int
        Runs of the campaign.
    skipped : int
        Runs already in the dataset (resumed).
    done : int
        Runs finished now.
    failed : int
        Of those, runs whose row has an error.
    wall_s : float
        Wall time of the runs [s] (after the cluster started).
    workers : int
        Worker processes that flew at least one run.
    interrupted : bool
        Stopped by Ctrl-C or a stop signal.
    lost : int
        Runs whose worker died for good (status ``lost``: flown again by a rerun).
    retried : int
        Runs whose worker died and that Dask flew again on another, to a result.
    compacted : int
        Rows of an earlier, killed campaign recovered from its journal at the start.
    stopped_by : str
        The stop signal's name (``SIGTERM``), empty for Ctrl-C or none.
    earlier_code : tuple[str, ...]
        Code digests (``harness.campaign.code``) of rows already in the dataset that differ
        from this run's: a resumed campaign mixing versions.
    """

    total: int
    skipped: int
    done: int
    failed: int
    wall_s: float
    workers: int
    interrupted: bool = False
    lost: int = 0
    retried: int = 0
    compacted: int = 0
    stopped_by: str = ""
    earlier_code: tuple[str, ...] = ()

    @property
    def runs_per_minute(self) -> float:
        """Runs finished per minute of wall time."""
        return 60.0 * self.done / self.wall_s if self.wall_s > 0 else 0.0


def campaign_tasks(
    spec: CampaignSpec,
    campaign_path: Path,
    out_dir: Path,
    rejected: dict[str, dict[str, int]] | None = None,
) -> list[RunTask]:
    """Every run of the campaign: encounters × methods × seeds, in that order
    (``rejected``: the encounter models' rejected samples, :func:`build_encounters`).

    Raises
    ------
    ScenarioError
        A source or an encounter that does not validate, or a bad planner section.
    """
    planners = {m: planner_section(m, spec.planners) for m in spec.methods}
    encounters = build_encounters(spec, campaign_path.parent, rejected)
    log_dir = str(out_dir / "logs") if spec.logs != "none" else None
    return [
        RunTask(spec.name, e, m, planners[m], seed, spec.transport, log_dir, spec.logs)
        for e in encounters
        for m in spec.methods
        for seed in spec.seeds
    ]


def _client(scheduler: str | None, workers: int | None) -> Any:
    from dask.distributed import Client, LocalCluster

    if scheduler is not None:
        return Client(scheduler, timeout="30s")
    n = max(1, workers or os.cpu_count() or 1)
    # Ctrl-C at a terminal signals the whole process group: the workers start with SIGINT
    # ignored (a disposition a new process inherits), so that only this process handles it
    # (cancelling what is left) instead of each worker printing its KeyboardInterrupt.
    main = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN) if main else None
    quiet_resource_tracker()  # its warnings and tracebacks are not the user's to read
    try:
        cluster = LocalCluster(
            n_workers=n,
            threads_per_worker=1,
            processes=True,
            dashboard_address=":0",
            # Critical only: a campaign's output is its progress bar, and a run's errors
            # reach it as rows. At ERROR the workers printed a traceback of their heartbeat
            # when the scheduler closed first on a stop signal (a race in shutting down).
            silence_logs=50,
        )
    finally:
        if previous is not None:
            signal.signal(signal.SIGINT, previous)
    return Client(cluster)


def run_campaign(
    spec: CampaignSpec,
    campaign_path: Path,
    out_dir: Path,
    scheduler: str | None = None,
    workers: int | None = None,
    limit: int | None = None,
    progress: ProgressFn | None = None,
    stop: StopFlag | None = None,
) -> CampaignOutcome:
    """Fly every run not yet in ``out_dir`` and write its row.

    Parameters
    ----------
    spec : CampaignSpec
        The campaign.
    campaign_path : pathlib.Path
        Its file (sources are relative to its folder).
    out_dir : pathlib.Path
        The output folder (``runs/`` Parquet parts, ``campaign.json``, ``logs/``).
    scheduler : str | None
        An existing cluster's scheduler address; None starts a LocalCluster.
    workers : int | None
        LocalCluster workers (default: the machine's cores).
    limit : int | None
        Run at most this many of the remaining runs (a sample).
    progress : callable, optional
        Called with (done, failed, total) after each finished run.
    stop : StopFlag, optional
        Read after each finished run: once a stop signal has set it, what is left is
        cancelled (as for Ctrl-C).

    Raises
    ------
    HarnessError
        Another campaign is writing to ``out_dir``, or it holds another campaign's rows.
    """
    rejected: dict[str, dict[str, int]] = {}
    tasks = campaign_tasks(spec, campaign_path, out_dir, rejected)
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
        lock = _lock(out_dir)
    except OSError as exc:
        raise HarnessError(
            f"--out {out_dir}: cannot write there: {exc.strerror or exc}; expected a folder "
            "this user can write"
        ) from None
    try:
        return _run_locked(
            spec, campaign_path, out_dir, tasks, scheduler, workers, limit, progress, stop,
            rejected,
        )  # fmt: skip
    finally:
        lock.close()


LOCK = "campaign.lock"


def encounter_model_settings(spec: CampaignSpec) -> dict[str, dict[str, Any]]:
    """Per encounter-model source (``encounters[i]``), the settings its encounters were built
    with, its lead as flown (the report states them)."""
    from harness.campaign.model_encounters import DEFAULT_LEAD_S

    out: dict[str, dict[str, Any]] = {}
    for i, src in enumerate(spec.encounters):
        if isinstance(src, EncounterModelSource):
            lead = DEFAULT_LEAD_S[src.model] if src.lead_s is None else float(src.lead_s)
            out[f"encounters[{i}]"] = {
                "model": src.model, "samples": src.samples, "seed": src.seed, "lead_s": lead,
                "after_s": src.after_s, "ownship_model": src.ownship_model,
                "intruder_models": list(src.intruder_models),
                "filters": src.filters.settings() if src.filters is not None else None,
            }  # fmt: skip
    return out


def _lock(out_dir: Path) -> Any:
    """An exclusive lock on ``out_dir`` for this process (released when closed or when the
    process dies).

    Raises
    ------
    HarnessError
        Another ``harness campaign run`` holds it.
    """
    f = open(out_dir / LOCK, "a+")  # noqa: SIM115 (closed by the caller)
    try:
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        f.seek(0)
        holder = f.read().strip() or "another process"
        f.close()
        raise HarnessError(
            f"{out_dir}: another harness campaign run is writing to it ({holder}); wait for "
            "it to finish or give another --out"
        ) from None
    f.seek(0)
    f.truncate()
    f.write(f"pid {os.getpid()}\n")
    f.flush()
    return f


def _run_locked(
    spec: CampaignSpec,
    campaign_path: Path,
    out_dir: Path,
    tasks: list[RunTask],
    scheduler: str | None,
    workers: int | None,
    limit: int | None,
    progress: ProgressFn | None,
    stop: StopFlag | None,
    rejected: dict[str, dict[str, int]] | None = None,
) -> CampaignOutcome:
    from dask.distributed import as_completed

    meta_path = out_dir / "campaign.json"
    if meta_path.is_file():
        try:
            earlier = json.loads(meta_path.read_text(encoding="utf-8")).get("name")
        except (ValueError, AttributeError):
            earlier = None
        if earlier is not None and earlier != spec.name:
            raise HarnessError(
                f"{out_dir}: holds the rows of campaign {earlier!r}, not {spec.name!r}; "
                "give another --out (a folder resumes only its own campaign)"
            )
    meta = {"name": spec.name, "file": str(campaign_path), "methods": spec.methods,
            "seeds": spec.seeds, "runs": len(tasks),
            "encounters": len({t.encounter.id for t in tasks}), "code": code_version()}  # fmt: skip
    if rejected:
        meta["rejected"] = rejected  # the encounter models' samples no model could fly
    models = encounter_model_settings(spec)
    if models:
        meta["encounter_models"] = models  # how each model's encounters were built
    try:
        meta_path.write_text(json.dumps(meta, indent=1), encoding="utf-8")
        writer = ResultWriter(out_dir)  # first: compacts the journal of a killed campaign
    except OSError as exc:
        raise HarnessError(
            f"--out {out_dir}: cannot write there: {exc.strerror or exc}; expected a folder "
            "this user can write"
        ) from None
    done = done_keys(out_dir)
    mine = code_version()
    earlier = (
        tuple(
            sorted(
                {c or "(unrecorded)" for c in read_rows(out_dir).column("code").to_pylist()}
                - {mine}
            )
        )
        if done
        else ()
    )
    todo = [t for t in tasks if t.key not in done]
    if limit is not None:
        todo = todo[: max(0, limit)]
    finished = failed = lost = retried = 0
    interrupted = False
    ran_on: set[object] = set()
    write_error: OSError | None = None
    client = _client(scheduler, workers) if todo else None
    start = time.perf_counter()
    try:
        if client is not None:
            # A bounded window of tasks in flight: the scheduler holds a few per worker, not
            # the whole campaign (each task carries its scenario's text).
            pending = iter(todo)
            futures: dict[Any, RunTask] = {}

            def submit_next() -> Any:
                t = next(pending, None)
                if t is None:
                    return None
                f = client.submit(run_task, t, key=f"run-{t.name}", pure=False, retries=0)
                futures[f] = t
                return f

            n_workers = len(client.scheduler_info()["workers"])
            window = max(4, IN_FLIGHT_PER_WORKER * max(n_workers, 1))
            queue = as_completed([f for f in (submit_next() for _ in range(window)) if f])
            try:
                for future in queue:
                    task = futures.pop(future)
                    try:
                        row = future.result()
                    except Exception:  # its worker process died (Dask gave up on it)
                        row = {
                            **error_row(task, LOST_DETAIL),
                            "status": LOST,
                        }
                    if row["status"] != LOST:
                        retried += _worker_deaths(client, future.key) > 0
                    ran_on.add(row.pop("worker", None))
                    stopping = stop is not None and stop.requested
                    following = None if stopping else submit_next()
                    if following is not None:
                        queue.add(following)
                    writer.add(row)
                    finished += 1
                    failed += row["status"] == "error"
                    lost += row["status"] == LOST
                    if progress is not None:
                        progress(finished, failed, len(todo))
                    if stopping:
                        raise KeyboardInterrupt
            except KeyboardInterrupt:
                interrupted = True
                client.cancel(list(futures))
            except OSError as exc:  # the dataset cannot be written (a full disk)
                write_error = exc
                client.cancel(list(futures))
    finally:
        try:
            writer.close()
        except OSError as exc:
            write_error = write_error or exc
        if client is not None:
            cluster = getattr(client, "cluster", None)
            client.close()
            if cluster is not None and scheduler is None:
                cluster.close()
    if write_error is not None:
        raise HarnessError(
            f"{out_dir / 'runs'}: cannot be written: {write_error.strerror or write_error}; "
            f"the {max(writer.written, 0)} rows written before are kept (and any in "
            "runs/journal.jsonl); make room and run again to resume"
        )
    return CampaignOutcome(
        total=len(tasks),
        skipped=len(tasks) - len([t for t in tasks if t.key not in done]),
        done=finished,
        failed=failed,
        wall_s=time.perf_counter() - start,
        workers=len(ran_on - {None}),
        interrupted=interrupted,
        lost=lost,
        retried=retried,
        compacted=writer.compacted,
        stopped_by=stop.name if stop is not None else "",
        earlier_code=earlier,
    )


def _worker_deaths(client: Any, key: str) -> int:
    """How many worker processes died while flying this run (Dask reschedules a run whose
    worker dies, up to ``distributed.scheduler.allowed-failures`` times, without a word):
    the scheduler's count for the task, asked before the client releases it; 0 when the
    scheduler cannot say."""

    def suspicious(dask_scheduler: Any) -> int:
        ts = dask_scheduler.tasks.get(key)
        return int(getattr(ts, "suspicious", 0)) if ts is not None else 0

    try:
        return int(client.run_on_scheduler(suspicious))
    except Exception:  # an old or a remote scheduler that will not run it: nothing known
        return 0


LOST_DETAIL = (
    "the worker process flying it died (killed, out of memory) and was not replaced in "
    "time; not a result: a rerun flies it again"
)
