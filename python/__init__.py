"""diskimpact: a 2D elastic disk hits a flat wall; measure its coefficient of restitution.

Model A is a triangular spring-network disk run by LAMMPS (``diskimpact.model_a``), model L
the same network with linearised springs (``diskimpact.linear``), model B the Gerl-Zippelius
modal continuum disk (``diskimpact.modal``); the registry (``diskimpact.models``) holds them,
and ``diskimpact.runner.run_impact`` turns a ``Scene`` into an ``ImpactRecord`` for each.
"""

__version__ = "0.1.0"
