# Shared storage for the shards and the merged database: written by the precompute pods (one
# shard file each) and the merge pod, read by every server replica. ReadWriteMany because those
# pods run on different nodes (NFS, CephFS, EFS, Filestore, ...).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: swingfree-data
  labels: {app.kubernetes.io/name: swingfree}
spec:
  accessModes: [ReadWriteMany]
  resources:
    requests:
      storage: 5Gi
