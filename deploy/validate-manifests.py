#!/usr/bin/env python3
"""Checks ribfarm's Kubernetes manifests and compose file: each parses as YAML and holds
the fields that make the farm work (a single-replica coordinator StatefulSet with a volume
claim mounted at its state directory, a worker Deployment, a Service with the farm port,
CURVE keys from Secrets, non-root containers). KUBERNETES_DIR/standby holds the variant of two
coordinators on PostgreSQL (a Deployment of two replicas with the state a postgresql:// URI,
each advertising its pod's IP, the files on a ReadWriteMany claim, a PostgreSQL Service).
Prints one line per problem; exits 1 on any.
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


def load_manifests(directory):
    docs = {}
    for path in sorted(pathlib.Path(directory).glob("*.yaml")):
        for doc in yaml.safe_load_all(path.read_text()):
            if not doc:
                continue
            where = f"{path.name}: {doc.get('kind')}/{doc.get('metadata', {}).get('name')}"
            for field in ("apiVersion", "kind", "metadata"):
                need(field in doc, where, f"no {field}")
            docs[(doc["kind"], doc["metadata"]["name"])] = (where, doc)
    return docs


def check_secrets(docs, secrets):
    for kind, name in list(docs):
        where, doc = docs[(kind, name)]
        if kind in ("StatefulSet", "Deployment"):
            for v in doc["spec"]["template"]["spec"].get("volumes", []):
                if "secret" in v:
                    need(v["secret"]["secretName"] in secrets, where, f"Secret {v['secret']['secretName']} not defined")


def check_kubernetes(directory):
    docs = load_manifests(directory)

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

    check_secrets(docs, {name for kind, name in docs if kind == "Secret"})
    return docs


def check_standby(directory, shared):
    docs = load_manifests(directory)
    where, dep = docs.get(("Deployment", "ribfarm-coordinator"), ("standby", None))
    need(dep is not None, "kubernetes/standby", "no Deployment ribfarm-coordinator")
    if dep:
        spec = dep["spec"]
        need(isinstance(spec.get("replicas"), int) and spec["replicas"] >= 2, where, "a standby needs 2 replicas or more")
        args = container_args(spec)
        need(any(a.startswith("--state=postgresql://") for a in args), where, "--state is not a postgresql:// URI")
        need("--advertise=tcp://$(POD_IP):7370" in args, where, "no --advertise of the pod's IP")
        env = [e["name"] for c in spec["template"]["spec"]["containers"] for e in c.get("env", [])]
        need("POD_IP" in env, where, "no POD_IP from the downward API")
        need(any(a.startswith("--state-files=/var/lib/ribfarm") for a in args), where, "--state-files not under /var/lib/ribfarm")
        need(any(a.startswith("--curve-key=") for a in args), where, "no --curve-key")
        claims = {v["name"]: v["persistentVolumeClaim"]["claimName"] for v in spec["template"]["spec"].get("volumes", [])
                  if "persistentVolumeClaim" in v}
        mounts = {m["mountPath"]: m["name"] for c in spec["template"]["spec"]["containers"] for m in c.get("volumeMounts", [])}
        for path in ("/var/lib/ribfarm", "/srv/ribfarm"):
            claim = docs.get(("PersistentVolumeClaim", claims.get(mounts.get(path), "")))
            need(claim is not None and "ReadWriteMany" in claim[1]["spec"].get("accessModes", []), where,
                 f"{path} is not on a ReadWriteMany claim both replicas mount")
        need(spec["template"]["spec"].get("securityContext", {}).get("runAsNonRoot") is True, where, "not runAsNonRoot")
        where_svc, svc = docs.get(("Service", "ribfarm-coordinator"), ("standby", None))
        need(svc is not None and any(p.get("port") == 7370 for p in svc["spec"]["ports"]), where_svc,
             "no Service ribfarm-coordinator with port 7370")
    where, pg = docs.get(("Service", "ribfarm-postgres"), ("standby", None))
    need(pg is not None and any(p.get("port") == 5432 for p in pg["spec"]["ports"]), where,
         "no Service ribfarm-postgres with port 5432")
    secrets = {name for kind, name in list(docs) + list(shared) if kind == "Secret"}
    check_secrets(docs, secrets)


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


shared = check_kubernetes(sys.argv[1])
check_standby(pathlib.Path(sys.argv[1]) / "standby", shared)
check_compose(sys.argv[2])
for p in problems:
    print(f"validate-manifests: {p}")
if not problems:
    print("validate-manifests: Kubernetes manifests and compose file hold what the farm needs")
sys.exit(1 if problems else 0)
