"""The paper's settings (Hayakawa & Kuninaka 2001) that every model shares, stated once.

Each model's own (its time step, wall and size) live with the model: diskimpact.network.network_model
(the lattice disk of models A and L), diskimpact.model_a.deck_files (the wall table), diskimpact.modal.modal_model.
"""

WALL_STRENGTH_RATIO = 0.5           # V0 = a / 2
POISSON_RATIO = 1.0 / 3.0
GAP_TOLERANCE = 1e-6                # start where V0 exp(-a g) = this * m v^2 / 2, per point
ENERGY_DRIFT_BOUND = 1e-3           # |E(t) - E(0)| / E(0) above this stops the run
SAMPLES_PER_STATE = 10              # independent seeds per (T, v)
