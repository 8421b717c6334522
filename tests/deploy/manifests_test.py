#!/usr/bin/env python3
"""Keeps deploy/ honest against the binaries: every Kubernetes manifest, the systemd unit and the
Containerfile may only use flags, environment variables, ports and paths that exist.

  manifests_test.py REPO_ROOT SWINGFREE_BIN SERVER_BIN

Checks: each flag a container or the unit passes is in that binary's (subcommand's) --help; each
SWINGFREE_* variable is in swingfree-server --help; every other variable is one Kubernetes sets
for that workload; each absolute path a command uses lies under one of the container's volume
mounts or is a path the image creates; ConfigMap files and PVC claims exist; ports, probe ports
and the Service's targetPort agree, and the probe paths answer 200 from a real server; the shard
count agrees with completions; every container requests resources; the Containerfile builds on
Debian 12 with deploy/install-deps.sh, runs as the manifests' non-root uid, installs the package
of every shared library the binaries link and copies the binaries where the manifests run them.
"""
import glob
import os
import re
import shlex
import subprocess
import sys
import tempfile
import time
import urllib.request

import yaml

ROOT, SWINGFREE, SERVER = sys.argv[1:4]
failures = []


def check(ok, message):
    if not ok:
        failures.append(message)


def help_text(binary, sub=None):
    args = [binary] + ([sub] if sub else []) + ["--help"]
    out = subprocess.run(args, capture_output=True, text=True, timeout=30)
    check(out.returncode == 0, f"{' '.join(args)}: exit {out.returncode}")
    return out.stdout


SERVER_HELP = help_text(SERVER)
SERVER_ENV = set(re.findall(r"\[(SWINGFREE_[A-Z_]+)\]", SERVER_HELP))
BINARIES = {"swingfree": SWINGFREE, "swingfree-server": SERVER}
# Variables Kubernetes itself sets, by workload kind (Indexed Jobs get the completion index).
K8S_ENV = {"JOB_COMPLETION_INDEX"}

# --- the image: what it installs, creates and runs as ---
containerfile = open(os.path.join(ROOT, "deploy/container/Containerfile")).read()
stages = re.findall(r"^FROM (\S+)", containerfile, re.M)
check(len(stages) >= 2, "Containerfile: not multi-stage")
check(all(s.startswith("debian:12") for s in stages), f"Containerfile: not Debian 12: {stages}")
check("deploy/install-deps.sh --build-only" in containerfile,
      "Containerfile: the build stage does not install with deploy/install-deps.sh")
user = re.findall(r"^USER (\S+)", containerfile, re.M)
check(user and user[-1] not in ("0", "root"), f"Containerfile: runs as {user}")
IMAGE_UID = int(user[-1]) if user and user[-1].isdigit() else None
IMAGE_PATHS = set(re.findall(r"^COPY (?:--from=\S+ )?\S+ (\S+)", containerfile, re.M))
IMAGE_PATHS |= set(re.findall(r"^(?:WORKDIR|VOLUME) (\S+)", containerfile, re.M))
runtime = containerfile[containerfile.rindex("\nFROM "):]
runtime_packages = set(re.findall(r"apt-get install -y --no-install-recommends ([^\\\n&]+)",
                                  runtime)[0].split())
# Essential or required in debian:12-slim already.
base_packages = {"libc6", "libgcc-s1", "libstdc++6", "zlib1g"}


def package_of(lib):
    """The Debian package owning a library, by its path as ldd or dpkg spells it (merged /usr)."""
    real = os.path.realpath(lib)
    for candidate in (lib, real, real.replace("/usr/lib/", "/lib/", 1)):
        out = subprocess.run(["dpkg", "-S", candidate], capture_output=True, text=True)
        if out.returncode == 0:
            return out.stdout.split(":")[0]
    return ""


for name, binary in BINARIES.items():
    check(f"/usr/local/bin/{name}" in IMAGE_PATHS, f"Containerfile: does not install {name}")
    libs = re.findall(r"=> (/\S+)", subprocess.run(["ldd", binary], capture_output=True,
                                                    text=True).stdout)
    for lib in libs:
        owner = package_of(lib)
        check(owner in runtime_packages | base_packages,
              f"Containerfile: {name} links {lib} from {owner or '?'}, not installed at runtime")
for var in re.findall(r"\b(SWINGFREE_[A-Z_]+)=", containerfile):
    check(var in SERVER_ENV, f"Containerfile: ENV {var} is not in swingfree-server --help")


