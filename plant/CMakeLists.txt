# Dynamics library (pure).
