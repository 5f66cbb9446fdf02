"""Issue 11: studies at scale. Reused instances give the fresh runs bit for bit; the same tasks
give the same records in this process, on a LocalCluster and on a dask cluster of separate
processes (which get the .fmu files as bytes, from another working directory); every socket of
the cluster is on loopback; the output keeps what finished, resumes, and records failures; the
global methods (Sobol, Morris) and one-at-a-time agree on what drives the error."""

import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import psutil
import pytest

from conftest import ROOT
from mobman import studies
from mobman.scenario.facts import (
    nominal_parameters,
    paper_relative_errors,
    parameter_error_set,
    parameter_names,
)
from mobman.scenario.master import ClosedLoop
from mobman.studies import cluster as study_cluster
from mobman.studies import global_sensitivity, sensitivity
from mobman.studies.runner import exact_run

DASK = Path(sys.executable).parent / "dask"
STOP = 2.0


@pytest.fixture(scope="module")
def setup():
    nominal = nominal_parameters()
    _, torques = exact_run()
    options = {"step": 1e-3, "stop_time": STOP, "reference_torques": torques[: round(STOP / 1e-3) + 1]}
    tasks = [("paper", paper_relative_errors(None)), *sensitivity.tasks_monte_carlo(5, 7)]
    return nominal, options, tasks


def test_reused_instances_give_the_fresh_runs_bit_for_bit(setup):
    nominal, _, tasks = setup
    runner = studies.Runner()
    try:
        for _, errors in tasks[:3] * 2:  # each set twice: the second time on reset instances
            params = {"controller": parameter_error_set(nominal, errors)}
            reused = runner.run(params, STOP)
            fresh = ClosedLoop(parameters=params).run(STOP)
            for name in fresh.names:
                assert np.array_equal(reused[name], fresh[name]), name
        assert len(runner.overhead) == 6
    finally:
        runner.close()


def test_runners_loaded_ahead_are_the_ones_the_threads_take(tmp_path):
    # Issue 35: a study on two threads loads their instances while its exact run goes on; the
    # threads take those (no third load), and a load that fails leaves the error to the thread.
    from mobman.studies import pool

    options = {"step": 1e-3, "platform": "diff"}
    pool.close_idle()
    pool.load_ahead(None, options, 2)
    first, second = pool.take_runner(None, options), pool.take_runner(None, options)
    try:
        assert first is not second and first.instances is not None and second.instances is not None
        assert not pool._LOADING[pool._key(None, options)]  # both loads counted down as they ended
    finally:
        pool.give_back(first, None, options)
        pool.give_back(second, None, options)
    pool.load_ahead(None, options, 2)  # both idle already: nothing loads
    assert not pool._LOADING[pool._key(None, options)]
    pool.close_idle()
    broken = tmp_path / "broken"
    broken.mkdir()
    for name in ("mobman_plant", "mobman_controller", "mobman_trajectory"):
        (broken / f"{name}.fmu").write_bytes(b"not a zip archive")
    shutil.copy(ROOT / "dist" / "mobman_scenario.json", broken)
    pool.load_ahead(broken, options, 1)
    with pytest.raises(ValueError, match=r"not a valid \.fmu"):
        pool.take_runner(broken, options).load()
    assert not pool._LOADING[pool._key(broken, options)]


def _listening(processes):
    """The (ip, port) of every listening TCP socket of ``processes`` and their children."""
    seen, out = set(), []
    for p in processes:
        for q in [p, *p.children(recursive=True)]:
            if q.pid in seen:
                continue
            seen.add(q.pid)
            try:
                conns = q.net_connections(kind="tcp")
            except psutil.NoSuchProcess:
                continue
            out += [c.laddr for c in conns if c.status == psutil.CONN_LISTEN]
    return out


def test_local_cluster_listens_on_loopback_only():
    cluster = studies.local_cluster(2)
    try:
        listening = _listening([psutil.Process()])
        assert len(listening) >= 3, listening  # scheduler, and each worker (and nanny)
        assert {a.ip for a in listening} == {"127.0.0.1"}, listening
    finally:
        cluster.close()


def test_a_second_local_cluster_takes_no_fixed_port_and_warns_nothing():
    # Issue 20: with dask's default the scheduler's HTTP server takes port 8787, and a second
    # cluster (another study, another user) printed "Port 8787 is already in use".
    import socket
    import warnings

    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 8787))
        taken.listen()
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            cluster = studies.local_cluster(1)
        try:
            ports = {a.port for a in _listening([psutil.Process()])}
            assert 8787 in ports  # ours, the blocker
        finally:
            cluster.close()


def _records(setup, **how):
    nominal, options, tasks = setup
    return studies.run_tasks(tasks, nominal, options, **how)


