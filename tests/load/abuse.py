"""Abuse scenarios against the real swingfree-server: each holds hostile or broken clients open
while a prober asks /healthz on fresh connections every 50 ms, samples the server's RSS, and
checks what the hostile clients got back.

usage: abuse.py SCENARIO SERVER_BIN
scenarios: half_request_lines idle_connections slow_headers oversized stalled_body
           large_diagnoses
"""

import json
import socket
import sys
import threading
import time

from loadlib import (HealthProbe, RssSampler, Server, closed_by_server, fail, open_idle,
                     raw_request, read_response)

MIB = 1 << 20
# Timeouts shortened so that each scenario sees them expire within seconds.
TIMEOUT_S = 3
SHORT_TIMEOUTS = ["--header-timeout", str(TIMEOUT_S), "--body-timeout", str(TIMEOUT_S),
                  "--keep-alive-timeout", str(TIMEOUT_S)]


def expect_refusal(status, body, want_status, want_code, what):
    if status != want_status:
        fail(f"{what}: status {status}, expected {want_status}; body {body!r}")
    if not isinstance(body, dict) or body.get("error", {}).get("code") != want_code:
        fail(f"{what}: body {body!r}, expected error code {want_code}")


def idle_connections(binary):
    """1,000 connections that never send a byte; each is closed after the keep-alive timeout."""
    server = Server(binary, *SHORT_TIMEOUTS)
    try:
        with RssSampler(server) as rss, HealthProbe(server.port) as probe:
            t0 = time.monotonic()
            socks = open_idle(server.port, 1000)
            opened_s = time.monotonic() - t0
            time.sleep(1.0)
            status, _ = server.call("GET", "/v1/models")
            if status != 200:
                fail(f"GET /v1/models among 1,000 idle connections: {status}")
            closed = sum(closed_by_server(s, TIMEOUT_S + 2) for s in socks)
            for s in socks:
                s.close()
        print(f"idle_connections: 1000 opened in {opened_s:.2f} s, {closed} closed by the server "
              f"after the {TIMEOUT_S} s keep-alive timeout")
        if closed != 1000:
            fail(f"only {closed} of 1000 idle connections were closed by the server")
        check_service("idle_connections", probe, rss, 64 * MIB)
    finally:
        server.stop()


def answers_of(socks, timeout_s):
    """What the server answered on each socket within timeout_s; closes them."""
    answers = []
    for s in socks:
        s.settimeout(timeout_s)
        answers.append(read_response(s))
        s.close()
    return answers


def expect_timeouts(label, answers):
    """Every answer is 408 request_timeout with the JSON error body."""
    timed_out = sum(1 for status, body in answers
                    if status == 408 and body.get("error", {}).get("code") == "request_timeout")
    print(f"{label}: {timed_out} of {len(answers)} answered 408 request_timeout")
    if timed_out != len(answers):
        fail(f"{label}: others got {[a for a in answers if a[0] != 408][:3]}")


def check_service(label, probe, rss, bound_bytes):
    """/healthz answered in time throughout and RSS stayed within bound_bytes."""
    probe.check(label)
    rss.check(label, bound_bytes)


def half_request_lines(binary):
    """The reported outage: 300 connections that each send half a request line and wait made
    /healthz go unanswered for 30 s. Now /healthz answers throughout and each of them gets 408
    at the header timeout."""
    server = Server(binary, *SHORT_TIMEOUTS)
    try:
        with RssSampler(server) as rss, HealthProbe(server.port) as probe:
            socks = open_idle(server.port, 300)
            for s in socks:
                s.sendall(b"GET /heal")
            answers = answers_of(socks, TIMEOUT_S + 3)
        expect_timeouts("half_request_lines", answers)
        check_service("half_request_lines", probe, rss, 64 * MIB)
    finally:
        server.stop()


def slow_headers(binary):
    """200 clients sending one header byte per second: each gets 408 at the header timeout."""
    server = Server(binary, *SHORT_TIMEOUTS)
    count = 200
    header = b"GET /v1/models HTTP/1.1\r\nHost: slow\r\nX-Slow: " + b"a" * 64
    try:
        with RssSampler(server) as rss, HealthProbe(server.port) as probe:
            socks = open_idle(server.port, count)
            t0 = time.monotonic()
            for i in range(TIMEOUT_S + 3):
                for s in socks:
                    try:
                        s.send(header[i:i + 1])
                    except OSError:
                        pass
                time.sleep(1.0)
            answers = answers_of(socks, 1.0)
            elapsed_s = time.monotonic() - t0
        print(f"slow_headers: {count} clients at 1 byte/s for {elapsed_s:.1f} s")
        expect_timeouts("slow_headers", answers)
        check_service("slow_headers", probe, rss, 64 * MIB)
    finally:
        server.stop()


