# swingfree-server replicas. Each serves the merged database read-only (--seed-db, shared by all)
# and computes its own misses into a private cache on an emptyDir. Liveness: /healthz (the
# process answers); readiness: /readyz (workers running, database answering). Sizing
# (docs/deploy.md): the process stays under 16 MiB; a miss holds one core per worker for about
# 0.6 s, cached answers take well under 1 ms.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: swingfree-server
  labels: {app.kubernetes.io/name: swingfree, app.kubernetes.io/component: server}
spec:
  replicas: 2
  selector:
    matchLabels: {app.kubernetes.io/name: swingfree, app.kubernetes.io/component: server}
  template:
    metadata:
      labels: {app.kubernetes.io/name: swingfree, app.kubernetes.io/component: server}
    spec:
      securityContext: {runAsNonRoot: true, runAsUser: 10001, runAsGroup: 10001, fsGroup: 10001}
      containers:
        - name: server
          image: swingfree:latest
          command: ["/usr/local/bin/swingfree-server"]
          args: ["--host", "0.0.0.0", "--port", "8080", "--workers", "2",
                 "--db", "/var/lib/swingfree/cache.db", "--seed-db", "/data/maneuvers.db"]
          env:
            - {name: SWINGFREE_QUEUE_LIMIT, value: "64"}
            - {name: SWINGFREE_JOB_TIMEOUT, value: "300"}
          ports:
            - {name: http, containerPort: 8080}
          livenessProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 10
            failureThreshold: 3
          readinessProbe:
            httpGet: {path: /readyz, port: http}
            periodSeconds: 5
          resources:
            requests: {cpu: "2", memory: 64Mi}
            limits: {memory: 256Mi}
          securityContext: {allowPrivilegeEscalation: false, readOnlyRootFilesystem: true}
          volumeMounts:
            # SQLite's temporary files (large transactions, sorts): the root file system is read-only.
            - {name: tmp, mountPath: /tmp}
            - {name: cache, mountPath: /var/lib/swingfree}
            - {name: data, mountPath: /data, readOnly: true}
      volumes:
        - name: tmp
          emptyDir: {}
        - name: cache
          emptyDir: {}
        - name: data
          persistentVolumeClaim: {claimName: swingfree-data, readOnly: true}
---
apiVersion: v1
kind: Service
metadata:
  name: swingfree
  labels: {app.kubernetes.io/name: swingfree}
spec:
  selector: {app.kubernetes.io/name: swingfree, app.kubernetes.io/component: server}
  ports:
    - {name: http, port: 80, targetPort: http}
