"""``--scheduler``: an address that is not one is refused before any connection; a server that
is not a Dask scheduler (servers these tests start on 127.0.0.1) is refused within the connect
timeout, what it sends checked before anything is sized by it; the local cluster's dashboard
listens on this machine only."""

from __future__ import annotations

import contextlib
import http.server
import inspect
import os
import socket
import struct
import threading
import time

import campaign_support as support
import pytest

from gtm_adaptive.campaign import engine
from gtm_adaptive.cli import main
from gtm_adaptive.errors import UserError

TIMEOUT_S = 1.0


@pytest.fixture()
def campaign(tmp_path):
    return support.write_campaign(tmp_path / "c.toml", "", ["duration_s=3.0"])


@contextlib.contextmanager
def server(answer: bytes | None):
    """A TCP server on 127.0.0.1 that sends ``answer`` to each connection and keeps it open
    (None: it never answers)."""
    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    sock.listen(8)
    conns = []
    stop = threading.Event()

    def serve():
        sock.settimeout(0.1)
        while not stop.is_set():
            try:
                conn, _ = sock.accept()
            except OSError:
                continue
            conns.append(conn)
            if answer:
                conn.sendall(answer)

    t = threading.Thread(target=serve, daemon=True)
    t.start()
    try:
        yield f"tcp://127.0.0.1:{sock.getsockname()[1]}"
    finally:
        stop.set()
        t.join(5)
        for c in conns:
            c.close()
        sock.close()


@contextlib.contextmanager
def http_server():
    class Hello(http.server.BaseHTTPRequestHandler):
        def do_GET(self):
            self.send_response(200)
            self.end_headers()
            self.wfile.write(b"hello")

        def log_message(self, *args):
            pass

    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Hello)
    t = threading.Thread(target=httpd.serve_forever, daemon=True)
    t.start()
    try:
        yield httpd.server_address[1]
    finally:
        httpd.shutdown()
        httpd.server_close()


@pytest.mark.parametrize("address, needle", [
    ("garbage", "is not an address of a Dask scheduler"),
    ("tcp://", "is not an address of a Dask scheduler"),
    (" ", "' ': is not an address"),
    ("", "'': is not an address"),
    ("tcp://127.0.0.1:0", "is not an address"),
    ("tcp://127.0.0.1:99999", "is not an address"),
    ("tcp://[::1", "is not an address"),
    ("tcp://a b:1", "is not an address"),
    ("inproc://x", "the inproc:// protocol is not supported"),
    ("ucx://", "the ucx:// protocol is not supported"),
    ("tls://127.0.0.1:1", "the tls:// protocol is not supported"),
    ("ws://127.0.0.1:1", "the ws:// protocol is not supported"),
    ("http://127.0.0.1:1", "the http:// protocol is not supported"),
])
def test_an_address_that_is_not_one_is_refused(address, needle):
    with pytest.raises(UserError, match="allowed: tcp://HOST:PORT") as refused:
        engine.scheduler_address(address)
    assert needle in str(refused.value) and "\n" not in str(refused.value)


def test_addresses_of_a_scheduler_are_taken_as_tcp():
    assert engine.scheduler_address("tcp://127.0.0.1:8786") == ("tcp://127.0.0.1:8786",
                                                                "127.0.0.1", 8786)
    assert engine.scheduler_address("10.0.0.5:8786")[0] == "tcp://10.0.0.5:8786"
    assert engine.scheduler_address("tcp://[::1]:8786") == ("tcp://[::1]:8786", "::1", 8786)


def test_the_command_refuses_an_address_before_the_folder(tmp_path, capsys, campaign):
    out = tmp_path / "o"
    assert main(["campaign", str(campaign), "--out", str(out), "--scheduler", "ws://x:1",
                 "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and err.count("\n") == 1 and "ws:// protocol" in err
    assert not out.exists()  # refused before the folder is made


def test_the_environment_variable_is_checked_as_the_flag(tmp_path, capsys, campaign,
                                                         monkeypatch):
    monkeypatch.setenv("DASK_SCHEDULER_ADDRESS", "inproc://x")
    assert main(["campaign", str(campaign), "--out", str(tmp_path / "o"), "--quiet"]) == 2
    assert "DASK_SCHEDULER_ADDRESS inproc://x" in capsys.readouterr().err


def handshake_header(size: int, frames: int) -> bytes:
    return struct.pack("<QQ", size, frames)


@pytest.mark.slow
@pytest.mark.parametrize("what, answer, needle", [
    ("a listener that never answers", None, f"nothing answered within {TIMEOUT_S:g} s"),
    ("64 bytes of 0xff (a length of 16 EiB)", b"\xff" * 64, "not with Dask's protocol"),
    ("a plausible length and 2**60 frames", handshake_header(64, 2**60) + b"\0" * 56,
     "not with Dask's protocol"),
    ("a short answer, then silence", b"HTTP/", f"nothing answered within {TIMEOUT_S:g} s"),
])
def test_a_server_that_is_not_a_dask_scheduler_is_refused_in_time(what, answer, needle):
    with server(answer) as address:
        _, host, port = engine.scheduler_address(address)
        t0 = time.monotonic()
        with pytest.raises(UserError) as refused:
            engine.probe_scheduler(host, port, TIMEOUT_S)
        took = time.monotonic() - t0
    assert needle in str(refused.value) and address in str(refused.value)
    assert took < TIMEOUT_S + 5  # bounded by the connect timeout


@pytest.mark.slow
def test_the_command_refuses_an_http_server_within_the_timeout(tmp_path, capsys, campaign,
                                                                monkeypatch):
    monkeypatch.setattr(engine, "CONNECT_TIMEOUT_S", TIMEOUT_S)
    with http_server() as port:
        assert main(["campaign", str(campaign), "--out", str(tmp_path / "o"), "--scheduler",
                     f"127.0.0.1:{port}", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and err.count("\n") == 1, err
    assert f"--scheduler tcp://127.0.0.1:{port}: nothing answered within 1 s" in err


def listening_addresses(port: int) -> set[str]:
    """The local addresses of the sockets listening on ``port`` (from /proc/net/tcp*)."""
    found = set()
    for name in ("/proc/net/tcp", "/proc/net/tcp6"):
        with contextlib.suppress(OSError), open(name) as f:
            for line in f.readlines()[1:]:
                local, _remote, state = line.split()[1:4]
                address, hexport = local.split(":")
                if state == "0A" and int(hexport, 16) == port:
                    found.add(address)
    return found


def test_the_local_clusters_dashboard_listens_on_this_machine_only():
    from distributed import LocalCluster

    from gtm_adaptive.commands import campaign as command

    assert engine.DASHBOARD_ADDRESS.startswith("127.0.0.1:")
    assert command.DASHBOARD_ADDRESS == engine.DASHBOARD_ADDRESS
    default = inspect.signature(engine.open_client).parameters["dashboard_address"].default
    assert default == engine.DASHBOARD_ADDRESS
    host = engine.DASHBOARD_ADDRESS.rsplit(":", 1)[0]
    with LocalCluster(n_workers=0, processes=False, dashboard_address=f"{host}:0") as cluster:
        port = cluster.scheduler.services["dashboard"].port
        assert listening_addresses(port) == {"0100007F"}  # 127.0.0.1, and nothing else
    assert os.path.exists("/proc/net/tcp")