def oversized(binary):
    """Request lines, headers and declared bodies over the limits, 100 of each from 50 clients
    at once."""
    server = Server(binary)
    cases = [
        (b"GET /" + b"a" * 9000 + b" HTTP/1.1\r\nHost: x\r\n\r\n", 414, "uri_too_long"),
        (b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Big: " + b"b" * 20000 + b"\r\n\r\n", 431,
         "headers_too_large"),
        (b"POST /v1/simulate HTTP/1.1\r\nHost: x\r\nContent-Length: 5000000\r\n\r\n{", 413,
         "payload_too_large"),
        (b"POST /v1/simulate HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n\r\n", 411,
         "length_required"),
    ]
    results = {}
    lock = threading.Lock()
    work = [(data, i) for i, (data, _, _) in enumerate(cases) for _ in range(100)]

    def client():
        # 50 clients at a time take the 400 requests between them.
        while True:
            with lock:
                if not work:
                    return
                data, key = work.pop()
            answer = raw_request(server.port, data)
            with lock:
                results.setdefault(key, []).append(answer)

    try:
        with RssSampler(server) as rss, HealthProbe(server.port) as probe:
            threads = [threading.Thread(target=client) for _ in range(50)]
            for t in threads:
                t.start()
            for t in threads:
                t.join()
            time.sleep(1.0)
        for i, (_, want_status, want_code) in enumerate(cases):
            for status, body in results[i]:
                expect_refusal(status, body, want_status, want_code, f"oversized case {want_code}")
            print(f"oversized: 100 x {want_code} -> {want_status}")
        check_service("oversized", probe, rss, 64 * MIB)
    finally:
        server.stop()


def stalled_body(binary):
    """100 uploads that declare 2 MB and send 1 KB: 408 at the body timeout; afterwards the
    server takes uploads again."""
    server = Server(binary, *SHORT_TIMEOUTS)
    count = 100
    head = b"POST /v1/diagnoses HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n" \
           b"Content-Length: 2000000\r\n\r\n"
    try:
        with RssSampler(server) as rss, HealthProbe(server.port) as probe:
            socks = open_idle(server.port, count)
            t0 = time.monotonic()
            for s in socks:
                s.sendall(head + b"{" + b" " * 1023)
            answers = answers_of(socks, TIMEOUT_S * 3)
            waited_s = time.monotonic() - t0
            status, body = server.call("POST", "/v1/simulate", body=json.dumps({
                "model": "paper-ideal", "start": {"slew": 0, "luff": 45, "hoist": 1},
                "bcb": {"slew": {"tp1": 1, "tp2": 1, "tf": 4, "dist": 20}}, "duration": 6}))
        print(f"stalled_body: {count} stalled 2 MB uploads answered within {waited_s:.1f} s; "
              f"a POST /v1/simulate afterwards: {status}")
        expect_timeouts("stalled_body", answers)
        if status != 200:
            fail(f"stalled_body: POST /v1/simulate after the stalls: {status} {body}")
        check_service("stalled_body", probe, rss, 64 * MIB)
    finally:
        server.stop()


def diagnosis_body(rows):
    """A diagnosis request of about 40 bytes per row whose last CSV row is bad, so the server
    reads the whole run before refusing it."""
    lines = ["t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate,slew,luff,hoist,"
             "swing_tangential,swing_radial"]
    lines += [f"{i * 0.01:.2f},0,0,0,10,45,1,0,0" for i in range(rows)]
    lines.append(f"{rows * 0.01:.2f},x,0,0,10,45,1,0,0")
    return json.dumps({"model": "paper-ideal",
                       "runs": [{"name": "big", "csv": "\n".join(lines) + "\n"}]}).encode()


def large_diagnoses(binary):
    """48 concurrent 3 MB diagnosis bodies, three rounds: each read whole and refused with the
    bad row's line; RSS stays within the body buffer budget and what parsing it costs."""
    server = Server(binary)
    body = diagnosis_body(90000)
    statuses = []
    lock = threading.Lock()

    def client():
        status, answer = server.call("POST", "/v1/diagnoses", body=body, timeout=60)
        with lock:
            statuses.append((status, answer.get("error", {}).get("path") if isinstance(answer, dict) else answer))

    try:
        with RssSampler(server) as rss, HealthProbe(server.port) as probe:
            t0 = time.monotonic()
            for _ in range(3):
                threads = [threading.Thread(target=client) for _ in range(48)]
                for t in threads:
                    t.start()
                for t in threads:
                    t.join()
            elapsed_s = time.monotonic() - t0
        refused = sum(1 for status, path in statuses if status == 400 and str(path).startswith("runs"))
        print(f"large_diagnoses: 144 bodies of {len(body) / MIB:.1f} MiB in {elapsed_s:.1f} s, "
              f"{refused} refused with the bad row's path")
        if refused != len(statuses):
            fail(f"large_diagnoses: answers {sorted(set(statuses), key=str)[:3]}")
        check_service("large_diagnoses", probe, rss, 400 * MIB)
    finally:
        server.stop()


SCENARIOS = {f.__name__: f for f in (half_request_lines, idle_connections, slow_headers,
                                     oversized, stalled_body, large_diagnoses)}

if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in SCENARIOS:
        fail("usage: abuse.py " + "|".join(SCENARIOS) + " SERVER_BIN")
    SCENARIOS[sys.argv[1]](sys.argv[2])
