"""Model B: the Gerl-Zippelius modal continuum disk (NumPy/SciPy only).

    diskimpact.modal.modal_model.MODEL.run(scene) -> diskimpact.record.ImpactResult   (the registry's "B")

modal_model.py (the registry entry: knobs, defaults; light to import), schemes.py (the
integrators by name), modal_run.py (one run), modes.py (the free modes of the disk),
mode_tables.py (their cached tables, selected by mode count), rim.py (rim height and wall quadrature),
hamiltonian.py (energy and forces), integrate.py (symplectic and RK4 steps, the loop),
thermal.py (equipartition initial state). Units: R = 1, c = sqrt(Y/rho) = 1 with
rho = Y = 1 (M = pi, energies in Y R^2, forces in Y R, per unit thickness).

The wall: V0 = a/2 read as Y R^2 per radian, a = 500/R. A rim loaded with force f per radian
floats ln(a V0 / f) / a above y = 0, about 0.03 R here, so h = R - y0 (the record's
max_compression, as the spec defines it) is h = indentation - rim height, and is negative
below v ~ 0.015 c. The series also hold the indentation -u_r(R, 0) (the disk's own
compression, what the Hertz law is about) and the rim's lowest height. The wall's stiffness
a F (F the force) equals the disk's, ~ pi Y / ln(4R/h), near F ~ 1e-3 Y R (v ~ 0.002 c):
below that the exponential wall, not the disk, sets the contact.
"""
