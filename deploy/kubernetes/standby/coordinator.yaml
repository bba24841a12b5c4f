# Two coordinators on one PostgreSQL database (docs/operations.md, "Two coordinators on
# PostgreSQL"): a Deployment of two replicas, one leading, one standing by, behind the same
# Service the workers reach (../worker.yaml). A connection that lands on the standby hears
# where the leader's pod is (--advertise: the pod's IP) and goes there. Blobs, tiles and
# frames are on a ReadWriteMany claim both replicas mount. Apply instead of ../coordinator.yaml:
#   kubectl apply -f deploy/kubernetes/secrets.example.yaml -f deploy/kubernetes/worker.yaml \
#                 -f deploy/kubernetes/standby/
apiVersion: v1
kind: Service
metadata:
  name: ribfarm-coordinator
  labels: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: coordinator}
spec:
  selector: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: coordinator}
  ports:
    - {name: farm, port: 7370, targetPort: farm}
    - {name: metrics, port: 9370, targetPort: metrics}
---
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: ribfarm-shared-files
  labels: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: coordinator}
spec:
  # Both coordinators read and write it: a file system many nodes mount (NFS, CephFS).
  accessModes: [ReadWriteMany]
  resources:
    requests: {storage: 200Gi}
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: ribfarm-coordinator
  labels: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: coordinator}
spec:
  replicas: 2
  selector:
    matchLabels: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: coordinator}
  strategy:
    # One replica at a time: the other leads (or takes over) meanwhile.
    type: RollingUpdate
    rollingUpdate: {maxUnavailable: 1, maxSurge: 0}
  template:
    metadata:
      labels: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: coordinator}
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9370"
        prometheus.io/path: /metrics
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 7370
        runAsGroup: 7370
        fsGroup: 7370
      # SIGTERM: the leader gives the lease up, and the standby leads within a second.
      terminationGracePeriodSeconds: 30
      affinity:
        podAntiAffinity:
          preferredDuringSchedulingIgnoredDuringExecution:
            - weight: 100
              podAffinityTerm:
                topologyKey: kubernetes.io/hostname
                labelSelector:
                  matchLabels: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: coordinator}
      containers:
        - name: coordinator
          image: ribfarm:latest
          env:
            - name: POD_IP
              valueFrom: {fieldRef: {fieldPath: status.podIP}}
            - name: PGPASSWORD
              valueFrom: {secretKeyRef: {name: ribfarm-postgres, key: password}}
          args:
            - ribfarm-coordinator
            - --listen=tcp://0.0.0.0:7370
            - --advertise=tcp://$(POD_IP):7370
            - --state=postgresql://ribfarm@ribfarm-postgres:5432/ribfarm
            - --state-files=/var/lib/ribfarm/state
            - --curve-key=/run/ribfarm/coordinator/coordinator.key
            - --authorized-keys=/run/ribfarm/authorized
            - --output-root=/srv/ribfarm
            - --metrics-port=9370
            - --metrics-host=0.0.0.0
          ports:
            - {name: farm, containerPort: 7370}
            - {name: metrics, containerPort: 9370}
          # Both replicas answer: the standby's metrics say ribfarm_leader 0.
          readinessProbe:
            httpGet: {path: /metrics, port: metrics}
            periodSeconds: 5
          livenessProbe:
            httpGet: {path: /metrics, port: metrics}
            periodSeconds: 10
            failureThreshold: 6
          resources:
            requests: {cpu: "2", memory: 4Gi}
            limits: {memory: 16Gi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: shared, mountPath: /var/lib/ribfarm, subPath: state}
            - {name: shared, mountPath: /srv/ribfarm, subPath: output}
            - {name: coordinator-key, mountPath: /run/ribfarm/coordinator, readOnly: true}
            - {name: authorized, mountPath: /run/ribfarm/authorized, readOnly: true}
            - {name: tmp, mountPath: /tmp}
      volumes:
        - name: shared
          persistentVolumeClaim: {claimName: ribfarm-shared-files}
        - name: coordinator-key
          secret: {secretName: ribfarm-coordinator-key, defaultMode: 0400}
        - name: authorized
          secret: {secretName: ribfarm-authorized-keys, defaultMode: 0444}
        - name: tmp
          emptyDir: {}
