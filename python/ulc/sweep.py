"""Sweeps of scenario runs on Dask (dask.distributed).

    runs = ulc.sweep(cases)                               # a LocalCluster on this machine
    runs = ulc.sweep(cases, address="tcp://host:8786")    # a running Dask scheduler
    runs = ulc.sweep(cases, client=my_client)             # a Client you manage

Each Case is one Dask task calling ulc.run_case on a worker; results come back in the order of
`cases`. Runs are deterministic (seeded simulator, no clock), so a sweep gives exactly what a
serial loop of run_case gives, wherever its tasks ran. Workers on other machines need the same
`ulc` package and parameter files (docs/python.md).
"""

import os
from typing import Iterable, List, Optional

from ulc.runs import Case, Run, run_case


def _as_case(c) -> Case:
    if isinstance(c, Case):
        return c
    if isinstance(c, str):
        return Case(c)
    if isinstance(c, dict):
        return Case(**c)
    raise TypeError(f"a sweep case must be a ulc.Case, a scenario name or a dict of Case fields, not {c!r}")


def _gather(client, cases: List[Case]) -> List[Run]:
    # pure=False: every case is its own task, even two equal ones.
    futures = client.map(run_case, cases, pure=False)
    return client.gather(futures)


def sweep(
    cases: Iterable,
    *,
    address: Optional[str] = None,
    client=None,
    n_workers: Optional[int] = None,
) -> List[Run]:
    """Runs every case on Dask and returns their Runs in order.

    client:    a dask.distributed.Client to use (it is left open)
    address:   else a scheduler address ("tcp://host:8786") to connect a Client to
    n_workers: else the size of the LocalCluster started for this call (one process per worker,
               one thread each; default: min(cases, CPUs)); it is closed afterwards
    """
    from dask.distributed import Client, LocalCluster

    cases = [_as_case(c) for c in cases]
    if not cases:
        return []
    if client is not None:
        return _gather(client, cases)
    if address is not None:
        with Client(address) as c:
            return _gather(c, cases)
    workers = n_workers or max(1, min(len(cases), os.cpu_count() or 1))
    with LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, Client(cluster) as c:
        return _gather(c, cases)
