"""A real two-node Ray cluster on this machine loses a node mid-export; the export still completes, byte-identical.

The cluster is started the way a user starts one (docs/full-graspnet.md): ``ray start --head`` and a
second node with ``ray start --address``, each in its own session (process group) with ``--block`` so
that the test knows, and ends, exactly the processes it started, and never touches another Ray on the
machine. ``rgtools export --executor ray --address HEAD`` then runs as a subprocess while a task of the
test holds the head's only CPU, so the export's tasks go to the second node. As soon as one of them is
executing there (a worker under that node's raylet titled ``ray::<task function>``), the test SIGKILLs
that raylet and frees the head; Ray retries the lost tasks on the head, and the shards and the manifest
must equal a serial export's.

Skipped when Ray is not installed or the cluster cannot start here. Marked ``ray_cluster`` (deselect
with ``-m "not ray_cluster"``) and ``slow``: about 90 s on the loaded 2-core machine, most of it Ray's
start-up and the shared ``tiny_shards`` fixture.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

pytestmark = [pytest.mark.slow, pytest.mark.ray_cluster]

START_TIMEOUT_S = 90


def _free_ports(n: int) -> list[int]:
    socks = []
    try:
        for _ in range(n):
            s = socket.socket()
            s.bind(("", 0))
            socks.append(s)
        return [s.getsockname()[1] for s in socks]
    finally:
        for s in socks:
            s.close()


def _ray_cli() -> str | None:
    local = Path(sys.executable).with_name("ray")
    return str(local) if local.is_file() else shutil.which("ray")


class Node:
    """One ``ray start --block`` process in a session of its own, and everything it started."""

    def __init__(self, args: list[str], log: Path, env: dict[str, str]):
        self.log = log
        with open(log, "wb") as f:
            self.proc = subprocess.Popen(args, stdout=f, stderr=subprocess.STDOUT, env=env, start_new_session=True)

    def wait_started(self, deadline: float) -> None:
        while time.monotonic() < deadline:
            text = self.log.read_text(errors="replace")
            if "Ray runtime started" in text:
                return
            if self.proc.poll() is not None:
                break
            time.sleep(0.2)
        pytest.skip(f"the Ray node did not start: {self.log.read_text(errors='replace')[-1500:]}")

    def processes(self):
        import psutil

        try:
            return psutil.Process(self.proc.pid).children(recursive=True)
        except psutil.NoSuchProcess:
            return []

    def stop(self) -> None:
        import psutil

        survivors = self.processes()
        for sig in (signal.SIGTERM, signal.SIGKILL):
            try:
                os.killpg(self.proc.pid, sig)  # the session this test created for the node
            except ProcessLookupError:
                pass
            try:
                self.proc.wait(5)
            except subprocess.TimeoutExpired:
                pass
        for p in survivors:  # anything that left the group: end it by its id
            try:
                p.kill()
            except psutil.NoSuchProcess:
                pass


def start_cluster(temp: Path, nodes: list[Node]) -> str:
    """Start a head (1 CPU) and a second node (2 CPUs) on this machine; append them to ``nodes``; return
    the head's address. Skips when the ray command is missing or a node does not start."""
    ray_cli = _ray_cli()
    if ray_cli is None:
        pytest.skip("the ray command is not installed")
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0",
           # notice a dead node within ~2 s instead of ~30 s (GCS health checks of the raylets)
           "RAY_health_check_initial_delay_ms": "1000", "RAY_health_check_period_ms": "500",
           "RAY_health_check_timeout_ms": "500", "RAY_health_check_failure_threshold": "3",
           **({"RAY_scheduler_spread_threshold": os.environ["SPREAD"]} if "SPREAD" in os.environ else {})}
    env.pop("RAY_ADDRESS", None)
    (gcs, dashboard, *ports) = _free_ports(14)
    common = ["--block", "--disable-usage-stats", "--num-gpus=0", f"--object-store-memory={100 * 2**20}"]

    def node_ports(p):
        return [f"--node-manager-port={p[0]}", f"--object-manager-port={p[1]}",
                f"--dashboard-agent-listen-port={p[2]}", f"--dashboard-agent-grpc-port={p[3]}",
                f"--metrics-export-port={p[4]}", f"--runtime-env-agent-port={p[5]}"]

    deadline = time.monotonic() + START_TIMEOUT_S
    nodes.append(Node([ray_cli, "start", "--head", f"--port={gcs}", "--num-cpus=1", "--include-dashboard=false",
                       f"--dashboard-port={dashboard}", f"--temp-dir={temp}", *node_ports(ports[:6]), *common],
                      temp / "head.log", env))
    nodes[-1].wait_started(deadline)
    address = f"127.0.0.1:{gcs}"
    nodes.append(Node([ray_cli, "start", f"--address={address}", "--num-cpus=2", *node_ports(ports[6:12]), *common],
                      temp / "second.log", env))
    nodes[-1].wait_started(deadline)
    return address


@pytest.fixture
def two_node_cluster():
    pytest.importorskip("ray")
    pytest.importorskip("psutil")
    temp = Path(tempfile.mkdtemp(prefix="rgray", dir="/tmp"))  # short: Ray's socket paths must fit 107 bytes
    nodes: list[Node] = []
    try:
        address = start_cluster(temp, nodes)
        yield address, nodes[0], nodes[1]
    finally:
        for node in reversed(nodes):
            node.stop()
        shutil.rmtree(temp, ignore_errors=True)


