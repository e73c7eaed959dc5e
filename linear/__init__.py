"""Model L: model A's spring network with every spring linearised about the rest lattice.

The same sites, bonds, masses, wall on every site, start gap and end-of-contact rule as
model A; the force on i from bond ij is -kappa (e_ij . (u_i - u_j)) e_ij, with e_ij the unit
vector of the undeformed bond. What model A does and model L does not is the springs'
geometric nonlinearity: A - L isolates it, L - B the lattice's discreteness.
"""
