"""The paper's settings (Hayakawa & Kuninaka 2001), stated once.

Model A lengths are in d0 and times in sqrt(m/kappa); model B lengths in R and times in R/c.
"""

# Model A: triangular spring network.
LATTICE_RADIUS = 20                 # d0; 1459 mass points
LATTICE_WALL_DECAY = 100.0          # a, 1/d0
LATTICE_DT = 1.6e-3                 # sqrt(m/kappa); the paper used RK4, we use velocity Verlet
WALL_TABLE_POINTS = 8001            # linear table on [0, WALL_TABLE_RANGE] d0 (see lammps_files)
WALL_TABLE_RANGE = 1.0              # d0; also the wall cutoff

# Model B: Gerl-Zippelius modal disk.
MODAL_WALL_DECAY = 500.0            # a R
MODAL_DT = 5.0e-3                   # R/c
MODAL_MODES = 437                   # the paper's n <= 30, kR <= 30 box (1189: n, kR <= 50)
MODAL_TEMPERATURE_POINTS = 1459     # T0 = m c^2/k_B for model B takes m = M / 1459 (the R = 20 lattice)

# Both models.
WALL_STRENGTH_RATIO = 0.5           # V0 = a / 2
POISSON_RATIO = 1.0 / 3.0
GAP_TOLERANCE = 1e-6                # start where V0 exp(-a g) = this * m v^2 / 2, per point
ENERGY_DRIFT_BOUND = 1e-3           # |E(t) - E(0)| / E(0) above this stops the run
SAMPLES_PER_STATE = 10              # independent seeds per (T, v)
