"""Model A: the triangular spring-network disk run by LAMMPS through lammps_inputs/impact_A.lmp.

lammps_model.py is the registry entry and one run; deck.py starts LAMMPS and passes a scene to
the deck as -var settings; deck_files.py writes what the deck reads (the disk's data file, the
wall table); minimize.py relaxes the disk on the wall with lammps_inputs/static_A.lmp (the static
contact law).
"""
