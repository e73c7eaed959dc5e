"""The LAMMPS decks and their data, shipped with the package as data (diskimpact.paths.deck)."""
