# (populated by its layer)
