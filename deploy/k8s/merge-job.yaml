# Merges the 8 shards into /data/maneuvers-next.db once the precompute Job is complete:
#   kubectl wait --for=condition=complete job/swingfree-precompute --timeout=-1s
#   kubectl apply -f deploy/k8s/merge-job.yaml
# The merge checks every shard and is all-or-nothing; docs/deploy.md says how the new file
# replaces the one the servers read.
apiVersion: batch/v1
kind: Job
metadata:
  name: swingfree-merge
  labels: {app.kubernetes.io/name: swingfree, app.kubernetes.io/component: merge}
spec:
  backoffLimit: 2
  template:
    metadata:
      labels: {app.kubernetes.io/name: swingfree, app.kubernetes.io/component: merge}
    spec:
      restartPolicy: Never
      securityContext: {runAsNonRoot: true, runAsUser: 10001, runAsGroup: 10001, fsGroup: 10001}
      containers:
        - name: merge
          image: swingfree:latest
          command: ["/bin/sh", "-c"]
          args:
            - >-
              exec /usr/local/bin/swingfree merge --into /data/maneuvers-next.db
              /data/shards/shard-*-of-8.db
          resources:
            requests: {cpu: "1", memory: 64Mi}
            limits: {memory: 256Mi}
          securityContext: {allowPrivilegeEscalation: false, readOnlyRootFilesystem: true}
          volumeMounts:
            # SQLite's temporary files (large transactions, sorts): the root file system is read-only.
            - {name: tmp, mountPath: /tmp}
            - {name: data, mountPath: /data}
      volumes:
        - name: tmp
          emptyDir: {}
        - name: data
          persistentVolumeClaim: {claimName: swingfree-data}
