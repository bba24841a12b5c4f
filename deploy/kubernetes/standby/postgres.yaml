# The coordinators' PostgreSQL server: a StatefulSet of one with its own volume, and the
# Service the coordinators' --state URI names (ribfarm-postgres:5432). A managed database
# (or a replicated PostgreSQL operator) serves as well: point the URI at it instead.
apiVersion: v1
kind: Secret
metadata:
  name: ribfarm-postgres
type: Opaque
stringData:
  password: "REPLACE: the ribfarm role's password"
---
apiVersion: v1
kind: Service
metadata:
  name: ribfarm-postgres
  labels: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: postgres}
spec:
  selector: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: postgres}
  ports:
    - {name: postgres, port: 5432, targetPort: postgres}
---
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: ribfarm-postgres
  labels: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: postgres}
spec:
  serviceName: ribfarm-postgres
  replicas: 1
  selector:
    matchLabels: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: postgres}
  template:
    metadata:
      labels: {app.kubernetes.io/name: ribfarm, app.kubernetes.io/component: postgres}
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 999
        runAsGroup: 999
        fsGroup: 999
      containers:
        - name: postgres
          image: postgres:15
          env:
            - {name: POSTGRES_USER, value: ribfarm}
            - {name: POSTGRES_DB, value: ribfarm}
            - name: POSTGRES_PASSWORD
              valueFrom: {secretKeyRef: {name: ribfarm-postgres, key: password}}
            - {name: PGDATA, value: /var/lib/postgresql/data/pgdata}
          ports:
            - {name: postgres, containerPort: 5432}
          readinessProbe:
            exec: {command: [pg_isready, -U, ribfarm, -d, ribfarm]}
            periodSeconds: 5
          volumeMounts:
            - {name: data, mountPath: /var/lib/postgresql/data}
            - {name: run, mountPath: /var/run/postgresql}
          securityContext:
            allowPrivilegeEscalation: false
            capabilities: {drop: [ALL]}
      volumes:
        - name: run
          emptyDir: {}
  volumeClaimTemplates:
    - metadata:
        name: data
      spec:
        accessModes: [ReadWriteOnce]
        resources:
          requests: {storage: 20Gi}
