"""diskimpact: a 2D elastic disk hits a flat wall; measure its coefficient of restitution.

Model A is a triangular spring-network disk run by LAMMPS (``diskimpact.lammps_driver``);
model B is the Gerl-Zippelius modal continuum disk (``diskimpact.modal``). Both turn a
``Scene`` into an ``ImpactRecord``.
"""

__version__ = "0.1.0"
