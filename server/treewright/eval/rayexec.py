"""`treewright eval --executor ray[=ADDRESS]`: the groups of cells as Ray tasks.

Each Ray worker is an actor (one process) that runs groups of cells one after another with the same
function as every other executor (``job``: runner.run_cells_portable), so the model it loads stays loaded
for its next group: one model load per worker. A job returns the cell files ({file name: text}); the
driver writes them into DIR/cells (CellStore.import_files), so the workers need no shared file system.

ADDRESS is any address ``ray.init`` takes (``auto``, ``HOST:PORT``, ``ray://HOST:10001``); without one a
local Ray instance is started for the run (on the loopback address) and stopped after it. Every machine of
a cluster needs treewright with the [gen] extra (the same version) and the model files; the TREEWRIGHT_*
and HF_* variables of the driver are passed to the workers.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Callable

#: environment variables the workers get from the driver (model and task folders, caches, offline mode)
ENV_PREFIXES = ("TREEWRIGHT_", "HF_", "TOKENIZERS_PARALLELISM")


class RayUnavailable(Exception):
    """Ray could not be started or reached: a one-line reason."""


def _loopback(address: str) -> bool:
    host = address.split("://")[-1].rsplit(":", 1)[0].strip("[]")
    return host in ("localhost", "::1") or host.startswith("127.")


@dataclass(frozen=True)
class Executor:
    """Where cells run: ``local`` (this machine's processes) or ``ray`` (with an optional address)."""
    kind: str = "local"
    address: str | None = None

    def __str__(self) -> str:
        return self.kind if self.address is None else f"{self.kind}={self.address}"


def parse_executor(text: str) -> Executor:
    """'local', 'ray' or 'ray=ADDRESS' (ValueError otherwise)."""
    kind, sep, address = text.strip().partition("=")
    kind = kind.strip().lower()
    if kind == "local" and not sep:
        return Executor()
    if kind == "ray":
        if sep and not address.strip():
            raise ValueError("ray=ADDRESS needs an address (e.g. ray=auto, ray=HOST:6379, ray=ray://HOST:10001)")
        return Executor("ray", address.strip() or None)
    raise ValueError(f"unknown executor {text!r}: give local, ray or ray=ADDRESS")


class CellWorker:
    """The Ray actor: one process that runs groups of cells, keeping its loaded model between them."""

    def __init__(self, init: Callable[..., None] | None, init_args: tuple):
        if init is not None:
            init(*init_args)

    def run(self, job: Callable[[list[dict], dict], dict[str, str]], cell_dicts: list[dict],
            opts_dict: dict) -> tuple[int, dict[str, str]]:
        return os.getpid(), job(cell_dicts, opts_dict)


def _env() -> dict[str, str]:
    return {k: v for k, v in os.environ.items() if k.startswith(ENV_PREFIXES)}


def run_on_ray(executor: Executor, groups: list[list[dict]], opts_dict: dict, *,
               job: Callable[[list[dict], dict], dict[str, str]],
               on_result: Callable[[int, int | None, dict[str, str] | None, str | None], None],
               workers: int = 0, cpus_per_worker: float = 1, gpus_per_worker: float = 0,
               init: Callable[..., None] | None = None, init_args: tuple = (),
               log: Callable[[str], None] | None = None) -> None:
    """Run ``job(group, opts_dict)`` for every group on Ray workers (``workers``; 0: as many as the
    cluster's CPUs hold). ``on_result(index of the group, worker pid, files, None)`` for each finished
    group, ``on_result(index, None, None, why)`` for a group whose worker died."""
    started_here = executor.address is None
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    if started_here or _loopback(executor.address):
        # a local instance for this run only (or one named by a loopback address): Ray's single-machine
        # mode (as on macOS), where Ray listens on and connects to the loopback address, not the machine's
        # network address. Read by ray's constants at import, so set before the import.
        os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")
    import ray  # the [ray] extra: imported only when this executor is asked for

    kwargs = {"runtime_env": {"env_vars": _env()}, "log_to_driver": False, "logging_level": "ERROR"}
    if started_here:
        kwargs["include_dashboard"] = False
    else:
        kwargs["address"] = executor.address
    try:
        ray.init(**kwargs)
    except Exception as e:  # noqa: BLE001 - whatever stops Ray from starting or connecting: one line
        where = "start a local Ray instance" if started_here else f"reach the Ray cluster at {executor.address}"
        raise RayUnavailable(f"cannot {where}: {type(e).__name__}: {str(e).strip().splitlines()[0] if str(e).strip() else ''}") from e
    try:
        cluster_cpus = float(ray.cluster_resources().get("CPU", 1))
        n = workers or max(1, int(cluster_cpus // max(cpus_per_worker, 1e-9)))
        n = max(1, min(n, len(groups)))
        if log:
            where = "a local Ray instance" if started_here else f"the Ray cluster at {executor.address}"
            log(f"{len(groups)} job(s) on {n} Ray worker(s) in {where} ({cluster_cpus:g} CPUs)")
        actor_class = ray.remote(num_cpus=cpus_per_worker, num_gpus=gpus_per_worker)(CellWorker)

        def new_worker():
            return actor_class.remote(init, init_args)

        idle = [new_worker() for _ in range(n)]
        todo = list(enumerate(groups))[::-1]
        running: dict = {}  # object ref -> (group index, actor)
        while todo or running:
            while todo and idle:
                i, g = todo.pop()
                actor = idle.pop()
                running[actor.run.remote(job, g, opts_dict)] = (i, actor)
            ready, _ = ray.wait(list(running), num_returns=1)
            for ref in ready:
                i, actor = running.pop(ref)
                try:
                    pid, files = ray.get(ref)
                except (ray.exceptions.RayActorError, ray.exceptions.WorkerCrashedError) as e:
                    on_result(i, None, None, f"Ray worker died: {type(e).__name__}: {e}".splitlines()[0])
                    ray.kill(actor, no_restart=True)
                    idle.append(new_worker())
                    continue
                except ray.exceptions.RayTaskError as e:  # the job raised: its cells fail, the worker lives on
                    on_result(i, None, None, f"Ray task failed: {str(e.cause if e.cause else e).splitlines()[0]}")
                    idle.append(actor)
                    continue
                on_result(i, pid, files, None)
                idle.append(actor)
    finally:
        ray.shutdown()