def _figures(records):
    return {label: r["figures"] for label, r in records.items()}


@pytest.fixture(scope="module")
def serial(setup):
    return _records(setup)


@pytest.fixture
def processes(monkeypatch):
    """Local workers as dask's worker processes (threads are the default with the executor)."""
    monkeypatch.setenv(study_cluster.WORKERS, "processes")


def test_local_cluster_gives_the_serial_records(setup, serial, processes):
    on_cluster = _records(setup, jobs=2)
    assert _figures(on_cluster) == _figures(serial)
    assert len({r["worker"] for r in on_cluster.values()}) == 2


def test_local_threads_give_the_serial_records(setup, serial, monkeypatch):
    # Issue 35: two threads of this process, each with its own instances, the compiled
    # executor's loops side by side outside the GIL.
    monkeypatch.setenv(study_cluster.WORKERS, "threads")
    assert study_cluster.threaded()
    on_threads = _records(setup, jobs=2)
    assert _figures(on_threads) == _figures(serial)
    workers = {r["worker"] for r in on_threads.values()}
    assert len(workers) == 2 and all(w.startswith(f"{_host()}:{psutil.Process().pid}/") for w in workers)
    monkeypatch.setenv(study_cluster.WORKERS, "fibres")
    with pytest.raises(ValueError, match="threads or processes"):
        study_cluster.threaded()


def _host():
    import socket

    return socket.gethostname()


def test_batches_cover_every_task_once_in_order_and_end_with_single_runs():
    todo = list(range(400))
    for workers in (1, 2, 3, 8):
        parts = studies.batches(todo, workers)
        assert [t for part in parts for t in part] == todo
        assert max(map(len, parts)) <= studies.MAX_BATCH and min(map(len, parts)) >= 1
        assert all(len(p) == 1 for p in parts[-workers:])
    assert len(studies.batches(todo, 2)) < 40  # dask's cost per task shared by 10+ runs
    assert studies.batches([], 2) == [] and studies.batches([1], 4) == [[1]]


def test_batched_runs_on_two_workers_give_the_serial_records(setup, processes):
    # Issue 22: with enough tasks the first dask tasks hold several runs each.
    nominal, options, tasks = setup
    tasks = tasks + sensitivity.tasks_monte_carlo(9, 11)[5:]
    assert max(map(len, studies.batches(tasks, 2))) > 1
    serial = studies.run_tasks(tasks, nominal, options)
    batched = studies.run_tasks(tasks, nominal, options, jobs=2)
    assert list(batched) == list(serial)
    assert _figures(batched) == _figures(serial)
    assert {r["status"] for r in batched.values()} == {"ok"}
    assert all(set(r["stages"]) == {"setup", "loop", "summary"} for r in batched.values())


def test_studies_of_both_platforms_share_one_local_cluster(processes):
    # Issue 22: the cluster, its client and what it has sent stay for the process's next study;
    # the car's study after the differential drive's must run the car's FMUs (a dict scattered
    # as it is was keyed by its entries' names, so the second study found the first's files).
    sent = []
    for _ in range(2):
        for platform in ("diff", "car"):
            nominal = nominal_parameters(None, platform)
            tasks = sensitivity.tasks_monte_carlo(3, 1, None, platform)
            options = {"step": 1e-3, "stop_time": 0.2, "platform": platform}
            serial = studies.run_tasks(tasks, nominal, options)
            shared = studies.run_tasks(tasks, nominal, options, jobs=2)
            assert {r["status"] for r in shared.values()} == {"ok"}, [r.get("error") for r in shared.values()]
            assert _figures(shared) == _figures(serial)
        sent.append(dict(study_cluster._CLIENTS[2].sent))
    # Each platform's bundle is among what the client sent, and the second round sent nothing.
    assert {studies.bundle(platform=p)["digest"] for p in ("diff", "car")} <= set(sent[0])
    assert sent[1] == sent[0]


