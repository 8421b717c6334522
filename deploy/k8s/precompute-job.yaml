# The grid as an Indexed Job: pod I computes shard I of 8 (JOB_COMPLETION_INDEX) into
# /data/shards/shard-I-of-8.db. completions, parallelism and the 8 in the command must agree.
# A pod that is evicted or fails is restarted with the same index and resumes its shard: the
# maneuvers already in its file are skipped. Sizing (docs/deploy.md): one maneuver is about
# 0.6 s of one core and the process stays under 16 MiB, so one core and 64 MiB per pod.
apiVersion: batch/v1
kind: Job
metadata:
  name: swingfree-precompute
  labels: {app.kubernetes.io/name: swingfree, app.kubernetes.io/component: precompute}
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimit: 24
  template:
    metadata:
      labels: {app.kubernetes.io/name: swingfree, app.kubernetes.io/component: precompute}
    spec:
      restartPolicy: OnFailure
      securityContext: {runAsNonRoot: true, runAsUser: 10001, runAsGroup: 10001, fsGroup: 10001}
      containers:
        - name: precompute
          image: swingfree:latest
          command: ["/bin/sh", "-c"]
          args:
            - >-
              mkdir -p /data/shards &&
              exec /usr/local/bin/swingfree precompute --grid /etc/swingfree/grid.json
              --db /data/shards/shard-${JOB_COMPLETION_INDEX}-of-8.db
              --shard ${JOB_COMPLETION_INDEX}/8 --jobs 1
          resources:
            requests: {cpu: "1", memory: 64Mi}
            limits: {memory: 256Mi}
          securityContext: {allowPrivilegeEscalation: false, readOnlyRootFilesystem: true}
          volumeMounts:
            # SQLite's temporary files (large transactions, sorts): the root file system is read-only.
            - {name: tmp, mountPath: /tmp}
            - {name: data, mountPath: /data}
            - {name: grid, mountPath: /etc/swingfree, readOnly: true}
      volumes:
        - name: tmp
          emptyDir: {}
        - name: data
          persistentVolumeClaim: {claimName: swingfree-data}
        - name: grid
          configMap: {name: swingfree-grid}
