# (populated by the CLI layer)
