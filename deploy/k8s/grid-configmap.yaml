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
     "end": {"slew": {"from": -60, "to": 60, "step": 30}, "luff": [25, 50, 75], "hoist": [0.8, 1.2]},
     "model": "paper-servo", "objective": "min_time",
     "options": [{"saturation": "allowed"}, {"saturation": "avoid"}]}