def test_many_short_studies_in_a_row_on_one_cluster(processes):
    # A search asks for a few runs at a time, hundreds of times, with the same context: each
    # study's scatter of it gave a future of the same content key, and dropping the last
    # study's future released the data the next study's tasks waited for ("lost dependencies").
    nominal = nominal_parameters()
    options = {"step": 1e-3, "stop_time": 0.01, "platform": "diff"}
    for i in range(60):
        tasks = [(f"t{i}", {"m_0": 0.001 * i})]
        records = studies.run_tasks(tasks, nominal, options, jobs=2)
        assert records[f"t{i}"]["status"] == "ok"


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """A dask scheduler and two workers as separate processes on loopback, each in its own
    working directory, shared by the module's tests; stopped afterwards. ``--no-dashboard``
    alone still leaves an HTTP server (health, metrics) on 0.0.0.0: ``--dashboard-address
    127.0.0.1:0`` binds it to loopback."""
    procs = []
    loopback = ["--host", "127.0.0.1", "--dashboard-address", "127.0.0.1:0"]

    def start(where, *args):
        procs.append(
            subprocess.Popen(
                [str(DASK), *args, *loopback],
                cwd=where,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
        )

    tmp_path = tmp_path_factory.mktemp("cluster")
    try:
        file = tmp_path / "scheduler.json"
        start(tmp_path, "scheduler", "--port", "0", "--scheduler-file", str(file))
        for _ in range(300):
            if file.exists() and file.stat().st_size:
                break
            time.sleep(0.1)
        address = json.loads(file.read_text())["address"]
        for k in range(2):
            where = tmp_path / f"worker{k}"
            where.mkdir()
            start(where, "worker", address, "--nthreads", "1", "--local-directory", str(where))
        from distributed import Client

        with Client(address, timeout=60) as client:
            client.wait_for_workers(2, timeout=120)
        yield address, [psutil.Process(p.pid) for p in procs]
    finally:
        # The workers before the scheduler: a worker whose scheduler went first retries the
        # connection for seconds before it stops (8 s against 0.7 s here).
        for group in (procs[1:], procs[:1]):
            for p in group:
                p.terminate()
            for p in group:
                try:
                    p.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    p.kill()


def test_a_cluster_of_separate_processes_gives_the_serial_records(setup, serial, cluster):
    address, processes = cluster
    listening = _listening(processes)
    assert len(listening) >= 3 and {a.ip for a in listening} == {"127.0.0.1"}, listening
    remote = _records(setup, scheduler=address)
    assert _figures(remote) == _figures(serial)
    workers = {r["worker"] for r in remote.values()}
    assert len(workers) == 2 and not any(w.endswith(f":{psutil.Process().pid}") for w in workers)
    # Issue 22: the bench's study on an existing cluster (the line `mobman bench --scheduler`
    # adds), on the same workers.
    from mobman.scenario.runs import Setup
    from mobman.studies import scaling

    (study,) = scaling.throughput(Setup(), runs=4, jobs=(), scheduler=address)
    assert (study["where"], study["workers"], study["runs"]) == (address, 2, 4)
    assert study["runs_per_minute"] > 0 and set(study["stages"]) == {"setup", "loop", "summary"}
    assert f"{address} (2 workers)" in scaling.format_throughput([study])


def test_a_robustness_search_on_an_existing_cluster_equals_the_serial_one(cluster):
    # Issue 23: a search asks for a few runs at a time; on an existing cluster it keeps one
    # client for all of them (studies.hold) and closes it at the end (studies.release).
    from mobman.studies import robustness

    address, _ = cluster
    kw = {"varying": ("m_0", "r"), "samples": 4, "seed": 2, "with_margin": False, "progress": None}
    remote = robustness.study(**kw, scheduler=address)
    assert address not in study_cluster._CLIENTS
    assert remote["figures"] == robustness.study(**kw)["figures"]


def test_output_keeps_runs_resumes_and_records_failures(setup, tmp_path):
    nominal, options, tasks = setup
    out = tmp_path / "study.jsonl"
    first = studies.run_tasks(tasks[:3], nominal, options, output=out)
    lines = out.read_text().splitlines()
    assert len(lines) == 3
    # An interruption in the middle of writing a line: the line is ignored and its run redone.
    with open(out, "a") as f:
        f.write('{"label": "sample 2", "sta')
    bad = ("impossible", {"m_0": -2.0})  # a negative mass estimate: the controller refuses it
    again = studies.run_tasks([*tasks, bad], nominal, options, output=out)
    now = out.read_text().splitlines()
    assert now[:3] == lines, "what was there stays"
    recorded = [json.loads(line)["label"] for line in now[4:]]
    assert sorted(recorded) == sorted([t[0] for t in tasks[3:]] + ["impossible"])
    assert {label: again[label]["figures"] for label in first} == _figures(first)
    failed = again["impossible"]
    assert failed["status"] == "failed" and "m_0" in failed["error"], failed
    assert all(again[t[0]]["status"] == "ok" for t in tasks)
    with pytest.raises(ValueError, match="impossible"):
        studies.figures(again)


@pytest.mark.slow
def test_sobol_morris_and_one_at_a_time_agree_on_what_drives_the_error():
    sobol = global_sensitivity.study("sobol", samples=8, seed=1, jobs=2)
    morris = global_sensitivity.study("morris", samples=6, seed=1, jobs=2)
    assert sobol["runs"] == 8 * (13 + 2) and morris["runs"] == 6 * (13 + 1)
    oat = sensitivity.part("oat", jobs=2, progress=None)["one_at_a_time"]
    effect = {}
    for label, figs in oat.items():
        name = label.split()[0]
        effect[name] = max(effect.get(name, 0.0), figs["max_error_after_1_5_s"])
    top_oat = max(effect, key=effect.get)
    out = "max_error_after_1_5_s"
    assert global_sensitivity.ranking(morris, out)[0] == top_oat
    assert global_sensitivity.ranking(sobol, out)[0] == top_oat
    for name, s in sobol["indices"][out].items():
        assert np.isfinite([s["S1"], s["ST"], s["S1_conf"], s["ST_conf"]]).all(), name
    assert "pairs" not in sobol


@pytest.mark.slow
def test_second_order_sobol_indices_come_from_the_larger_design_and_keep_the_ranking():
    # Issue 22 timed the Sobol study of N = 256 with second-order indices (7168 runs for the 13
    # estimates). The larger design estimates the same first-order and total indices, so its
    # dominant estimate is the plain design's; it adds one index for each of the 78 pairs.
    names = parameter_names(None, "diff")
    plain = global_sensitivity.study("sobol", samples=8, seed=1, jobs=2)
    both = global_sensitivity.study("sobol", samples=8, seed=1, jobs=2, second_order=True)
    assert both["runs"] == 8 * (2 * 13 + 2)
    for out in global_sensitivity.OUTPUTS:
        assert global_sensitivity.ranking(both, out)[0] == global_sensitivity.ranking(plain, out)[0]
        pairs = both["pairs"][out]
        assert list(pairs) == [f"{a} {b}" for i, a in enumerate(names) for b in names[i + 1 :]]
        assert all(np.isfinite([p["S2"], p["S2_conf"]]).all() for p in pairs.values())
    text = global_sensitivity.format_study(both)
    assert text.count("largest second-order indices") == len(global_sensitivity.OUTPUTS)
    with pytest.raises(ValueError, match="--method sobol"):
        global_sensitivity.study("morris", samples=2, second_order=True)


@pytest.mark.slow
def test_the_morris_baseline_check_passes_and_catches_a_changed_index(tmp_path):
    from mobman.studies.sensitivity.baseline import BASELINE

    mobman = str(Path(sys.executable).parent / "mobman")

    def check(baseline):
        return subprocess.run(
            [
                mobman,
                "sensitivity",
                "--method",
                "morris",
                "--check",
                "--jobs",
                "2",
                "--baseline",
                str(baseline),
                "--out",
                str(tmp_path),
                # The second check reads the first one's runs: the comparison is what it tests.
                "--output",
                str(tmp_path / "runs.jsonl"),
            ],
            capture_output=True,
            text=True,
            timeout=900,
            check=False,
        )

    ok = check(BASELINE)
    assert ok.returncode == 0 and "baseline check: passed" in ok.stdout, ok.stdout + ok.stderr
    # The same study against a baseline whose leading index is three times larger: out of band.
    doc = json.loads(BASELINE.read_text())
    table = doc["global"]["morris"]["indices"]["max_error_after_1_5_s"]
    top = max(table, key=lambda n: table[n]["mu_star"])
    table[top]["mu_star"] *= 3
    changed = tmp_path / "changed.json"
    changed.write_text(json.dumps(doc))
    bad = check(changed)
    assert bad.returncode == 1 and f"max_error_after_1_5_s/{top}/mu_star" in bad.stdout, bad.stdout


def test_a_worker_that_dies_mid_study_loses_no_run(setup, cluster, tmp_path):
    # Issue 11: a worker killed while the study runs; its nanny starts another, dask runs the
    # lost tasks again, and every record arrives with the serial figures.
    import threading

    address, processes = cluster
    nominal, options, _ = setup
    tasks = sensitivity.tasks_monte_carlo(40, 11)
    serial = studies.run_tasks(tasks, nominal, options)
    out = tmp_path / "study.jsonl"
    result = {}
    runner = threading.Thread(
        target=lambda: result.update(
            studies.run_tasks(tasks, nominal, options, scheduler=address, output=out)
        )
    )
    runner.start()
    for _ in range(600):  # the first records: the workers are busy
        if out.exists() and out.read_text().count("\n") >= 2:
            break
        time.sleep(0.02)
    victim = next(c for p in processes[1:] for c in p.children(recursive=True))
    victim.kill()
    at_kill = out.read_text().count("\n")
    runner.join(timeout=600)
    assert not runner.is_alive()
    assert at_kill < len(tasks), "the kill came before the study ended"
    assert _figures(result) == _figures(serial)
