"""DDS stays on loopback: the simulator and executor, started as the scripts start them (with
the project's Fast DDS profile), listen on 127.0.0.1 only.

Read from ``/proc``: every socket inode a node process holds, matched against
``/proc/net/{udp,tcp,udp6,tcp6}``.

One thing the profile cannot change: with ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST``
rmw_fastrtps (Jazzy) appends a UDP transport of its own to every participant, with no
interface restriction. Its listening sockets cannot bind (the profile's loopback transport
holds the DDS ports first), but it opens send-only sockets on ephemeral ports, one on
0.0.0.0 and one per network interface. Those are counted apart below and bounded; every
other socket must be on loopback.
"""

from __future__ import annotations

import ipaddress
import os
import socket
from dataclasses import dataclass
from pathlib import Path

import pytest

pytest.importorskip("rclpy")
pytest.importorskip("pybullet")

from gpsr_smach.node.ros_env import LOOPBACK_PROFILE  # noqa: E402

from .nodes import running  # noqa: E402
from .rosclient import ExecutorClient  # noqa: E402

pytestmark = pytest.mark.timeout(300)
HERE = Path(__file__).parent


@dataclass(frozen=True)
class Bound:
    """One socket's local end."""

    proto: str
    address: str
    port: int

    @property
    def loopback(self) -> bool:
        return ipaddress.ip_address(self.address).is_loopback

    def __str__(self) -> str:
        return f"{self.proto} {self.address}:{self.port}"


def _address(hex_address: str) -> str:
    """A /proc/net address field (hex, in the kernel's byte order) as text."""
    raw = bytes.fromhex(hex_address)
    if len(raw) == 4:
        return socket.inet_ntop(socket.AF_INET, raw[::-1])
    # IPv6: four 32-bit words, each in host byte order
    words = b"".join(raw[i:i + 4][::-1] for i in range(0, 16, 4))
    return socket.inet_ntop(socket.AF_INET6, words)


def sockets_of(pid: int) -> list[Bound]:
    """The local ends of every IP socket process ``pid`` holds."""
    inodes = set()
    for fd in os.listdir(f"/proc/{pid}/fd"):
        try:
            target = os.readlink(f"/proc/{pid}/fd/{fd}")
        except OSError:
            continue
        if target.startswith("socket:["):
            inodes.add(target[len("socket:["):-1])
    found = []
    for proto in ("udp", "tcp", "udp6", "tcp6"):
        lines = Path(f"/proc/{pid}/net/{proto}").read_text().splitlines()[1:]
        for line in lines:
            fields = line.split()
            if fields[9] in inodes:
                hex_address, hex_port = fields[1].split(":")
                found.append(Bound(proto, _address(hex_address), int(hex_port, 16)))
    return found


def ephemeral_ports() -> range:
    low, high = (int(v) for v in Path("/proc/sys/net/ipv4/ip_local_port_range").read_text().split())
    return range(low, high + 1)


def test_the_address_parser_reads_proc_net() -> None:
    assert _address("0100007F") == "127.0.0.1"
    assert _address("00000000") == "0.0.0.0"
    assert _address("00000000000000000000000001000000") == "::1"


def test_nodes_listen_on_loopback_only() -> None:
    assert os.environ.get("FASTRTPS_DEFAULT_PROFILES_FILE") == str(LOOPBACK_PROFILE), \
        "the test session runs without the project's loopback profile"
    sim = {"scenario": str(HERE / "sim_fetch_coke.yaml"), "use_sim_time": False}
    exe = {"use_sim_time": True, "introspection": True}
    with running(("sim_bridge.simulator_node", sim), ("gpsr_smach.node.executor_node", exe)) as nodes:
        client = ExecutorClient("sockets_client")
        try:
            # both nodes up and talking to each other and to this process
            assert client.wait_ready(60.0), nodes[1].output()[-3000:]
            ephemeral = ephemeral_ports()
            interfaces = len(socket.if_nameindex())
            for node in nodes:
                bound = sockets_of(node.proc.pid)
                assert bound, f"{node.name} holds no socket: the check would see nothing"
                listening = [b for b in bound if b.proto.startswith("tcp") or b.port not in ephemeral]
                assert listening, f"{node.name}: no DDS listening socket found in {bound}"
                elsewhere = [b for b in listening if not b.loopback]
                assert not elsewhere, f"{node.name} listens beyond loopback: {', '.join(map(str, elsewhere))}"
                # rmw's own LOCALHOST transport: UDP send sockets on ephemeral ports only
                send_only = [b for b in bound if not b.loopback and b not in listening]
                assert all(b.proto == "udp" for b in send_only), send_only
                assert len(send_only) <= 1 + interfaces, f"{node.name}: {', '.join(map(str, send_only))}"
        finally:
            client.close()
