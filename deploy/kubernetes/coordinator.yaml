# The coordinator: a StatefulSet of one (there is one coordinator per farm) with a
# persistent volume for its SQLite state and the frames it writes, and a Service that
# workers and clients connect to. CURVE keys come from the Secrets in secrets.example.yaml.
#   kubectl apply -f deploy/kubernetes/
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
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: ribfarm-coordinator
  labels: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: coordinator}
spec:
  serviceName: ribfarm-coordinator
  replicas: 1
  selector:
    matchLabels: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: coordinator}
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
      # A restarted pod resumes every job from /var/lib/ribfarm/state.
      terminationGracePeriodSeconds: 30
      containers:
        - name: coordinator
          image: ribfarm:latest
          args:
            - ribfarm-coordinator
            - --listen=tcp://0.0.0.0:7370
            - --state=/var/lib/ribfarm/state
            - --curve-key=/run/ribfarm/coordinator/coordinator.key
            - --authorized-keys=/run/ribfarm/authorized
            - --output-root=/srv/ribfarm
            - --metrics-port=9370
            - --metrics-host=0.0.0.0
          ports:
            - {name: farm, containerPort: 7370}
            - {name: metrics, containerPort: 9370}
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
            - {name: data, mountPath: /var/lib/ribfarm, subPath: state}
            - {name: data, mountPath: /srv/ribfarm, subPath: output}
            - {name: coordinator-key, mountPath: /run/ribfarm/coordinator, readOnly: true}
            - {name: authorized, mountPath: /run/ribfarm/authorized, readOnly: true}
            - {name: tmp, mountPath: /tmp}
      volumes:
        - name: coordinator-key
          secret: {secretName: ribfarm-coordinator-key, defaultMode: 0400}
        - name: authorized
          secret: {secretName: ribfarm-authorized-keys, defaultMode: 0444}
        - name: tmp
          emptyDir: {}
  volumeClaimTemplates:
    - metadata:
        name: data
      spec:
        accessModes: [ReadWriteOnce]
        resources:
          requests: {storage: 200Gi}