def _raylet(node: Node):
    return next((p for p in node.processes() if "raylet/raylet" in " ".join(p.cmdline())), None)


def _workers(node: Node) -> dict[int, str]:
    """``{pid: command line}`` of the Ray worker processes under a node."""
    import psutil

    out = {}
    for p in node.processes():
        try:
            cmd = " ".join(p.cmdline())
        except psutil.NoSuchProcess:
            continue
        if "default_worker.py" in cmd or cmd.startswith("ray::"):
            out[p.pid] = cmd
    return out


def _executing(cmd: str) -> bool:
    """Whether a worker's title says it is executing a task (Ray titles it ``ray::<function>``)."""
    title = cmd.split()[0] if cmd else ""
    return title.startswith("ray::") and title not in ("ray::IDLE", "ray::DashboardAgent", "ray::RuntimeEnvAgent",
                                                       "ray::_hold_cpu")


def _shards(out: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(out.glob("*.tar"))}


def _hold_cpu(release: str, limit_s: float) -> None:
    """A Ray task that keeps the head's only CPU busy until ``release`` exists."""
    deadline = time.monotonic() + limit_s
    while not os.path.exists(release) and time.monotonic() < deadline:
        time.sleep(0.05)


def run_and_kill_second_node(args: list[str], env: dict, second: Node, raylet, release: Path, log_path: Path,
                             done_so_far, what: str):
    """Run the ``rgtools`` driver with ``args``; SIGKILL the second node's raylet as soon as one of its
    workers executes a task, then let the head (held busy until ``release``) take over. Returns the
    driver process (finished) and ``done_so_far()`` at the moment of the kill."""
    with open(log_path, "w") as log_file:  # a file, not a pipe: a full pipe would stall the driver's logging
        driver = subprocess.Popen([str(Path(sys.executable).with_name("rgtools")), *args], stdout=log_file,
                                  stderr=subprocess.STDOUT, env=env)
        killed_after = None
        try:
            deadline = time.monotonic() + 150
            while driver.poll() is None and time.monotonic() < deadline:
                if any(_executing(cmd) for cmd in _workers(second).values()):
                    killed_after = done_so_far()
                    raylet.kill()  # SIGKILL: the second node is lost mid-task
                    break
                time.sleep(0.01)
            release.touch()  # the head may now take the retried and the remaining tasks
            assert killed_after is not None, f"no {what} ran on the second node: {log_path.read_text()[-2000:]}"
            driver.wait(150)
        finally:
            release.touch()
            if driver.poll() is None:
                driver.kill()
    return driver, killed_after


def test_export_survives_losing_a_ray_node(two_node_cluster, tiny_shards, tmp_path):
    """Kill the second node's raylet while it executes one of the export's tasks; Ray retries on the head.

    Ray starts a node's workers for a job cold (seconds on a busy machine), so a short export could finish
    on the head alone. The test therefore holds the head's CPU with a task of its own until the second
    node is executing export tasks and has been killed, then frees it for the retries.
    """
    import ray
    import test_ray_cluster
    from ray.util.scheduling_strategies import NodeAffinitySchedulingStrategy

    from rgtools.export import ExportConfig, export

    address, head, second = two_node_cluster
    reference = export(ExportConfig(root=tiny_shards.root, out=tmp_path / "serial", instructions=tiny_shards.instructions,
                                    executor="serial", frames_per_shard=1, rgb_format="png"))
    assert len(reference["shards"]) == 12
    raylet = _raylet(second)
    assert raylet is not None, "no raylet under the second node"

    release = tmp_path / "release"
    ray.init(address=address, log_to_driver=False)
    try:
        ray.cloudpickle.register_pickle_by_value(test_ray_cluster)  # workers cannot import tests/
        head_id = ray.get_runtime_context().get_node_id()  # a driver on this machine attaches to the head
        hold = ray.remote(num_cpus=1, max_retries=0)(_hold_cpu).options(
            scheduling_strategy=NodeAffinitySchedulingStrategy(head_id, soft=False))
        holder = hold.remote(str(release), 150.0)
        deadline = time.monotonic() + 60
        while not any("ray::_hold_cpu" in cmd for cmd in _workers(head).values()):
            assert time.monotonic() < deadline, "the head never ran the task that holds its CPU"
            time.sleep(0.05)

        out = tmp_path / "ray"
        args = ["export", "--root", str(tiny_shards.root), "--out", str(out), "--frames-per-shard", "1",
                "--rgb-format", "png", "--executor", "ray", "--address", address, "--json"]
        for path in tiny_shards.instructions:
            args += ["--instructions", str(path)]
        env = {**os.environ, "RGTOOLS_NO_PROGRESS": "1"}
        env.pop("RAY_ADDRESS", None)
        log_path = tmp_path / "driver.log"
        driver, killed_after = run_and_kill_second_node(
            args, env, second, raylet, release, log_path,
            lambda: len(list((out / "_parts").glob("*.json"))), "export task")
        ray.get(holder, timeout=30)
    finally:
        release.touch()
        ray.shutdown()
    print(f"killed the second node's raylet while it executed an export task, after {killed_after} of 12 shards")
    assert driver.returncode == 0, log_path.read_text()[-3000:]
    assert killed_after < 12  # mid-run: the head wrote the rest
    assert not raylet.is_running()
    assert _shards(out) == _shards(tmp_path / "serial")
    assert json.loads((out / "manifest.json").read_text()) == reference
    assert not list(out.glob("*.tmp"))
    assert head.proc.poll() is None  # the head survived and finished the work
