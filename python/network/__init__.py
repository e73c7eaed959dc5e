"""The spring-network disk that models A and L share: the triangular lattice (lattice.py), the
registry entry both models build on with its paper settings (model.py), and the start gap and
end-of-contact rule of a network disk on the wall (start.py). No model lives here."""
