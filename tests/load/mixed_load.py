"""A mixed load on the real swingfree-server for SECONDS (default 20): keep-alive clients doing
cache hits, cache misses (new jobs), simulations and live sessions, while a prober asks /healthz
on fresh connections every 50 ms and RSS is sampled. Prints p50/p99 latency per kind, RSS, and
checks that every acknowledged job (202) completes and is in the database.

usage: mixed_load.py SERVER_BIN [SECONDS] [CLIENTS]
"""

import json
import sqlite3
import sys
import threading
import time

from loadlib import HealthProbe, RssSampler, Server, fail, percentile

MIB = 1 << 20


def maneuver(end_slew, simulated_s=20):
    return json.dumps({"start": {"slew": 0, "luff": 45, "hoist": 1},
                       "end": {"slew": end_slew, "luff": 40, "hoist": 1},
                       "model": "paper-ideal", "options": {"simulated_duration": simulated_s}})


SIMULATE = json.dumps({"model": "paper-ideal", "start": {"slew": 10, "luff": 45, "hoist": 1},
                       "bcb": {"slew": {"tp1": 1, "tp2": 1, "tf": 4, "dist": 20}}, "duration": 6})
SESSION = json.dumps({"model": "paper-servo", "start": {"slew": 10, "luff": 60, "hoist": 1.2}})
ADVANCE = json.dumps({"duration_s": 0.2, "slew_rate": 5})


class Client(threading.Thread):
    """One keep-alive connection cycling through the four kinds of request."""

    def __init__(self, server, index, deadline, stats):
        super().__init__(daemon=True)
        self.server, self.index, self.deadline, self.stats = server, index, deadline, stats
        self.conn = server.connection()
        self.misses = 0

    def call(self, kind, method, path, body=None):
        t0 = time.perf_counter()
        headers = {"Content-Type": "application/json"} if body is not None else {}
        try:
            self.conn.request(method, path, body=body, headers=headers)
            res = self.conn.getresponse()
            data = res.read()
        except OSError as e:
            self.conn.close()
            self.conn = self.server.connection()
            self.stats.error(kind, repr(e))
            return None, None
        self.stats.record(kind, (time.perf_counter() - t0) * 1e3, res.status)
        return res.status, (json.loads(data) if data else None)

    def run(self):
        hit = maneuver(30)
        while time.monotonic() < self.deadline:
            self.call("hit", "POST", "/v1/maneuvers", hit)
            self.misses += 1
            # A distinct end slew per client and miss (0.01 deg apart, 1,000 per client): a new
            # key, a new job.
            end_slew = round(-170 + (self.index * 1000 + self.misses % 1000) * 0.01, 2)
            status, body = self.call("miss", "POST", "/v1/maneuvers", maneuver(end_slew))
            if status == 202:
                self.stats.acknowledge(body["id"])
            self.call("simulate", "POST", "/v1/simulate", SIMULATE)
            status, body = self.call("session", "POST", "/v1/sessions", SESSION)
            if status == 201:
                for _ in range(3):
                    self.call("session", "POST", f"/v1/sessions/{body['id']}/advance", ADVANCE)
                self.call("session", "DELETE", f"/v1/sessions/{body['id']}")
        self.conn.close()


class Stats:
    def __init__(self):
        self.lock = threading.Lock()
        self.latencies = {}
        self.statuses = {}
        self.errors = []
        self.acknowledged = []

    def record(self, kind, ms, status):
        with self.lock:
            self.latencies.setdefault(kind, []).append(ms)
            self.statuses.setdefault(kind, {}).setdefault(status, 0)
            self.statuses[kind][status] += 1

    def error(self, kind, what):
        with self.lock:
            self.errors.append((kind, what))

    def acknowledge(self, job_id):
        with self.lock:
            self.acknowledged.append(job_id)


def main():
    if len(sys.argv) < 2:
        fail("usage: mixed_load.py SERVER_BIN [SECONDS] [CLIENTS]")
    seconds = float(sys.argv[2]) if len(sys.argv) > 2 else 20.0
    clients = int(sys.argv[3]) if len(sys.argv) > 3 else 16
    # A queue deep enough that no miss is refused: the point is that none is lost.
    server = Server(sys.argv[1], "--workers", "2", "--queue-limit", "100000")
    stats = Stats()
    try:
        status, _ = server.call("POST", "/v1/maneuvers?wait=30", maneuver(30))
        if status != 200:
            fail(f"warming the cache: {status}")
        with RssSampler(server) as rss, HealthProbe(server.port) as probe:
            t0 = time.monotonic()
            threads = [Client(server, i, t0 + seconds, stats) for i in range(clients)]
            for t in threads:
                t.start()
            for t in threads:
                t.join()
            elapsed_s = time.monotonic() - t0
        total = sum(len(v) for v in stats.latencies.values())
        print(f"mixed_load: {clients} clients for {elapsed_s:.1f} s, {total} requests "
              f"({total / elapsed_s:.0f}/s), {len(stats.acknowledged)} jobs acknowledged")
        for kind in ("hit", "miss", "simulate", "session"):
            lat = stats.latencies.get(kind, [])
            print(f"  {kind:9s} {len(lat):6d} requests  p50 {percentile(lat, 0.5):7.2f} ms  "
                  f"p99 {percentile(lat, 0.99):7.2f} ms  statuses {stats.statuses.get(kind)}")
        probe.check("mixed_load")
        rss.check("mixed_load", 256 * MIB)
        if stats.errors:
            fail(f"{len(stats.errors)} requests failed, first {stats.errors[0]}")
        unexpected = {k: v for k, v in stats.statuses.items()
                      if set(v) - {"hit": {200}, "miss": {202, 200}, "simulate": {200},
                                   "session": {200, 201, 204}}[k]}
        if unexpected:
            fail(f"unexpected statuses: {unexpected}")

        # Every acknowledged job ends done, and is a row of the database.
        t_drain = time.monotonic()
        for job_id in stats.acknowledged:
            while True:
                status, job = server.call("GET", f"/v1/jobs/{job_id}")
                if status != 200:
                    fail(f"acknowledged job {job_id}: GET answered {status}")
                if job["state"] == "done":
                    break
                if job["state"] in ("failed", "cancelled") or time.monotonic() - t_drain > 300:
                    fail(f"acknowledged job {job_id} is {job['state']}")
                time.sleep(0.05)
        with sqlite3.connect(server.db) as db:
            done = {row[0] for row in db.execute("SELECT id FROM jobs WHERE state = 'done'")}
        missing = [j for j in stats.acknowledged if j not in done]
        if missing:
            fail(f"{len(missing)} acknowledged jobs are not done in the database: {missing[:5]}")
        print(f"mixed_load: all {len(stats.acknowledged)} acknowledged jobs done "
              f"(drained in {time.monotonic() - t_drain:.1f} s)")
    finally:
        server.stop()


if __name__ == "__main__":
    main()