# --- the manifests ---
def command_words(container):
    """The words of the container's command line; a `sh -c SCRIPT` is split into the script's."""
    words = list(container.get("command", [])) + list(container.get("args", []))
    if words[:2] in (["/bin/sh", "-c"], ["sh", "-c"]):
        words = shlex.split(words[2].replace("&&", " && "))
    return words


def invocations(words):
    """(binary name, subcommand or None, arguments) for each swingfree program the words run."""
    found = []
    for i, w in enumerate(words):
        name = os.path.basename(w)
        if name in BINARIES:
            check(w in IMAGE_PATHS or w == name, f"{w}: not where the image installs it")
            rest = []
            for x in words[i + 1:]:
                if x == "&&":
                    break
                rest.append(x)
            sub = rest.pop(0) if name == "swingfree" and rest else None
            found.append((name, sub, rest))
    return found


def arg_value(args, flag):
    """The value after flag in args, or None."""
    return args[args.index(flag) + 1] if flag in args and args.index(flag) + 1 < len(args) else None


docs = []
for path in sorted(glob.glob(os.path.join(ROOT, "deploy/k8s/*.yaml"))):
    with open(path) as f:
        for doc in yaml.safe_load_all(f):
            if doc:
                check({"apiVersion", "kind", "metadata"} <= doc.keys(), f"{path}: incomplete")
                docs.append((os.path.basename(path), doc))
check(len(docs) >= 6, f"deploy/k8s: only {len(docs)} objects")
by_kind = {}
for file, doc in docs:
    by_kind.setdefault(doc["kind"], {})[doc["metadata"]["name"]] = doc
for kind in ("ConfigMap", "PersistentVolumeClaim", "Job", "Deployment", "Service"):
    check(kind in by_kind, f"deploy/k8s: no {kind}")

probe_paths = set()
for file, doc in docs:
    pod = None
    if doc["kind"] in ("Job", "Deployment"):
        pod = doc["spec"]["template"]["spec"]
    if pod is None:
        continue
    where = f"{file} {doc['kind']}/{doc['metadata']['name']}"
    check(pod.get("securityContext", {}).get("runAsNonRoot") is True, f"{where}: may run as root")
    check(pod.get("securityContext", {}).get("runAsUser") == IMAGE_UID,
          f"{where}: runAsUser is not the image's user {IMAGE_UID}")
    volumes = {v["name"]: v for v in pod.get("volumes", [])}
    for v in volumes.values():
        if "configMap" in v:
            check(v["configMap"]["name"] in by_kind.get("ConfigMap", {}),
                  f"{where}: ConfigMap {v['configMap']['name']} not defined")
        if "persistentVolumeClaim" in v:
            check(v["persistentVolumeClaim"]["claimName"] in by_kind.get("PersistentVolumeClaim", {}),
                  f"{where}: PVC {v['persistentVolumeClaim']['claimName']} not defined")
    indexed = doc["kind"] == "Job" and doc["spec"].get("completionMode") == "Indexed"
    for c in pod["containers"]:
        cwhere = f"{where} container {c['name']}"
        check("requests" in c.get("resources", {}), f"{cwhere}: no resource requests")
        env = {e["name"]: e.get("value", "") for e in c.get("env", [])}
        for name in env:
            check(name in SERVER_ENV, f"{cwhere}: env {name} is not in swingfree-server --help")
        words = command_words(c)
        text = " ".join(words)
        for var in re.findall(r"\$\{?([A-Z_]+)\}?", text):
            check(var in env or (var in K8S_ENV and indexed),
                  f"{cwhere}: ${var} is neither set nor provided by Kubernetes here")
        mounts = {m["mountPath"]: m for m in c.get("volumeMounts", [])}
        for m in mounts.values():
            check(m["name"] in volumes, f"{cwhere}: mount of undefined volume {m['name']}")
        progs = invocations(words)
        check(progs, f"{cwhere}: runs no swingfree binary")
        for name, sub, args in progs:
            helptext = help_text(BINARIES[name], sub)
            for a in args:
                if a.startswith("--"):
                    flag = a.split("=")[0]
                    check(re.search(rf"(^|\s){re.escape(flag)}(\s|$)", helptext, re.M),
                          f"{cwhere}: {name} {sub or ''} has no option {flag}")
            for a in args:
                if not a.startswith("/"):
                    continue
                under = [p for p in mounts if a.startswith(p.rstrip("/") + "/")]
                check(under or a in IMAGE_PATHS, f"{cwhere}: path {a} is on no volume")
                for p in under:
                    vol = volumes.get(mounts[p]["name"], {})
                    if "configMap" in vol:
                        cm = by_kind["ConfigMap"].get(vol["configMap"]["name"], {})
                        check(os.path.relpath(a, p) in cm.get("data", {}),
                              f"{cwhere}: {a} is not a file of ConfigMap {vol['configMap']['name']}")
            if name == "swingfree" and sub == "precompute" and indexed:
                shard = arg_value(args, "--shard") or "?/0"
                n = int(shard.split("/")[1])
                check(shard.split("/")[0] == "${JOB_COMPLETION_INDEX}",
                      f"{cwhere}: --shard does not use JOB_COMPLETION_INDEX")
                check(doc["spec"]["completions"] == n,
                      f"{cwhere}: {n} shards but {doc['spec']['completions']} completions")
                check(f"-of-{n}.db" in text, f"{cwhere}: shard file name not -of-{n}")
                merges = [d for d in by_kind["Job"].values() if "merge" in d["metadata"]["name"]]
                check(merges and all(f"-of-{n}.db" in " ".join(command_words(
                    d["spec"]["template"]["spec"]["containers"][0])) for d in merges),
                      f"{cwhere}: the merge Job does not merge the {n} shards")
            if name == "swingfree-server":
                ports = {p["name"]: p["containerPort"] for p in c.get("ports", [])}
                port = arg_value(args, "--port") or env.get("SWINGFREE_PORT")
                check(port is not None and int(port) in ports.values(),
                      f"{cwhere}: serves on {port}, declares {ports}")
                check(arg_value(args, "--host") == "0.0.0.0",
                      f"{cwhere}: listens on {arg_value(args, '--host')}, unreachable from the Service")
                for probe in ("livenessProbe", "readinessProbe"):
                    get = c.get(probe, {}).get("httpGet")
                    check(get is not None, f"{cwhere}: no {probe}")
                    if get:
                        check(get["port"] in ports or get["port"] in ports.values(),
                              f"{cwhere}: {probe} port {get['port']} not declared")
                        probe_paths.add(get["path"])
                check(c["livenessProbe"]["httpGet"]["path"] == "/healthz", f"{cwhere}: liveness")
                check(c["readinessProbe"]["httpGet"]["path"] == "/readyz", f"{cwhere}: readiness")
                seed = arg_value(args, "--seed-db")
                check(seed and any(mounts[p].get("readOnly") for p in mounts
                                   if seed.startswith(p.rstrip("/") + "/")),
                      f"{cwhere}: the seed database is not on a read-only mount")
                for svc in by_kind.get("Service", {}).values():
                    labels = doc["spec"]["template"]["metadata"]["labels"]
                    if all(labels.get(k) == v for k, v in svc["spec"]["selector"].items()):
                        for sp in svc["spec"]["ports"]:
                            check(sp["targetPort"] in ports or sp["targetPort"] in ports.values(),
                                  f"Service {svc['metadata']['name']}: targetPort {sp['targetPort']}")

