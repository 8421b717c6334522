"""Helpers of the load and abuse tests: the real swingfree-server on a free loopback port with a
temporary database, a /healthz prober on fresh connections, an RSS sampler, raw sockets.
Standard library only; every wait is bounded."""

import http.client
import json
import multiprocessing
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time

HOST = "127.0.0.1"
HEALTHZ_LIMIT_MS = 100.0


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def percentile(values, q):
    """The q-quantile (0..1) of values by the nearest-rank method; nan when empty."""
    if not values:
        return float("nan")
    ordered = sorted(values)
    rank = max(1, int(-(-q * len(ordered) // 1)))
    return ordered[min(rank, len(ordered)) - 1]


class Server:
    """swingfree-server with the simulation stand-in solver; stderr (the access log) to a file."""

    def __init__(self, binary, *options):
        self.work = tempfile.mkdtemp(prefix="swingfree-load.")
        self.db = os.path.join(self.work, "swingfree.db")
        self.err = open(os.path.join(self.work, "server.err"), "wb")
        self.proc = subprocess.Popen(
            [binary, "--host", HOST, "--port", "0", "--db", self.db, "--solver", "simulate",
             *options],
            stdout=subprocess.PIPE, stderr=self.err)
        line = self.proc.stdout.readline().decode()
        if not line.startswith("listening on"):
            self.stop()
            fail("server did not start: " + line)
        self.port = int(line.split()[2].split(":")[1])

    def rss_bytes(self):
        with open(f"/proc/{self.proc.pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) * 1024
        return 0

    def alive(self):
        return self.proc.poll() is None

    def stop(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.err.close()
        shutil.rmtree(self.work, ignore_errors=True)

    def connection(self, timeout=30):
        return http.client.HTTPConnection(HOST, self.port, timeout=timeout)

    def call(self, method, path, body=None, timeout=30):
        """One request on its own connection: (status, parsed JSON body or raw bytes)."""
        conn = self.connection(timeout)
        try:
            headers = {"Content-Type": "application/json"} if body is not None else {}
            conn.request(method, path, body=body, headers=headers)
            res = conn.getresponse()
            data = res.read()
            try:
                return res.status, json.loads(data)
            except ValueError:
                return res.status, data
        finally:
            conn.close()


def raw_request(port, data, timeout=5.0):
    """Sends data on a new connection, reads until the server closes or timeout; the status and
    the body (JSON when it parses), or (None, b"") when nothing came back."""
    with socket.create_connection((HOST, port), timeout=timeout) as s:
        try:
            s.sendall(data)
        except OSError:
            pass
        return read_response(s)


def read_response(s):
    chunks = []
    try:
        while True:
            chunk = s.recv(65536)
            if not chunk:
                break
            chunks.append(chunk)
            text = b"".join(chunks)
            head, sep, body = text.partition(b"\r\n\r\n")
            if sep and b"content-length:" in head.lower():
                length = int(head.lower().split(b"content-length:")[1].split(b"\r\n")[0])
                if len(body) >= length:
                    break
    except OSError:
        pass
    text = b"".join(chunks)
    if not text.startswith(b"HTTP/1.1 "):
        return None, b""
    status = int(text[9:12])
    body = text.partition(b"\r\n\r\n")[2]
    try:
        return status, json.loads(body)
    except ValueError:
        return status, body


class HealthProbe:
    """GET /healthz every interval on a fresh connection (the path a monitor takes) and records
    each latency; a probe without a 200 counts as failed. It runs in its own process, so the
    load the test generates in this one cannot delay the probes."""

    def __init__(self, port, interval_s=0.05):
        self.port = port
        self.interval_s = interval_s
        self.latencies_ms = []
        self.failures = []
        context = multiprocessing.get_context("fork")
        self._stop = context.Event()
        self._results, sender = context.Pipe(duplex=False)
        self._process = context.Process(target=self._run, args=(sender,), daemon=True)

    def __enter__(self):
        self._process.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self.latencies_ms, self.failures = self._results.recv()
        self._process.join()

    def _run(self, sender):
        request = b"GET /healthz HTTP/1.1\r\nHost: probe\r\nConnection: close\r\n\r\n"
        latencies, failures = [], []
        while not self._stop.is_set():
            t0 = time.perf_counter()
            status, _ = raw_request(self.port, request, timeout=2.0)
            ms = (time.perf_counter() - t0) * 1e3
            if status == 200:
                latencies.append(ms)
            else:
                failures.append((status, ms))
            self._stop.wait(self.interval_s)
        sender.send((latencies, failures))

    def check(self, label):
        """Prints the figures and fails unless every probe answered 200 within the limit."""
        worst = max(self.latencies_ms, default=float("nan"))
        print(f"{label}: /healthz probes {len(self.latencies_ms)} ok, {len(self.failures)} failed; "
              f"p50 {percentile(self.latencies_ms, 0.5):.1f} ms, "
              f"p99 {percentile(self.latencies_ms, 0.99):.1f} ms, max {worst:.1f} ms")
        if self.failures:
            fail(f"{label}: /healthz failed {len(self.failures)} times, first {self.failures[0]}")
        if len(self.latencies_ms) < 10:
            fail(f"{label}: only {len(self.latencies_ms)} /healthz probes ran")
        if worst > HEALTHZ_LIMIT_MS:
            fail(f"{label}: /healthz took {worst:.1f} ms, limit {HEALTHZ_LIMIT_MS:.0f} ms")


class RssSampler:
    """The server's resident set size every interval; peak and last in bytes."""

    def __init__(self, server, interval_s=0.1):
        self.server = server
        self.interval_s = interval_s
        self.peak = 0
        self.start = server.rss_bytes()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def __enter__(self):
        self._thread.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self._thread.join()

    def _run(self):
        while not self._stop.is_set() and self.server.alive():
            self.peak = max(self.peak, self.server.rss_bytes())
            self._stop.wait(self.interval_s)

    def check(self, label, bound_bytes):
        mib = 1 << 20
        print(f"{label}: RSS at start {self.start / mib:.1f} MiB, peak {self.peak / mib:.1f} MiB "
              f"(bound {bound_bytes / mib:.0f} MiB)")
        if self.peak > bound_bytes:
            fail(f"{label}: RSS peaked at {self.peak / mib:.1f} MiB, bound {bound_bytes / mib:.0f} MiB")


def open_idle(port, count):
    """count connected sockets that send nothing."""
    socks = []
    for _ in range(count):
        s = socket.create_connection((HOST, port), timeout=5)
        socks.append(s)
    return socks


def closed_by_server(s, timeout_s):
    """Whether the server closes s within timeout_s (EOF or reset), reading what it sends."""
    s.settimeout(timeout_s)
    try:
        while s.recv(65536):
            pass
        return True
    except socket.timeout:
        return False
    except OSError:
        return True
