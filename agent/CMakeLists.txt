# Controller library (pure).
