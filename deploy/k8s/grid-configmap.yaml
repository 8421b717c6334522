# The grid to precompute (the format of `swingfree precompute --grid`, docs/cli.md), mounted into
# the precompute pods at /etc/swingfree. Replace grid.json with the site's grid.
apiVersion: v1
kind: ConfigMap
metadata:
  name: swingfree-grid
  labels: {app.kubernetes.io/name: swingfree}
data:
  grid.json: |
    {"start": {"slew": 0, "luff": 60, "hoist": 1.0},
     "end": {"slew": {"from": 10, "to": 50, "step": 10}, "luff": [30, 40, 50], "hoist": 1.0},
     "model": "paper-servo", "objective": "residual",
     "options": [{"saturation": "allowed", "max_duration": 6.0},
                 {"saturation": "avoid", "max_duration": 8.0}]}
