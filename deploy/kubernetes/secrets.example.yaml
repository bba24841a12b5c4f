# The CURVE keys as Secrets. Do not commit real keys: make them with `ribfarm keygen` and
# create the Secrets from the files (docs/operations.md, "Kubernetes"):
#   ribfarm keygen -o coordinator; ribfarm keygen -o worker; ribfarm keygen -o client
#   kubectl create secret generic ribfarm-coordinator-key --from-file=coordinator.key --from-file=coordinator.pub
#   kubectl create secret generic ribfarm-worker-key --from-file=worker.key
#   kubectl create secret generic ribfarm-authorized-keys --from-file=worker.pub --from-file=client.pub
# This file shows their shape; its values are placeholders the coordinator refuses.
apiVersion: v1
kind: Secret
metadata:
  name: ribfarm-coordinator-key
type: Opaque
stringData:
  coordinator.key: "REPLACE: the Z85 secret key line of coordinator.key"
  coordinator.pub: "REPLACE: the Z85 public key line of coordinator.pub"
---
apiVersion: v1
kind: Secret
metadata:
  name: ribfarm-worker-key
type: Opaque
stringData:
  worker.key: "REPLACE: the Z85 secret key line of worker.key"
---
apiVersion: v1
kind: Secret
metadata:
  name: ribfarm-authorized-keys
type: Opaque
stringData:
  worker.pub: "REPLACE: the Z85 public key line of worker.pub"
  client.pub: "REPLACE: the Z85 public key line of client.pub"
