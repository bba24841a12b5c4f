#!/usr/bin/env python3
"""Checks ribfarm's Kubernetes manifests and compose file: each parses as YAML and holds
the fields that make the farm work (a single-replica coordinator StatefulSet with a volume
claim mounted at its state directory, a worker Deployment, a Service with the farm port,
CURVE keys from Secrets, non-root containers). Prints one line per problem; exits 1 on any.
    validate-manifests.py KUBERNETES_DIR COMPOSE_FILE
"""
import pathlib
import sys

import yaml

problems = []


def need(condition, where, what):
    if not condition:
        problems.append(f"{where}: {what}")


def container_args(spec):
    return [a for c in spec["template"]["spec"]["containers"] for a in c.get("args", [])]


def check_kubernetes(directory):
    docs = {}
    for path in sorted(pathlib.Path(directory).glob("*.yaml")):
        for doc in yaml.safe_load_all(path.read_text()):
            if not doc:
                continue
            where = f"{path.name}: {doc.get('kind')}/{doc.get('metadata', {}).get('name')}"
            for field in ("apiVersion", "kind", "metadata"):
                need(field in doc, where, f"no {field}")
            docs[(doc["kind"], doc["metadata"]["name"])] = (where, doc)

    where, sts = docs.get(("StatefulSet", "ribfarm-coordinator"), ("coordinator", None))
    need(sts is not None, "kubernetes", "no StatefulSet ribfarm-coordinator")
    if sts:
        spec = sts["spec"]
        need(spec.get("replicas") == 1, where, "a farm has exactly one coordinator (replicas: 1)")
        claims = [t["metadata"]["name"] for t in spec.get("volumeClaimTemplates", [])]
        need(claims, where, "no volumeClaimTemplates for the state")
        mounts = {m["mountPath"]: m["name"] for c in spec["template"]["spec"]["containers"] for m in c.get("volumeMounts", [])}
        need(mounts.get("/var/lib/ribfarm") in claims, where, "state directory not on the persistent volume")
        need(mounts.get("/srv/ribfarm") in claims, where, "output directory not on the persistent volume")
        args = container_args(spec)
        need(any(a.startswith("--state=/var/lib/ribfarm") for a in args), where, "--state not under /var/lib/ribfarm")
        need(any(a.startswith("--curve-key=") for a in args), where, "no --curve-key")
        need(any(a.startswith("--authorized-keys=") for a in args), where, "no --authorized-keys")
        need(spec["template"]["spec"].get("securityContext", {}).get("runAsNonRoot") is True, where, "not runAsNonRoot")

    where, dep = docs.get(("Deployment", "ribfarm-worker"), ("worker", None))
    need(dep is not None, "kubernetes", "no Deployment ribfarm-worker")
    if dep:
        args = container_args(dep["spec"])
        need(any(a == "--coordinator=tcp://ribfarm-coordinator:7370" for a in args), where, "workers do not reach the Service")
        need(any(a.startswith("--coordinator-key=") for a in args), where, "no --coordinator-key")
        need(any(a.startswith("--key=") for a in args), where, "no --key")
        need(isinstance(dep["spec"].get("replicas"), int), where, "no replica count")

    where, svc = docs.get(("Service", "ribfarm-coordinator"), ("service", None))
    need(svc is not None, "kubernetes", "no Service ribfarm-coordinator")
    if svc:
        need(any(p.get("port") == 7370 for p in svc["spec"]["ports"]), where, "no port 7370")
        if sts:
            need(svc["spec"]["selector"].items() <= sts["spec"]["template"]["metadata"]["labels"].items(), where,
                 "selector does not match the coordinator's pods")

    secrets = {name for kind, name in docs if kind == "Secret"}
    for kind, name in list(docs):
        where, doc = docs[(kind, name)]
        if kind in ("StatefulSet", "Deployment"):
            for v in doc["spec"]["template"]["spec"].get("volumes", []):
                if "secret" in v:
                    need(v["secret"]["secretName"] in secrets, where, f"Secret {v['secret']['secretName']} not defined")


def check_compose(path):
    doc = yaml.safe_load(pathlib.Path(path).read_text())
    services = doc.get("services", {})
    for name in ("coordinator", "worker"):
        need(name in services, path, f"no service {name}")
    if "coordinator" in services:
        cmd = services["coordinator"].get("command", [])
        need(any(a.startswith("--curve-key=") for a in cmd), path, "coordinator without --curve-key")
        need(any(v.startswith("state:") for v in services["coordinator"].get("volumes", [])), path, "no state volume")
    if "worker" in services:
        cmd = services["worker"].get("command", [])
        need("--coordinator=tcp://coordinator:7370" in cmd, path, "worker does not reach the coordinator service")


check_kubernetes(sys.argv[1])
check_compose(sys.argv[2])
for p in problems:
    print(f"validate-manifests: {p}")
if not problems:
    print("validate-manifests: Kubernetes manifests and compose file hold what the farm needs")
sys.exit(1 if problems else 0)