# --- the systemd unit's command line ---
unit = open(os.path.join(ROOT, "deploy/systemd/swingfree.service")).read()
exec_start = shlex.split(re.search(r"^ExecStart=(.*)$", unit, re.M).group(1))
check(exec_start[0] == "/usr/local/bin/swingfree-server", f"unit runs {exec_start[0]}")
for a in exec_start[1:]:
    if a.startswith("--"):
        check(a in SERVER_HELP, f"swingfree.service: swingfree-server has no option {a}")
for var in re.findall(r"^Environment=([A-Z_]+)=", unit, re.M):
    check(var in SERVER_ENV, f"swingfree.service: {var} is not in swingfree-server --help")

# --- the probe paths answer on a real server (loopback, temporary database) ---
with tempfile.TemporaryDirectory() as tmp:
    server = subprocess.Popen([SERVER, "--host", "127.0.0.1", "--port", "0", "--db",
                               os.path.join(tmp, "db.sqlite"), "--solver", "simulate"],
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        line = server.stdout.readline()
        port = re.match(r"listening on 127\.0\.0\.1:(\d+)", line).group(1)
        for path in sorted(probe_paths):
            status = 0
            for _ in range(50):
                try:
                    status = urllib.request.urlopen(f"http://127.0.0.1:{port}{path}", timeout=5).status
                    break
                except OSError:
                    time.sleep(0.1)
            check(status == 200, f"probe {path}: status {status} from a running server")
    finally:
        server.terminate()
        server.wait(timeout=10)

if failures:
    print("FAIL:\n  " + "\n  ".join(failures), file=sys.stderr)
    sys.exit(1)
print(f"ok: {len(docs)} Kubernetes objects, the unit and the Containerfile agree with the binaries")
