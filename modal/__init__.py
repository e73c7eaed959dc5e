"""Model B: the Gerl-Zippelius modal continuum disk (NumPy/SciPy only)."""
