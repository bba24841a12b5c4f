# Workers: a Deployment that scales horizontally (kubectl scale deployment ribfarm-worker
# --replicas=200, or an autoscaler on the coordinator's ribfarm_tasks_pending metric). All
# replicas share one worker key pair; its public key is in ribfarm-authorized-keys.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: ribfarm-worker
  labels: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: worker}
spec:
  replicas: 4
  selector:
    matchLabels: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: worker}
  strategy:
    # Upgrading replaces workers a few at a time; their leases are re-run elsewhere.
    type: RollingUpdate
    rollingUpdate: {maxUnavailable: 25%, maxSurge: 25%}
  template:
    metadata:
      labels: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: worker}
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 7370
        runAsGroup: 7370
        fsGroup: 7370
      terminationGracePeriodSeconds: 15
      containers:
        - name: worker
          image: ribfarm:latest
          args:
            - ribfarm-worker
            - --coordinator=tcp://ribfarm-coordinator:7370
            - --coordinator-key=/run/ribfarm/coordinator/coordinator.pub
            - --key=/run/ribfarm/worker/worker.key
            - --cache=/var/cache/ribfarm-worker
            - --cache-mb=16384
          resources:
            requests: {cpu: "8", memory: 16Gi}
            limits: {memory: 32Gi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: cache, mountPath: /var/cache/ribfarm-worker}
            - {name: coordinator-public-key, mountPath: /run/ribfarm/coordinator, readOnly: true}
            - {name: worker-key, mountPath: /run/ribfarm/worker, readOnly: true}
            - {name: tmp, mountPath: /tmp}
      volumes:
        - name: cache
          emptyDir: {sizeLimit: 20Gi}
        - name: coordinator-public-key
          secret:
            secretName: ribfarm-coordinator-key
            items: [{key: coordinator.pub, path: coordinator.pub}]
        - name: worker-key
          secret: {secretName: ribfarm-worker-key, defaultMode: 0400}
        - name: tmp
          emptyDir: {}
