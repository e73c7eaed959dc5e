"""Model B's integrators by name: the knob's choices and what a record says of each."""

# integrator knob value -> the description a record keeps (integrate.STEPPERS builds each)
INTEGRATORS = {
    "yoshida4": "Yoshida 4th-order composition of Strang splitting (exact free modes, wall kicks)",
    "strang": "Strang splitting, 2nd order (exact free modes, wall kicks)",
    "rk4": "classical 4th-order Runge-Kutta on the whole Hamiltonian (not symplectic: modes and "
           "wall alike; stable for omega_max dt <= 2 sqrt(2))",
}
